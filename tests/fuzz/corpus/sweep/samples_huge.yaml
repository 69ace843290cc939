# samples over 10^8
base: base.yaml
plan: monte_carlo
samples: 1e9
parameters:
  - {field: body.mass, range: {from: 30, to: 40}}
