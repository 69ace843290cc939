# a tolerance without relative
base: base.yaml
plan: monte_carlo
samples: 10
parameters:
  - {field: "*.k*", tolerance: {distribution: normal}}
