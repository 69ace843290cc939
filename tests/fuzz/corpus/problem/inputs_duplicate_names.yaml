units: in-lbf
body:
  mass: 35
  inertia: [804, 1213, 1035]
defaults:
  stiffness: [1200, 1600, 1200]
isolators:
  - {name: I1, position: [5.0, -3.91, -5.3]}
  - {name: I2, position: [5.0, -3.91, 5.3]}
  - {name: I1, position: [7.1, -3.91, 0]}
  - {name: I4, position: [-5.0, -3.91, 5.3]}
