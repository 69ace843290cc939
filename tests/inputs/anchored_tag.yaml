units: in-lbf
body:
  mass: &m !!float 35
  inertia: [804, 1213, 1035]
