# a parameter without a field
base: ../../problems/seed_example1.yaml
parameters:
  - {values: [30, 35]}
