# Written by isolayout.
name: "avionics-margin-study"
units: SI
body:
  mass: 4.5
  inertia: {tensor: [[0.021000000000000001, -0.0011999999999999999, -0], [-0.0011999999999999999, 0.032000000000000001, -0], [-0, -0, 0.037999999999999999]]}
  cg: [0.0040000000000000001, -0.0030000000000000001, 0]
isolators:
  - {name: "FL", position: [0.11302710190562118, 0.074465361907376182, -0.05470085673644369], stiffness: [68499.029630265664, 68499.029630265664, 102395.4305346255], rotation: [0, 0, 0]}
  - {name: "FR", position: [0.11302710190562118, -0.074465361907376182, -0.05470085673644369], stiffness: [68499.029630265664, 68499.029630265664, 102395.4305346255], rotation: [0, 0, 0]}
  - {name: "RL", position: [-0.11302710190562118, 0.074465361907376182, -0.05470085673644369], stiffness: [68499.029630265664, 68499.029630265664, 102395.4305346255], rotation: [0, 0, 0]}
  - {name: "RR", position: [-0.11302710190562118, -0.074465361907376182, -0.05470085673644369], stiffness: [68499.029630265664, 68499.029630265664, 102395.4305346255], rotation: [0, 0, 0]}
damping:
  ratios: [0.080000000000000002, 0.080000000000000002, 0.080000000000000002, 0.080000000000000002, 0.080000000000000002, 0.080000000000000002]
design:
  variables:
    - {name: "xa", set: ["FL.x", "FR.x", "-RL.x", "-RR.x"], bounds: [0.059999999999999998, 0.14000000000000001], start: 0.11302710190562118}
    - {name: "yb", set: ["FL.y", "-FR.y", "RL.y", "-RR.y"], bounds: [0.040000000000000001, 0.10000000000000001], start: 0.074465361907376182}
    - {name: "zp", set: ["*.z"], bounds: [-0.080000000000000002, -0.01], start: -0.05470085673644369}
    - {name: "kxy", set: ["*.kx", "*.ky"], bounds: [20000, 400000], start: 68499.029630265664}
    - {name: "kz", set: ["*.kz"], bounds: [20000, 400000], start: 102395.4305346255}
  goals:
    - {band: {modes: all, min_hz: 30, max_hz: 75, weight: 1, hard: false}}
    - {band: {dof: z, min_hz: 40, max_hz: 55, weight: 1, hard: false}}
    - {separation: {min_ratio: 1.05, weight: 1, hard: false}}
    - {decoupling: {min_fraction: 0.94999999999999996, dofs: [z], weight: 1, hard: false}}
  objective: {maximize: margin}
  optimizer: {algorithm: "auto", max_evaluations: 20000, max_seconds: 0, seed: 1, margin: 0.001}
