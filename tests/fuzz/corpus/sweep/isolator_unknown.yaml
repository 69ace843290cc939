# an isolator the base does not have
base: base.yaml
parameters:
  - {field: J3.kz, values: [1000, 2000]}
