# Every mount-model key and mm-N-kg through optimize: best.yaml must keep them
# (tests/mount_cli_case.sh optimize_best_yaml_round_trip).
units: mm-N-kg
body: {mass: 23.9, inertia: [7.1e5, 9.3e5, 1.22e6]}
defaults: {stiffness: [41, 41, 63], loss_factor: 0.15, dynamic_factor: 1.3}
isolators:
  - {name: A, position: [200, 150, -100], axes: [[0, 1, 0], [-1, 0, 0], [0, 0, 1]]}
  - {name: B, position: [-200, 150, -100], rotation: [10, 20, 30], rotation_order: xyz}
  - {name: C, position: [200, -150, -100], static_stiffness: [30, 30, 45]}
  - {name: D, position: [-200, -150, -100]}
damping: {ratio: 0.02}
environments:
  - {name: s, kind: sine, axis: z, amplitude_g: 1, frequency_hz: [2, 200]}
  - {name: g, kind: static, g: [0, 0, -1]}
design:
  variables:
    - {name: kz, set: ["*.kz"], bounds: [20, 200]}
  goals:
    - band: {dof: z, min_hz: 20, max_hz: 25}
  optimizer: {algorithm: auto, max_evaluations: 300, max_seconds: 10, seed: 1}
