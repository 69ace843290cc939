# samples over 10^8
base: ../../problems/seed_example1.yaml
plan: monte_carlo
samples: 1e9
parameters:
  - {field: body.mass, range: {from: 30, to: 40}}
