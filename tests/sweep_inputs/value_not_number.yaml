# a value that is not a number
base: ../../problems/seed_example1.yaml
parameters:
  - {field: body.mass, values: [30, thirty-five, 40]}
