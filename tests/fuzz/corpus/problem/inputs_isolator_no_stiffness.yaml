units: in-lbf
body:
  mass: 35
  inertia: [804, 1213, 1035]
isolators:
  - {name: A, position: [5, -3.91, -5.3], stiffness: [1200, 1600, 1200]}
  - {name: B, position: [-5, -3.91, 5.3]}
