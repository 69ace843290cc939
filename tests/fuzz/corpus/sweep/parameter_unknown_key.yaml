# a misspelt key in a parameter
base: base.yaml
parameters:
  - {field: body.mass, valeus: [30, 35]}
