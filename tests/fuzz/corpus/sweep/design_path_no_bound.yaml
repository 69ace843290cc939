# a design path must end in .lo or .hi
base: base.yaml
parameters:
  - {field: design.kz, values: [300, 500]}
