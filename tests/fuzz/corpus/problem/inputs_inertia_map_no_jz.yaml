units: in-lbf
body:
  mass: 35
  inertia: {Jx: 804, Jy: 1213, Jxy: 5}
isolators:
  - {name: A, position: [0, 0, 0], stiffness: [1200, 1600, 1200]}
