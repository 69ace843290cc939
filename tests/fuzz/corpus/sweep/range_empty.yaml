# a range whose ends are equal
base: base.yaml
parameters:
  - {field: body.mass, range: {from: 30, to: 30, count: 3}}
