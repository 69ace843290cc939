# monte_carlo without samples
base: base.yaml
plan: monte_carlo
parameters:
  - {field: body.mass, range: {from: 30, to: 40}}
