# Action modes on a base whose design lists two objectives (a pareto
# problem): the cases evaluate the goals only, so the sweep is valid
# (tests/sweep_objectives.cmake; with action optimize it is refused,
# tests/sweep_inputs/optimize_two_objectives.yaml).
base: sweep_inputs/bases/two_objectives.yaml
action: modes
parameters:
  - {field: body.mass, values: [2, 3]}
