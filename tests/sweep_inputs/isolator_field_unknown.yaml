# an unknown isolator field
base: ../../problems/seed_example1.yaml
parameters:
  - {field: I1.kk, values: [1000, 2000]}
