# action response on a base without environments
base: ../../problems/seed_example1.yaml
action: response
parameters:
  - {field: body.mass, values: [30, 40]}
