# a grid range without count
base: ../../problems/seed_example1.yaml
parameters:
  - {field: body.mass, range: {from: 30, to: 40}}
