# a design path on a base without a design section
base: ../../problems/seed_example1.yaml
parameters:
  - {field: design.kz.lo, values: [300, 500]}
