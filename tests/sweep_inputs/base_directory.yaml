# base names a directory
base: bases
parameters:
  - {field: body.mass, values: [30, 35]}
