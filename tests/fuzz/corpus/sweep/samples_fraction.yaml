# samples must be an integer
base: base.yaml
plan: monte_carlo
samples: 10.5
parameters:
  - {field: body.mass, range: {from: 30, to: 40}}
