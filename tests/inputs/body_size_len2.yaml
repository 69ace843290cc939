units: in-lbf
body:
  mass: 35
  inertia: [804, 1213, 1035]
  size: [12, 8]
isolators:
  - {position: [5, -3.9, -5.3], stiffness: [1200, 1600, 1200]}
