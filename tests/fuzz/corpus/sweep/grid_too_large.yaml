# a grid of 10^10 cases
base: base.yaml
parameters:
  - {field: body.mass, range: {from: 30, to: 40, count: 100000}}
  - {field: "*.kz", range: {from: 500, to: 5000, count: 100000}}
