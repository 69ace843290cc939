# The four-mount avionics box of avionics_box_si.yaml, searched for the best
# layout rather than the first that meets its goals: among the layouts that
# meet every goal, the one whose smallest normalized margin (-g over every
# goal item: log distance to a band edge, share above the decoupling
# minimum, log ratio above the separation) is largest, so the layout sits
# in the middle of its goals and survives grommet tolerances.
#
# Check it: `isolayout tolerance results/avionics_margin_study/best.yaml
# --relative 0.10 --samples 5000` (every grommet stiffness at 3 sigma =
# 10 %) keeps every sample inside the goals; see README "Design studies".
name: avionics-margin-study
units: SI
body:
  mass: 4.5                          # kg
  inertia: {Jx: 0.021, Jy: 0.032, Jz: 0.038, Jxy: 0.0012}   # kg m^2
  cg: [0.004, -0.003, 0.0]           # m, model frame
defaults:
  stiffness: [90000, 90000, 120000]  # N/m along the grommet axes
isolators:
  - {name: FL, position: [ 0.11,  0.07, -0.055]}
  - {name: FR, position: [ 0.11, -0.07, -0.055]}
  - {name: RL, position: [-0.11,  0.07, -0.055]}
  - {name: RR, position: [-0.11, -0.07, -0.055]}
damping:
  ratio: 0.08
design:
  variables:
    - {name: xa, set: [FL.x, FR.x, -RL.x, -RR.x], bounds: [0.06, 0.14]}
    - {name: yb, set: [FL.y, -FR.y, RL.y, -RR.y], bounds: [0.04, 0.10]}
    - {name: zp, set: ["*.z"], bounds: [-0.08, -0.01]}
    - {name: kxy, set: ["*.kx", "*.ky"], bounds: [20000, 400000]}
    - {name: kz, set: ["*.kz"], bounds: [20000, 400000]}
  objective: {maximize: margin}
  goals:
    - band: {modes: all, min_hz: 30, max_hz: 75}
    - band: {dof: z, min_hz: 40, max_hz: 55}
    - separation: {min_ratio: 1.05}
    - decoupling: {min_fraction: 0.95, dofs: [z]}
  optimizer: {algorithm: auto, max_evaluations: 20000, max_seconds: 0, seed: 1}
