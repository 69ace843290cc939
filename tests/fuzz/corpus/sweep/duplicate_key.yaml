# a key given twice
base: base.yaml
plan: grid
plan: monte_carlo
parameters:
  - {field: body.mass, values: [30, 40]}
