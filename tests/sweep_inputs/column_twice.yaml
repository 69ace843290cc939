# two parameters set the same field
base: ../../problems/seed_example1.yaml
parameters:
  - {field: I1.kz, values: [1000, 2000]}
  - {field: I2.kz, values: [1000, 2000]}
  - {field: I1.kz, values: [1500]}
