# Nightly sweep of the four-mount avionics box (problems/avionics_box_si.yaml):
# can the design still meet every goal when the chassis comes out heavier or
# lighter, its CG higher or lower, or the grommet family stops short of the
# stiffness the optimum wants?  Every case re-runs the optimizer (the base's
# own settings and seed) on the drifted box:
#   body.mass      3.5 - 6.0 kg   (nominal 4.5)
#   body.cg.z      -10 - +30 mm   (nominal 0, the mounts 55 mm below)
#   design.kz.hi   the stiffest vertical grommet of the family, N/m
#   design.kxy.hi  the stiffest lateral one, N/m
# An unmet case is a box the family cannot isolate within the goals (every
# mode in 30-75 Hz, the z mode in 40-55 Hz and 95 % vertical, modes 5 %
# apart).  results/nightly_sweep/summary.md is this file's committed run
# (scripts/regen-sweep-results.sh); a night's run against it:
#   isolayout sweep problems/nightly_sweep.yaml --out tonight --baseline LASTNIGHT
base: ../problems/avionics_box_si.yaml
action: optimize
plan: latin_hypercube
samples: 1000
seed: 2026
parameters:
  - {field: body.mass, range: {from: 3.5, to: 6.0}}
  - {field: body.cg.z, range: {from: -0.010, to: 0.030}}
  - {field: design.kz.hi, range: {from: 60000, to: 400000, scale: log}}
  - {field: design.kxy.hi, range: {from: 60000, to: 400000, scale: log}}
