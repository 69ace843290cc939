# a value that is not a number
base: base.yaml
parameters:
  - {field: body.mass, values: [30, thirty-five, 40]}
