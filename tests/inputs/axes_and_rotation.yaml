units: in-lbf
body:
  mass: 35
  inertia: [804, 1213, 1035]
damping: {ratio: 0.1}
isolators:
  - {name: A, position: [0, 0, 0], stiffness: [1200, 1600, 1200], rotation: [0, 0, 10], axes: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
