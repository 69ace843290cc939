# part: without a catalog section
units: SI
body:
  mass: 4.5
  inertia: [0.021, 0.032, 0.038]
isolators:
  - {name: FL, position: [0.11, 0.07, -0.055], part: G-100}
  - {name: FR, position: [0.11, -0.07, -0.055], part: G-100}
  - {name: RL, position: [-0.11, 0.07, -0.055], stiffness: [60000, 60000, 90000]}
  - {name: RR, position: [-0.11, -0.07, -0.055], stiffness: [60000, 60000, 90000]}
