# a tolerance of 100 %
base: base.yaml
plan: monte_carlo
samples: 10
parameters:
  - {field: "*.k*", tolerance: {relative: 1}}
