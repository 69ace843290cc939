units: SI
gravity: 9.81
body:
  mass: 35
  inertia: [804, 1213, 1035]
isolators:
  - {name: A, position: [0, 0, 0], stiffness: [1200, 1600, 1200]}
