# a latin hypercube of 10^8 samples over two ranges: 2 x 10^8 strata
base: base.yaml
plan: latin_hypercube
samples: 100000000
parameters:
  - {field: body.mass, range: {from: 30, to: 40}}
  - {field: "*.kz", range: {from: 500, to: 5000}}
