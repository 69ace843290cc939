# a sine sweep from 2000 Hz down to 10 Hz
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
  - {name: sine_x, kind: sine, axis: x, amplitude_g: 2, frequency_hz: [2000, 10]}
