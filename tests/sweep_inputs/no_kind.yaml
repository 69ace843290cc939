# a parameter with none of values, range, tolerance
base: ../../problems/seed_example1.yaml
parameters:
  - {field: body.mass}
