# base names a directory
base: base.yaml
parameters:
  - {field: body.mass, values: [30, 35]}
