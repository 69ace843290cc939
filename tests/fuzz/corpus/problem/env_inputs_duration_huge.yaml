# a half-sine of 1e20 ms: 6e20 time steps at a 100th of the 60 Hz mode's period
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
  - {name: s, kind: half_sine, axis: y, peak_g: 20, duration_ms: 1e20}
