# a tolerance of 0
base: ../../problems/seed_example1.yaml
plan: monte_carlo
samples: 10
parameters:
  - {field: "*.k*", tolerance: {relative: 0}}
