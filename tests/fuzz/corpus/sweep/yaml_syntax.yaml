# a YAML syntax error (an unclosed flow mapping)
base: base.yaml
parameters:
  - {field: body.mass, values: [30, 40]
