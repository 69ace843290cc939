# A valid base problem whose damping is six different ratios.
units: in-lbf
body:
  mass: 35
  inertia: [804, 1213, 1035]
defaults:
  stiffness: [1200, 1600, 1200]
isolators:
  - {name: I1, position: [5.0, -3.91, -5.3]}
  - {name: I2, position: [5.0, -3.91, 5.3]}
  - {name: I3, position: [-5.0, -3.91, 5.3]}
  - {name: I4, position: [-5.0, -3.91, -5.3]}
damping:
  ratios: [0.05, 0.06, 0.07, 0.08, 0.09, 0.10]
