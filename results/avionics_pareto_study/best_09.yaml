# Written by isolayout.
name: "avionics-pareto-study"
units: SI
body:
  mass: 4.5
  inertia: {tensor: [[0.021000000000000001, -0.0011999999999999999, -0], [-0.0011999999999999999, 0.032000000000000001, -0], [-0, -0, 0.037999999999999999]]}
  cg: [0.0040000000000000001, -0.0030000000000000001, 0]
isolators:
  - {name: "FL", position: [0.089175647444822342, 0.072267952628853993, -0.01], stiffness: [400000, 400000, 28499.616136790923], rotation: [0, 0, 0]}
  - {name: "FR", position: [0.089175647444822342, -0.072267952628853993, -0.01], stiffness: [400000, 400000, 28499.616136790923], rotation: [0, 0, 0]}
  - {name: "RL", position: [-0.089175647444822342, 0.072267952628853993, -0.01], stiffness: [400000, 400000, 28499.616136790923], rotation: [0, 0, 0]}
  - {name: "RR", position: [-0.089175647444822342, -0.072267952628853993, -0.01], stiffness: [400000, 400000, 28499.616136790923], rotation: [0, 0, 0]}
damping:
  ratios: [0.080000000000000002, 0.080000000000000002, 0.080000000000000002, 0.080000000000000002, 0.080000000000000002, 0.080000000000000002]
design:
  variables:
    - {name: "xa", set: ["FL.x", "FR.x", "-RL.x", "-RR.x"], bounds: [0.059999999999999998, 0.14000000000000001], start: 0.089175647444822342}
    - {name: "yb", set: ["FL.y", "-FR.y", "RL.y", "-RR.y"], bounds: [0.040000000000000001, 0.10000000000000001], start: 0.072267952628853993}
    - {name: "zp", set: ["*.z"], bounds: [-0.080000000000000002, -0.01], start: -0.01}
    - {name: "kxy", set: ["*.kx", "*.ky"], bounds: [20000, 400000], start: 400000}
    - {name: "kz", set: ["*.kz"], bounds: [20000, 400000], start: 28499.616136790923}
  goals:
    - {band: {modes: all, min_hz: 25, max_hz: 120, weight: 1, hard: true}}
  objective:
    - {maximize: decoupling}
    - {minimize: grms, environment: "random_z", dof: z}
  optimizer: {algorithm: "auto", max_evaluations: 4000, max_seconds: 0, seed: 1, margin: 0.001}
environments:
  - name: "random_z"
    kind: psd
    axis: z
    psd:
      - [20, 0.01]
      - [80, 0.040000000000000001]
      - [350, 0.040000000000000001]
      - [2000, 0.0070000000000000001]
