# an unknown action (British spelling)
base: ../../problems/seed_example1.yaml
action: optimise
parameters:
  - {field: body.mass, values: [30, 35]}
