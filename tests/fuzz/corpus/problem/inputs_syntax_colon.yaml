units: in-lbf
body: mass: 35
isolators:
  - {position: [0, 0, 0], stiffness: [1, 1, 1]}
