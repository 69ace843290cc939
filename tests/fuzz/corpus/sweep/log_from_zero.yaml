# a log range from 0
base: base.yaml
parameters:
  - {field: "*.kz", range: {from: 0, to: 5000, count: 4, scale: log}}
