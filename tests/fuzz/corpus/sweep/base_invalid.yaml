# the base problem has an error of its own: reported at its own FILE:LINE:COL
base: base.yaml
parameters:
  - {field: body.mass, values: [30, 35]}
