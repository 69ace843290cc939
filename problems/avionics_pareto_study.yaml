# Trade-off study: the four-mount avionics box of
# problems/avionics_environments.yaml in its random vibration environment.
# Two objectives pull against each other: decoupled modes (each mode's
# kinetic energy in one DOF) want the mounts' elastic centre on the CG and
# a stiffness mix that the random response does not favour, and a low GRMS
# at the CG along z wants soft mounts low in the band.  `isolayout pareto`
# draws the front between them by the epsilon-constraint method
# (docs/optimizer.md "Two objectives"); results/avionics_pareto_study/.
# The band stays a hard goal at every point.  max_seconds: 0, so the
# result does not depend on the machine's speed or load.
name: avionics-pareto-study
units: SI
body:
  mass: 4.5
  inertia: {Jx: 0.021, Jy: 0.032, Jz: 0.038, Jxy: 0.0012}
  cg: [0.004, -0.003, 0.0]
defaults:
  stiffness: [90000, 90000, 120000]
isolators:
  - {name: FL, position: [ 0.11,  0.07, -0.055]}
  - {name: FR, position: [ 0.11, -0.07, -0.055]}
  - {name: RL, position: [-0.11,  0.07, -0.055]}
  - {name: RR, position: [-0.11, -0.07, -0.055]}
damping:
  ratio: 0.08
environments:
  - {name: random_z, kind: psd, axis: z,
     psd: [[20, 0.01], [80, 0.04], [350, 0.04], [2000, 0.007]]}
design:
  variables:
    - {name: xa, set: [FL.x, FR.x, -RL.x, -RR.x], bounds: [0.06, 0.14]}
    - {name: yb, set: [FL.y, -FR.y, RL.y, -RR.y], bounds: [0.04, 0.10]}
    - {name: zp, set: ["*.z"], bounds: [-0.08, -0.01]}
    - {name: kxy, set: ["*.kx", "*.ky"], bounds: [20000, 400000]}
    - {name: kz, set: ["*.kz"], bounds: [20000, 400000]}
  goals:
    - band: {modes: all, min_hz: 25, max_hz: 120, hard: true}
  objective:
    - {maximize: decoupling}
    - {minimize: grms, environment: random_z, dof: z}
  optimizer: {algorithm: auto, max_evaluations: 4000, max_seconds: 0, seed: 1}
