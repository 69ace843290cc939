# sweeping a field a design variable drives, with action optimize
base: base.yaml
action: optimize
parameters:
  - {field: body.mass, values: [30, 40]}
  - {field: I2.kz, values: [1000, 2000]}
