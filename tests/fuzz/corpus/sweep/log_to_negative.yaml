# a log range to a negative value
base: base.yaml
parameters:
  - {field: I1.x, range: {from: 1, to: -5, count: 4, scale: log}}
