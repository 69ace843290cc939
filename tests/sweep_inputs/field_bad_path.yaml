# a misspelt body path
base: ../../problems/seed_example1.yaml
parameters:
  - {field: body.mas, values: [30, 35]}
