# r* is not a field wildcard (only k* is)
base: ../../problems/seed_example1.yaml
parameters:
  - {field: "*.r*", values: [0, 10]}
