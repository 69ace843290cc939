# a design variable the base does not have
base: base.yaml
parameters:
  - {field: design.kq.lo, values: [300, 500]}
