# a factor of 0
units: SI
body:
  mass: 4.5
  inertia: [0.021, 0.032, 0.038]
catalog:
  - {part: G-100, stiffness: [60000, 60000, 90000], rated_load: 25}
  - {part: G-200, stiffness: [110000, 110000, 160000], rated_load: 45}
isolators:
  - {name: FL, position: [0.11, 0.07, -0.055], part: G-100}
  - {name: FR, position: [0.11, -0.07, -0.055], part: G-100}
  - {name: RL, position: [-0.11, 0.07, -0.055], stiffness: [60000, 60000, 90000]}
  - {name: RR, position: [-0.11, -0.07, -0.055], stiffness: [60000, 60000, 90000]}
design:
  variables:
    - {name: kr, set: [RL.kz, 0*RL.kx], bounds: [1e4, 2e5]}
  goals:
    - band: {modes: all, min_hz: 10, max_hz: 90}
