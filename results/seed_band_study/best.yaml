# Written by isolayout.
name: "seed-band-study"
units: in-lbf
gravity: 386
body:
  mass: 35
  inertia: {tensor: [[804, 0, 0], [0, 1213, 0], [0, 0, 1035]]}
  cg: [0, 0, 0]
isolators:
  - {name: "I1", position: [5.109375, -1.5, -3.5], stiffness: [1217.3553719008264, 3630, 1452.249134948097], rotation: [0, 0, 0]}
  - {name: "I2", position: [5.109375, -1.5, 3.5], stiffness: [1217.3553719008264, 3630, 1452.249134948097], rotation: [0, 0, 0]}
  - {name: "I3", position: [4.8639999999999999, -1.5, 0], stiffness: [1217.3553719008264, 3630, 1452.249134948097], rotation: [0, 0, 0]}
  - {name: "I4", position: [-5.109375, -1.5, 3.5], stiffness: [1217.3553719008264, 3630, 1452.249134948097], rotation: [0, 0, 0]}
  - {name: "I5", position: [-5.109375, -1.5, -3.5], stiffness: [1217.3553719008264, 3630, 1452.249134948097], rotation: [0, 0, 0]}
  - {name: "I6", position: [-4.8639999999999999, -1.5, 0], stiffness: [1217.3553719008264, 3630, 1452.249134948097], rotation: [0, 0, 0]}
damping:
  ratios: [0.10000000000000001, 0.10000000000000001, 0.10000000000000001, 0.10000000000000001, 0.10000000000000001, 0.10000000000000001]
design:
  variables:
    - {name: "xa", set: ["I1.x", "I2.x", "-I4.x", "-I5.x"], bounds: [3, 9], start: 5.109375}
    - {name: "za", set: ["I2.z", "-I1.z", "I4.z", "-I5.z"], bounds: [3, 8], start: 3.5}
    - {name: "xc", set: ["I3.x", "-I6.x"], bounds: [4, 10], start: 4.8639999999999999}
    - {name: "yp", set: ["*.y"], bounds: [-6, -1], start: -1.5}
    - {name: "kx", set: ["*.kx"], bounds: [300, 4000], start: 1217.3553719008264}
    - {name: "ky", set: ["*.ky"], bounds: [300, 4000], start: 3630}
    - {name: "kz", set: ["*.kz"], bounds: [300, 4000], start: 1452.249134948097}
  goals:
    - {band: {modes: all, min_hz: 40, max_hz: 80, weight: 1, hard: false}}
    - {separation: {min_ratio: 1.05, weight: 1, hard: false}}
  optimizer: {algorithm: "auto", max_evaluations: 20000, max_seconds: 60, seed: 1}
