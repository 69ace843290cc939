# an isolator the base does not have
base: ../../problems/seed_example1.yaml
parameters:
  - {field: J3.kz, values: [1000, 2000]}
