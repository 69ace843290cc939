# a log range from 0
base: ../../problems/seed_example1.yaml
parameters:
  - {field: "*.kz", range: {from: 0, to: 5000, count: 4, scale: log}}
