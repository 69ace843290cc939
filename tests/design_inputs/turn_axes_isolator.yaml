# a design may not turn an isolator given by axes (the optimizer's
# rotation derivatives are of Rz Ry Rx)
units: in-lbf
body:
  mass: 35
  inertia: [804, 1213, 1035]
defaults:
  stiffness: [1200, 1600, 1200]
isolators:
  - {name: I1, position: [5, -3.9, -5.3], axes: [[0, 1, 0], [-1, 0, 0], [0, 0, 1]]}
  - {name: I2, position: [5, -3.9, 5.3]}
  - {name: I3, position: [-5, -3.9, 5.3]}
  - {name: I4, position: [-5, -3.9, -5.3]}
design:
  variables:
    - {name: t, set: ["*.rz"], bounds: [-10, 10]}
  goals:
    - band: {modes: all, min_hz: 10, max_hz: 40}
