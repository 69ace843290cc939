# an unknown action (British spelling)
base: base.yaml
action: optimise
parameters:
  - {field: body.mass, values: [30, 35]}
