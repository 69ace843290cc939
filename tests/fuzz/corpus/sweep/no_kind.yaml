# a parameter with none of values, range, tolerance
base: base.yaml
parameters:
  - {field: body.mass}
