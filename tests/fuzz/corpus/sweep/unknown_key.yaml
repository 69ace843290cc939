# an unknown top-level key (a misspelt parameters)
base: base.yaml
pararmeters:
  - {field: body.mass, values: [30, 35]}
