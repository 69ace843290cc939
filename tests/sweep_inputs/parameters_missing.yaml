# no parameters key
base: ../../problems/seed_example1.yaml
action: modes
