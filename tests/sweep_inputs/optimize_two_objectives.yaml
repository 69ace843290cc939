# action optimize on a base whose design lists two objectives (a pareto
# problem): refused at the base's objective list, not the first one
# optimized in silence
base: bases/two_objectives.yaml
action: optimize
parameters:
  - {field: body.mass, values: [2, 3]}
