# a misspelt key in a range
base: base.yaml
parameters:
  - {field: body.mass, range: {from: 30, to: 40, points: 3}}
