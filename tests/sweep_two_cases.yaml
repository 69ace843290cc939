# Two cases: the summary's histograms used to hang PLplot's svg device.
base: ../problems/seed_band_study.yaml
action: modes
plan: grid
parameters:
  - {field: body.mass, values: [20, 30]}
