# a tolerance on damping.ratio when the base has six different ratios
base: base.yaml
plan: monte_carlo
samples: 10
parameters:
  - {field: damping.ratio, tolerance: {relative: 0.2}}
