units: in-lbf
body:
  mass: 35
  inertia:
    tensor:
      - [804, 10, 0]
      - [-10, 1213, 0]
      - [0, 0, 1035]
isolators:
  - {name: A, position: [0, 0, 0], stiffness: [1200, 1600, 1200]}
