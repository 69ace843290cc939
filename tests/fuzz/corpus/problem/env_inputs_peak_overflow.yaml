# a half-sine peak whose acceleration in in/s^2 overflows (1e306 G times 386)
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
  - {name: s, kind: half_sine, axis: y, peak_g: 1e306, duration_ms: 11}
