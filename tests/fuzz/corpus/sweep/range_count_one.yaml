# a grid range of one point
base: base.yaml
parameters:
  - {field: body.mass, range: {from: 30, to: 40, count: 1}}
