# an unknown plan
base: base.yaml
plan: montecarlo
samples: 10
parameters:
  - {field: body.mass, values: [30, 35]}
