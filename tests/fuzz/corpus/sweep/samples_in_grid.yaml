# samples given for a grid
base: base.yaml
samples: 100
parameters:
  - {field: body.mass, values: [30, 35]}
