# r* is not a field wildcard (only k* is)
base: base.yaml
parameters:
  - {field: "*.r*", values: [0, 10]}
