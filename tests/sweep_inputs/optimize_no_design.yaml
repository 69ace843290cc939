# action optimize on a base without a design
base: ../../problems/seed_example1.yaml
action: optimize
parameters:
  - {field: body.mass, values: [30, 40]}
