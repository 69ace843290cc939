units: in-lbf
body:
  mass: 35
  inertia: [804, 1213, 1035]
isolators:
  - name: A
    position: {x: 5, y: -3.91, z: -5.3}
    stiffness: [1200, 1600, 1200]
