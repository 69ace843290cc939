# damping.ratios is not a sweepable path (damping.ratio is)
base: base.yaml
parameters:
  - {field: damping.ratios, values: [0.05, 0.1]}
