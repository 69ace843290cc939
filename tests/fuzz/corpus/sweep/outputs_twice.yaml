# an output listed twice
base: base.yaml
parameters:
  - {field: body.mass, values: [30, 40]}
outputs: [objective, goals, objective]
