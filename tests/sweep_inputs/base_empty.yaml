# base is an empty string
base: ""
parameters:
  - {field: body.mass, values: [30, 35]}
