# a parameter without a field
base: base.yaml
parameters:
  - {values: [30, 35]}
