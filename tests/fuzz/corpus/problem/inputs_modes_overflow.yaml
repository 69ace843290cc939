units: SI
body:
  mass: 1e-300
  inertia: [1e-300, 1e-300, 1e-300]
defaults:
  stiffness: [1e10, 1e10, 1e10]
isolators:
  - {name: I1, position: [5, -3.9, -5.3]}
  - {name: I2, position: [5, -3.9, 5.3]}
  - {name: I3, position: [-5, -3.9, 5.3]}
  - {name: I4, position: [-5, -3.9, -5.3]}
