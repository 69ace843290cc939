# a YAML syntax error (an unclosed flow mapping)
base: ../../problems/seed_example1.yaml
parameters:
  - {field: body.mass, values: [30, 40]
