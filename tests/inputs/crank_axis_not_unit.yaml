# body.crank_axis not_unit
units: in-lbf
body:
  mass: 35
  inertia: [804, 1213, 1035]
  crank_axis: [0, 2, 0]
isolators:
  - {position: [0, 0, 0], stiffness: [1200, 1600, 1200]}
