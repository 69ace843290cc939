# Avionics box on catalog grommets (SI units): the avionics_box_si chassis
# on six mounts.  The front and rear corner pairs are bought parts, chosen
# from a catalog of four grommets (a discrete variable per pair: 16
# combinations); the middle pair is a custom-moulded elastomer whose radial
# rate is a fixed 0.55 of its axial rate (one variable, kr, drives kz and,
# through the factor 0.55, kx and ky), and the mounting plane's height zp is
# free.  Every combination of parts is searched (16 <= max_combinations),
# each with 16000 / 16 = 1000 evaluations.
#
# Goals: every mode in 30-75 Hz, the vertical mode in 40-55 Hz and at least
# 95 % vertical, modes 5 % apart, and (hard) each grommet within its rated
# load under a 3 G vertical static load; among the layouts that meet them
# the objective maximizes the smallest normalized margin inside every goal.
# No time limit (max_seconds 0), so that the committed results reproduce
# bit for bit on a loaded machine.
name: avionics-catalog-study
units: SI
body:
  mass: 4.5                          # kg
  inertia: {Jx: 0.021, Jy: 0.032, Jz: 0.038, Jxy: 0.0012}   # kg m^2
  cg: [0.004, -0.003, 0.0]           # m, model frame
  size: [0.26, 0.18, 0.12]           # m
catalog:                             # N/m along the grommet axes; N; m
  - {part: G-60,  stiffness: [40000, 40000, 60000],   rated_load: 20, sway_space: 0.005, loss_factor: 0.15}
  - {part: G-100, stiffness: [60000, 60000, 90000],   rated_load: 25, sway_space: 0.004, loss_factor: 0.15}
  - {part: G-200, stiffness: [110000, 110000, 160000], rated_load: 45, sway_space: 0.004, loss_factor: 0.12}
  - {part: G-300, stiffness: [170000, 170000, 240000], rated_load: 60, sway_space: 0.003, loss_factor: 0.10}
isolators:
  - {name: FL, position: [ 0.11,  0.07, -0.055], part: G-100}
  - {name: FR, position: [ 0.11, -0.07, -0.055], part: G-100}
  - {name: ML, position: [ 0.0,   0.08, -0.055], stiffness: [33000, 33000, 60000]}
  - {name: MR, position: [ 0.0,  -0.08, -0.055], stiffness: [33000, 33000, 60000]}
  - {name: RL, position: [-0.11,  0.07, -0.055], part: G-100}
  - {name: RR, position: [-0.11, -0.07, -0.055], part: G-100}
damping:
  ratio: 0.08
environments:
  - {name: hold_3g, kind: static, g: [0, 0, -3]}
design:
  variables:
    - {name: front, parts: [G-60, G-100, G-200, G-300], set: [FL, FR]}
    - {name: rear,  parts: [G-60, G-100, G-200, G-300], set: [RL, RR]}
    - {name: kr, set: [ML.kz, MR.kz, 0.55*ML.kx, 0.55*ML.ky, 0.55*MR.kx, 0.55*MR.ky],
       bounds: [20000, 300000]}
    - {name: zp, set: ["*.z"], bounds: [-0.08, -0.01]}
  goals:
    - band: {modes: all, min_hz: 30, max_hz: 75}
    - band: {dof: z, min_hz: 40, max_hz: 55}
    - separation: {min_ratio: 1.05}
    - decoupling: {min_fraction: 0.95, dofs: [z]}
    - isolator_load: {environment: hold_3g, max_fraction: 1, hard: true}
  objective: {maximize: margin}
  optimizer: {algorithm: auto, max_evaluations: 16000, max_seconds: 0, seed: 1}
