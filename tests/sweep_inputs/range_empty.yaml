# a range whose ends are equal
base: ../../problems/seed_example1.yaml
parameters:
  - {field: body.mass, range: {from: 30, to: 30, count: 3}}
