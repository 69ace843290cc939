# action optimize on a base without a design
base: base.yaml
action: optimize
parameters:
  - {field: body.mass, values: [30, 40]}
