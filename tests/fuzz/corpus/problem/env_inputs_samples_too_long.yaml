# a record of 10000 s: more time steps than a transient takes at a 100th of the 60 Hz period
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
  - {name: t, kind: time_history, axis: z, samples: [[0, 0], [0.001, 5], [10000, 0]]}
