# no parameters key
base: base.yaml
action: modes
