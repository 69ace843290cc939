# a grid range without count
base: base.yaml
parameters:
  - {field: body.mass, range: {from: 30, to: 40}}
