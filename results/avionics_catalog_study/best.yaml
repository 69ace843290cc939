# Written by isolayout.
name: "avionics-catalog-study"
units: SI
body:
  mass: 4.5
  inertia: {tensor: [[0.021000000000000001, -0.0011999999999999999, -0], [-0.0011999999999999999, 0.032000000000000001, -0], [-0, -0, 0.037999999999999999]]}
  cg: [0.0040000000000000001, -0.0030000000000000001, 0]
  size: [0.26000000000000001, 0.17999999999999999, 0.12]
catalog:
  - {part: "G-60", stiffness: [40000, 40000, 60000], rated_load: 20, sway_space: 0.0050000000000000001, loss_factor: 0.14999999999999999}
  - {part: "G-100", stiffness: [60000, 60000, 90000], rated_load: 25, sway_space: 0.0040000000000000001, loss_factor: 0.14999999999999999}
  - {part: "G-200", stiffness: [110000, 110000, 160000], rated_load: 45, sway_space: 0.0040000000000000001, loss_factor: 0.12}
  - {part: "G-300", stiffness: [170000, 170000, 240000], rated_load: 60, sway_space: 0.0030000000000000001, loss_factor: 0.10000000000000001}
isolators:
  - {name: "FL", position: [0.11, 0.070000000000000007, -0.056159269662124908], part: "G-60", rotation: [0, 0, 0]}
  - {name: "FR", position: [0.11, -0.070000000000000007, -0.056159269662124908], part: "G-60", rotation: [0, 0, 0]}
  - {name: "ML", position: [0, 0.080000000000000002, -0.056159269662124908], stiffness: [80997.313140066879, 80997.313140066879, 147267.84207284887], rotation: [0, 0, 0]}
  - {name: "MR", position: [0, -0.080000000000000002, -0.056159269662124908], stiffness: [80997.313140066879, 80997.313140066879, 147267.84207284887], rotation: [0, 0, 0]}
  - {name: "RL", position: [-0.11, 0.070000000000000007, -0.056159269662124908], part: "G-60", rotation: [0, 0, 0]}
  - {name: "RR", position: [-0.11, -0.070000000000000007, -0.056159269662124908], part: "G-60", rotation: [0, 0, 0]}
damping:
  ratios: [0.080000000000000002, 0.080000000000000002, 0.080000000000000002, 0.080000000000000002, 0.080000000000000002, 0.080000000000000002]
design:
  variables:
    - {name: "front", parts: ["G-60", "G-100", "G-200", "G-300"], set: ["FL", "FR"], start: "G-60"}
    - {name: "rear", parts: ["G-60", "G-100", "G-200", "G-300"], set: ["RL", "RR"], start: "G-60"}
    - {name: "kr", set: ["ML.kz", "MR.kz", "0.55*ML.kx", "0.55*ML.ky", "0.55*MR.kx", "0.55*MR.ky"], bounds: [20000, 300000], start: 147267.84207284887}
    - {name: "zp", set: ["*.z"], bounds: [-0.080000000000000002, -0.01], start: -0.056159269662124908}
  goals:
    - {band: {modes: all, min_hz: 30, max_hz: 75, weight: 1, hard: false}}
    - {band: {dof: z, min_hz: 40, max_hz: 55, weight: 1, hard: false}}
    - {separation: {min_ratio: 1.05, weight: 1, hard: false}}
    - {decoupling: {min_fraction: 0.94999999999999996, dofs: [z], weight: 1, hard: false}}
    - {isolator_load: {environment: "hold_3g", max_fraction: 1, weight: 1, hard: true}}
  objective: {maximize: margin}
  optimizer: {algorithm: "auto", max_evaluations: 16000, max_seconds: 0, seed: 1, margin: 0.001, max_combinations: 256}
environments:
  - name: "hold_3g"
    kind: static
    g: [0, 0, -3]
