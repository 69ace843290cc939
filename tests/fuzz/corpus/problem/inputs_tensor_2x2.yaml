units: in-lbf
body:
  mass: 35
  inertia: {tensor: [[804, 0], [0, 1213]]}
isolators:
  - {name: A, position: [0, 0, 0], stiffness: [1200, 1600, 1200]}
