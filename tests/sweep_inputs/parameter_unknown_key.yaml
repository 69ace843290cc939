# a misspelt key in a parameter
base: ../../problems/seed_example1.yaml
parameters:
  - {field: body.mass, valeus: [30, 35]}
