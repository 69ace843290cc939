# an unknown output
base: base.yaml
parameters:
  - {field: body.mass, values: [30, 40]}
outputs: [frequency_hz]
