# Written by isolayout.
name: "powertrain-tra-study"
units: mm-N-kg
body:
  mass: 128
  inertia: {tensor: [[4900000, -350000, 620000], [-350000, 3600000, -280000], [620000, -280000, 5800000]]}
  cg: [0, 0, 0]
  size: [560, 820, 620]
  crank_axis: [0, 1, 0]
isolators:
  - {name: "ENG", position: [43.574973210656907, 390, 122.20597562650904], stiffness: [60.344980258640767, 110, 204.04361247498687], axes: [[0.96592583580366453, 0, -0.25881900959356163], [0, 1, 0], [0.25881900959356163, 0, 0.96592583580366453]], dynamic_factor: 1.3, loss_factor: 0.12}
  - {name: "TRN", position: [-79.999999999968423, -400, 122.20597562650904], stiffness: [60.344980258640767, 100, 124.06795790074281], axes: [[0.96592583580366453, 0, 0.25881900959356163], [0, 1, 0], [-0.25881900959356163, 0, 0.96592583580366453]], dynamic_factor: 1.3, loss_factor: 0.12}
  - {name: "FRT", position: [-301.64998807174936, 30, -150], stiffness: [190.60780843718268, 60, 112.5136030316939], axes: [[0.86602540283832896, 0, 0.50000000163871006], [0, 1, 0], [-0.50000000163871006, 0, 0.86602540283832896]], dynamic_factor: 1.5, loss_factor: 0.25}
  - {name: "RR", position: [397.76268460187578, -20, -170], stiffness: [190.60780843718268, 70, 112.5136030316939], axes: [[0.86602540283832896, 0, -0.50000000163871006], [0, 1, 0], [0.50000000163871006, 0, 0.86602540283832896]], dynamic_factor: 1.5, loss_factor: 0.25}
damping:
  ratios: [0.080000000000000002, 0.080000000000000002, 0.080000000000000002, 0.080000000000000002, 0.080000000000000002, 0.080000000000000002]
design:
  variables:
    - {name: "x_eng", set: ["ENG.x"], bounds: [-80, 120], start: 43.574973210656907}
    - {name: "x_trn", set: ["TRN.x"], bounds: [-80, 120], start: -79.999999999968423}
    - {name: "z_mounts", set: ["ENG.z", "TRN.z"], bounds: [100, 220], start: 122.20597562650904}
    - {name: "x_frt", set: ["FRT.x"], bounds: [-400, -250], start: -301.64998807174936}
    - {name: "x_rr", set: ["RR.x"], bounds: [250, 420], start: 397.76268460187578}
    - {name: "kz_eng", set: ["ENG.kz"], bounds: [120, 450], start: 204.04361247498687}
    - {name: "kz_trn", set: ["TRN.kz"], bounds: [120, 450], start: 124.06795790074281}
    - {name: "kx_eng", set: ["ENG.kx", "TRN.kx"], bounds: [60, 300], start: 60.344980258640767}
    - {name: "kx_rod", set: ["FRT.kx", "RR.kx"], bounds: [60, 250], start: 190.60780843718268}
    - {name: "kz_rod", set: ["FRT.kz", "RR.kz"], bounds: [60, 250], start: 112.5136030316939}
  goals:
    - {tra: {min_fraction: 0.94999999999999996, weight: 1, hard: false}}
    - {band: {modes: all, min_hz: 5, max_hz: 18, weight: 1, hard: true}}
    - {decoupling: {min_fraction: 0.84999999999999998, dofs: [z], frame: tra, weight: 1, hard: false}}
    - {separation: {min_ratio: 1.05, weight: 1, hard: false}}
  objective: {maximize: margin}
  optimizer: {algorithm: "auto", max_evaluations: 6000, max_seconds: 0, seed: 1, margin: 0.001}
