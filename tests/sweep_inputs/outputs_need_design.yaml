# goals as an output of a base without a design
base: ../../problems/seed_example1.yaml
parameters:
  - {field: body.mass, values: [30, 40]}
outputs: [frequencies_hz, goals]
