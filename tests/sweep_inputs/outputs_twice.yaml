# an output listed twice
base: ../../problems/seed_band_study.yaml
parameters:
  - {field: body.mass, values: [30, 40]}
outputs: [objective, goals, objective]
