# samples given for a grid
base: ../../problems/seed_example1.yaml
samples: 100
parameters:
  - {field: body.mass, values: [30, 35]}
