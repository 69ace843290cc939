# report.html of a layout without a damping section (tests/html_check.sh
# nodamp): no transmissibility or transmitted-force curves, so the
# "Transmitted force" heading must not be shown empty.
name: four mounts, undamped
units: SI
body:
  mass: 4.5
  inertia: {Jx: 0.021, Jy: 0.032, Jz: 0.038}
  cg: [0.0, 0.0, 0.05]
  size: [0.3, 0.2, 0.12]
defaults:
  stiffness: [90000, 90000, 120000]
isolators:
  - {name: A, position: [0.11, 0.07, -0.01]}
  - {name: B, position: [0.11, -0.07, -0.01]}
  - {name: C, position: [-0.11, 0.07, -0.01]}
  - {name: D, position: [-0.11, -0.07, -0.01]}
