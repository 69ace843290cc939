# base names a file that does not exist
base: base.yaml
parameters:
  - {field: body.mass, values: [30, 35]}
