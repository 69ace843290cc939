# a design path must end in .lo or .hi
base: ../../problems/seed_band_study.yaml
parameters:
  - {field: design.kz, values: [300, 500]}
