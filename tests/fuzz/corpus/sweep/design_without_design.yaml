# a design path on a base without a design section
base: base.yaml
parameters:
  - {field: design.kz.lo, values: [300, 500]}
