# a path that is neither a body, damping, design nor isolator path
base: ../../problems/seed_example1.yaml
parameters:
  - {field: mass, values: [30, 35]}
