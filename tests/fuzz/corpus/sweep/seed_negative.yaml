# a negative seed
base: base.yaml
plan: monte_carlo
samples: 10
seed: -1
parameters:
  - {field: body.mass, range: {from: 30, to: 40}}
