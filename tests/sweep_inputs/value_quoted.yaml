# a quoted number is a string
base: ../../problems/seed_example1.yaml
parameters:
  - {field: body.mass, values: [30, "35"]}
