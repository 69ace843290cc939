# A base problem with an error: the body's mass is negative.
units: in-lbf
body:
  mass: -35
  inertia: [804, 1213, 1035]
isolators:
  - {name: I1, position: [5, -3.91, -5.3], stiffness: [1200, 1600, 1200]}
