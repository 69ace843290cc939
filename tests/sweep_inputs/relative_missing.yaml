# a tolerance without relative
base: ../../problems/seed_example1.yaml
plan: monte_carlo
samples: 10
parameters:
  - {field: "*.k*", tolerance: {distribution: normal}}
