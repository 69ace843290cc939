# frames: a named frame must be the {axes, origin} form
units: SI
body: {mass: 4.7, inertia: [0.031, 0.047, 0.058]}
defaults: {stiffness: [61000, 83000, 127000]}
isolators:
  - {name: A, position: [0.12, 0.085, -0.05]}
  - {name: B, position: [0.12, -0.085, -0.05]}
  - {name: C, position: [-0.12, 0.085, -0.05]}
  - {name: D, position: [-0.12, -0.085, -0.05]}
frames:
  side: principal
