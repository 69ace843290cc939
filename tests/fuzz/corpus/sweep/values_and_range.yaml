# a parameter with both values and range
base: base.yaml
parameters:
  - {field: body.mass, values: [30, 35], range: {from: 30, to: 40, count: 3}}
