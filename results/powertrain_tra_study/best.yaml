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
  - {name: "ENG", position: [48.507950597724573, 390, 129.9281253648133], stiffness: [60.149098684505624, 110, 200.03190131021836], axes: [[0.96592583580366453, 0, -0.25881900959356163], [0, 1, 0], [0.25881900959356163, 0, 0.96592583580366453]], dynamic_factor: 1.3, loss_factor: 0.12}
  - {name: "TRN", position: [-79.981238379596917, -400, 129.9281253648133], stiffness: [60.149098684505624, 100, 120.16391611214546], axes: [[0.96592583580366453, 0, 0.25881900959356163], [0, 1, 0], [-0.25881900959356163, 0, 0.96592583580366453]], dynamic_factor: 1.3, loss_factor: 0.12}
  - {name: "FRT", position: [-319.75702553568715, 30, -150], stiffness: [178.05752907066397, 60, 107.80500838396564], axes: [[0.86602540283832896, 0, 0.50000000163871006], [0, 1, 0], [-0.50000000163871006, 0, 0.86602540283832896]], dynamic_factor: 1.5, loss_factor: 0.25}
  - {name: "RR", position: [390.41778445137049, -20, -170], stiffness: [178.05752907066397, 70, 107.80500838396564], axes: [[0.86602540283832896, 0, -0.50000000163871006], [0, 1, 0], [0.50000000163871006, 0, 0.86602540283832896]], dynamic_factor: 1.5, loss_factor: 0.25}
damping:
  ratios: [0.080000000000000002, 0.080000000000000002, 0.080000000000000002, 0.080000000000000002, 0.080000000000000002, 0.080000000000000002]
design:
  variables:
    - {name: "x_eng", set: ["ENG.x"], bounds: [-80, 120], start: 48.507950597724573}
    - {name: "x_trn", set: ["TRN.x"], bounds: [-80, 120], start: -79.981238379596917}
    - {name: "z_mounts", set: ["ENG.z", "TRN.z"], bounds: [100, 220], start: 129.9281253648133}
    - {name: "x_frt", set: ["FRT.x"], bounds: [-400, -250], start: -319.75702553568715}
    - {name: "x_rr", set: ["RR.x"], bounds: [250, 420], start: 390.41778445137049}
    - {name: "kz_eng", set: ["ENG.kz"], bounds: [120, 450], start: 200.03190131021836}
    - {name: "kz_trn", set: ["TRN.kz"], bounds: [120, 450], start: 120.16391611214546}
    - {name: "kx_eng", set: ["ENG.kx", "TRN.kx"], bounds: [60, 300], start: 60.149098684505624}
    - {name: "kx_rod", set: ["FRT.kx", "RR.kx"], bounds: [60, 250], start: 178.05752907066397}
    - {name: "kz_rod", set: ["FRT.kz", "RR.kz"], bounds: [60, 250], start: 107.80500838396564}
  goals:
    - {tra: {min_fraction: 0.94999999999999996, weight: 1, hard: false}}
    - {band: {modes: all, min_hz: 5, max_hz: 18, weight: 1, hard: true}}
    - {decoupling: {min_fraction: 0.84999999999999998, dofs: [z], frame: tra, weight: 1, hard: false}}
    - {separation: {min_ratio: 1.05, weight: 1, hard: false}}
    - {mount_force: {environment: "drive_torque", max: 2500, weight: 1, hard: false}}
    - {mount_force: {environment: "idle_firing", max: 70, weight: 1, hard: false}}
  objective: {maximize: margin}
  optimizer: {algorithm: "auto", max_evaluations: 6000, max_seconds: 0, seed: 1, margin: 0.001}
environments:
  - name: "drive_torque"
    kind: static
    force: [0, 0, 0]
    moment: [0, 1600000, 0]
    g: [0, 0, 1]
  - name: "idle_firing"
    kind: sine
    force: [0, 0, 0]
    moment: [0, 30000, 0]
    frequency_hz: [20, 30]
