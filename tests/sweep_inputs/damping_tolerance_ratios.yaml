# a tolerance on damping.ratio when the base has six different ratios
base: bases/ratios.yaml
plan: monte_carlo
samples: 10
parameters:
  - {field: damping.ratio, tolerance: {relative: 0.2}}
