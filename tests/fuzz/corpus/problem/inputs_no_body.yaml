units: in-lbf
isolators:
  - {name: A, position: [0, 0, 0], stiffness: [1200, 1600, 1200]}
