# samples 0
base: ../../problems/seed_example1.yaml
plan: latin_hypercube
samples: 0
parameters:
  - {field: body.mass, range: {from: 30, to: 40}}
