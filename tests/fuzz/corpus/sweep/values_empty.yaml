# an empty values list
base: base.yaml
parameters:
  - {field: body.mass, values: []}
