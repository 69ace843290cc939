# a key given twice
base: ../../problems/seed_example1.yaml
plan: grid
plan: monte_carlo
parameters:
  - {field: body.mass, values: [30, 40]}
