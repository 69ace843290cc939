# a tolerance of 0
base: base.yaml
plan: monte_carlo
samples: 10
parameters:
  - {field: "*.k*", tolerance: {relative: 0}}
