# an unknown tolerance distribution
base: base.yaml
plan: latin_hypercube
samples: 10
parameters:
  - {field: "*.k*", tolerance: {relative: 0.1, distribution: gaussian}}
