# an unknown range scale
base: base.yaml
parameters:
  - {field: "*.kz", range: {from: 500, to: 5000, count: 4, scale: logarithmic}}
