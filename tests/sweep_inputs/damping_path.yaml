# damping.ratios is not a sweepable path (damping.ratio is)
base: ../../problems/seed_example1.yaml
parameters:
  - {field: damping.ratios, values: [0.05, 0.1]}
