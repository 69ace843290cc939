# a quoted number is a string
base: base.yaml
parameters:
  - {field: body.mass, values: [30, "35"]}
