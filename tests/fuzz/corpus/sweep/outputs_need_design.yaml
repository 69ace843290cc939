# goals as an output of a base without a design
base: base.yaml
parameters:
  - {field: body.mass, values: [30, 40]}
outputs: [frequencies_hz, goals]
