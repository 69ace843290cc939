# a mount_force objective takes no limit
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
damping: {ratio: 0.05}
environments:
  - {name: torque, kind: static, moment: [0, 0, 40]}
design:
  variables:
    - {name: k, set: ["*.ky"], bounds: [100, 3000]}
  goals:
    - band: {modes: all, min_hz: 0.1, max_hz: 1000}
  objective: {minimize: mount_force, environment: torque, max: 10}
