# an empty values list
base: ../../problems/seed_example1.yaml
parameters:
  - {field: body.mass, values: []}
