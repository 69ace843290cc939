# an unknown isolator field
base: base.yaml
parameters:
  - {field: I1.kk, values: [1000, 2000]}
