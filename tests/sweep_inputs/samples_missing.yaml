# monte_carlo without samples
base: ../../problems/seed_example1.yaml
plan: monte_carlo
parameters:
  - {field: body.mass, range: {from: 30, to: 40}}
