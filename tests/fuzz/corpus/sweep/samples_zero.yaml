# samples 0
base: base.yaml
plan: latin_hypercube
samples: 0
parameters:
  - {field: body.mass, range: {from: 30, to: 40}}
