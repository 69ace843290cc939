# a tolerance parameter in a grid
base: base.yaml
plan: grid
parameters:
  - {field: body.mass, values: [30, 35]}
  - {field: "*.k*", tolerance: {relative: 0.1}}
