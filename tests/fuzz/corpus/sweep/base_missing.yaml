# no base key
action: modes
parameters:
  - {field: body.mass, values: [30, 35]}
