# Tolerance study of the optimized avionics box (results/avionics_box_si/best.yaml,
# the committed optimum of problems/avionics_box_si.yaml): every grommet's
# three stiffnesses vary independently, normal with 3 sigma = 10 % (a
# typical elastomer lot-to-lot spread), and the chassis mass +/- 5 %
# (uniform).  The yield is the fraction of boxes that still meet every goal.
# An optimum sits on its limits (the separation of two modes is exactly the
# 5 % the goal asks for), so expect about half to miss one; the report's
# worst case and the corners of `isolayout tolerance` show which goal goes.
#   isolayout sweep problems/tolerance_sweep.yaml --out DIR
# results/tolerance_sweep/summary.md is the committed run
# (scripts/regen-sweep-results.sh).
base: base.yaml
action: modes
plan: monte_carlo
samples: 5000
seed: 7
parameters:
  - {field: "*.k*", tolerance: {relative: 0.10, distribution: normal}}
  - {field: body.mass, tolerance: {relative: 0.05, distribution: uniform}}
