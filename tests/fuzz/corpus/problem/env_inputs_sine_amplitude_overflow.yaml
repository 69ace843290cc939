# a sine amplitude whose acceleration in in/s^2 overflows
units: in-lbf
body:
  mass: 35
  inertia: [804, 1213, 1035]
defaults:
  stiffness: [1200, 1600, 1200]
isolators:
  - {name: I1, position: [5, -3.9, -5.3]}
  - {name: I2, position: [5, -3.9, 5.3]}
  - {name: I3, position: [-5, -3.9, 5.3]}
  - {name: I4, position: [-5, -3.9, -5.3]}
environments:
  - {name: v, kind: sine, axis: x, amplitude_g: 1e306, frequency_hz: [10, 2000]}
