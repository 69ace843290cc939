# a path that is neither a body, damping, design nor isolator path
base: base.yaml
parameters:
  - {field: mass, values: [30, 35]}
