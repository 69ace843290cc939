units: SI
body: {mass: 16}
isolators:
  - {name: A, position: [0, 0, 0], stiffness: [1200, 1600, 1200]}
