# a design variable the base does not have
base: ../../problems/seed_band_study.yaml
parameters:
  - {field: design.kq.lo, values: [300, 500]}
