units: in-lbf
body:
  mass: 35
  inertia: [804, 1213, 1035]
defaults: {stiffness: [1200, 1600, 1200], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
isolators:
  - {name: A, position: [0, 0, 0], rotation_order: xyz}
