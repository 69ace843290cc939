# a tolerance of 100 %
base: ../../problems/seed_example1.yaml
plan: monte_carlo
samples: 10
parameters:
  - {field: "*.k*", tolerance: {relative: 1}}
