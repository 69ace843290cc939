# an unknown tolerance distribution
base: ../../problems/seed_example1.yaml
plan: latin_hypercube
samples: 10
parameters:
  - {field: "*.k*", tolerance: {relative: 0.1, distribution: gaussian}}
