# an unknown output
base: ../../problems/seed_example1.yaml
parameters:
  - {field: body.mass, values: [30, 40]}
outputs: [frequency_hz]
