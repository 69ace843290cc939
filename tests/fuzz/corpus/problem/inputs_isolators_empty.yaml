units: in-lbf
body:
  mass: 35
  inertia: [804, 1213, 1035]
isolators: []
