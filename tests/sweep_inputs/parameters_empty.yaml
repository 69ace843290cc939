# no parameters
base: ../../problems/seed_example1.yaml
parameters: []
