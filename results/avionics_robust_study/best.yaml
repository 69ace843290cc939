# Written by isolayout.
name: "avionics-box-si-robust"
units: SI
body:
  mass: 4.5
  inertia: {tensor: [[0.021000000000000001, -0.0011999999999999999, -0], [-0.0011999999999999999, 0.032000000000000001, -0], [-0, -0, 0.037999999999999999]]}
  cg: [0.0040000000000000001, -0.0030000000000000001, 0]
isolators:
  - {name: "FL", position: [0.1121195745745735, 0.073541496060810299, -0.051834287018818294], stiffness: [67820.590667338285, 67820.590667338285, 103857.99525286861], rotation: [0, 0, 0]}
  - {name: "FR", position: [0.1121195745745735, -0.073541496060810299, -0.051834287018818294], stiffness: [67820.590667338285, 67820.590667338285, 103857.99525286861], rotation: [0, 0, 0]}
  - {name: "RL", position: [-0.1121195745745735, 0.073541496060810299, -0.051834287018818294], stiffness: [67820.590667338285, 67820.590667338285, 103857.99525286861], rotation: [0, 0, 0]}
  - {name: "RR", position: [-0.1121195745745735, -0.073541496060810299, -0.051834287018818294], stiffness: [67820.590667338285, 67820.590667338285, 103857.99525286861], rotation: [0, 0, 0]}
damping:
  ratios: [0.080000000000000002, 0.080000000000000002, 0.080000000000000002, 0.080000000000000002, 0.080000000000000002, 0.080000000000000002]
design:
  variables:
    - {name: "xa", set: ["FL.x", "FR.x", "-RL.x", "-RR.x"], bounds: [0.059999999999999998, 0.14000000000000001], start: 0.1121195745745735}
    - {name: "yb", set: ["FL.y", "-FR.y", "RL.y", "-RR.y"], bounds: [0.040000000000000001, 0.10000000000000001], start: 0.073541496060810299}
    - {name: "zp", set: ["*.z"], bounds: [-0.080000000000000002, -0.01], start: -0.051834287018818294}
    - {name: "kxy", set: ["*.kx", "*.ky"], bounds: [20000, 400000], start: 67820.590667338285}
    - {name: "kz", set: ["*.kz"], bounds: [20000, 400000], start: 103857.99525286861}
  goals:
    - {band: {modes: all, min_hz: 30, max_hz: 75, weight: 1, hard: false}}
    - {band: {dof: z, min_hz: 40, max_hz: 55, weight: 1, hard: false}}
    - {separation: {min_ratio: 1.05, weight: 1, hard: false}}
    - {decoupling: {min_fraction: 0.94999999999999996, dofs: [z], weight: 1, hard: false}}
  objective: {maximize: yield}
  robust: {stiffness: 0.10000000000000001, mass: 0, cg: 0, distribution: normal, samples: 64, seed: 1, min_yield: 0, smoothing: 0.002, verify_samples: 10000}
  optimizer: {algorithm: "auto", max_evaluations: 3000, max_seconds: 0, seed: 1, margin: 0.001}
