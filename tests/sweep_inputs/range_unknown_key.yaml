# a misspelt key in a range
base: ../../problems/seed_example1.yaml
parameters:
  - {field: body.mass, range: {from: 30, to: 40, points: 3}}
