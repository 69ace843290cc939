# A design with every frame form and the tra goal, for the best.yaml round
# trip (tests/frames_cli_case.sh).
units: mm-N-kg
body:
  mass: 110
  inertia: {tensor: [[4.1e6, 0.2e6, 0.3e6], [0.2e6, 3.2e6, -0.1e6], [0.3e6, -0.1e6, 4.8e6]]}
  crank_axis: [0, 1, 0]
isolators:
  - {name: A, position: [60, 350, 150], stiffness: [150, 100, 250]}
  - {name: B, position: [0, -350, 150], stiffness: [150, 100, 250]}
  - {name: C, position: [-300, 0, -150], stiffness: [100, 80, 90]}
  - {name: D, position: [300, 0, -150], stiffness: [100, 80, 90]}
design:
  variables:
    - {name: xa, set: [A.x], bounds: [-50, 100]}
    - {name: kc, set: [C.kx, D.kx], bounds: [50, 200]}
  goals:
    - tra: {min_fraction: 0.95}
    - decoupling: {min_fraction: 0.8, dofs: [z], frame: {axes: [[0.8, 0.6, 0], [-0.6, 0.8, 0], [0, 0, 1]], origin: [10, 0, 20]}}
    - decoupling: {min_fraction: 0.8, frame: principal}
    - band: {modes: all, min_hz: 4, max_hz: 25}
  optimizer: {max_seconds: 0}
