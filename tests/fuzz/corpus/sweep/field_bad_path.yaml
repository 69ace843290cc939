# a misspelt body path
base: base.yaml
parameters:
  - {field: body.mas, values: [30, 35]}
