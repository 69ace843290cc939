# a grid range of one point
base: ../../problems/seed_example1.yaml
parameters:
  - {field: body.mass, range: {from: 30, to: 40, count: 1}}
