# an unknown range scale
base: ../../problems/seed_example1.yaml
parameters:
  - {field: "*.kz", range: {from: 500, to: 5000, count: 4, scale: logarithmic}}
