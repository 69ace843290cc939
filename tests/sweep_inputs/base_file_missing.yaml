# base names a file that does not exist
base: no_such_problem.yaml
parameters:
  - {field: body.mass, values: [30, 35]}
