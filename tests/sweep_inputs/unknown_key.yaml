# an unknown top-level key (a misspelt parameters)
base: ../../problems/seed_example1.yaml
pararmeters:
  - {field: body.mass, values: [30, 35]}
