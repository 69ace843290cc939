# no parameters
base: base.yaml
parameters: []
