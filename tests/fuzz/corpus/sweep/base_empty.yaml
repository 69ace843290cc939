# base is an empty string
base: base.yaml
parameters:
  - {field: body.mass, values: [30, 35]}
