units: in-lbf
body:
  inertia: [804, 1213, 1035]
  cg: [0, 0, 0]
isolators:
  - {name: A, position: [0, 0, 0], stiffness: [1200, 1600, 1200]}
