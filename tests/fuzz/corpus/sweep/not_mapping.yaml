# the sweep file is a list
- base: bases/ratios.yaml
