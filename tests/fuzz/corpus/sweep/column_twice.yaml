# two parameters set the same field
base: base.yaml
parameters:
  - {field: I1.kz, values: [1000, 2000]}
  - {field: I2.kz, values: [1000, 2000]}
  - {field: I1.kz, values: [1500]}
