units: in-lbf
body:
  mass: 35
  inertia: {Jx: 804, Jy: 1213, Jz: 1035
isolators:
  - {position: [0, 0, 0], stiffness: [1, 1, 1]}
