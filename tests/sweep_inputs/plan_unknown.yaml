# an unknown plan
base: ../../problems/seed_example1.yaml
plan: montecarlo
samples: 10
parameters:
  - {field: body.mass, values: [30, 35]}
