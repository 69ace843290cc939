# a start one ulp above the upper bound (as a search in the unit box can report): the message must show the difference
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
design:
  variables:
    - {name: k, set: ["*.ky"], bounds: [482.9, 1644.7], start: 1644.7000000000003}
  goals:
    - band: {modes: all, min_hz: 10, max_hz: 40}
