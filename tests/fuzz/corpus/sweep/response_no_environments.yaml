# action response on a base without environments
base: base.yaml
action: response
parameters:
  - {field: body.mass, values: [30, 40]}
