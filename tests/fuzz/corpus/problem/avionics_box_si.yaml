# Four-mount avionics box (SI units).  A 4.5 kg chassis with its CG
# 55 mm above the mounting plane and slightly off centre; four elastomer
# grommets at the base corners, one isolator type (shared stiffnesses).
# Goal: every mode between 30 and 75 Hz (above the airframe's low-frequency
# content, an octave below the chassis' first hard-mounted mode near 160 Hz),
# the vertical (z) mode in 40-55 Hz and at least 95 % vertical, and modes at
# least 5 % apart.
#
# Feasible because the mount height is a variable: with all four mounts in
# one plane below the CG, the x-ry and y-rx pairs couple through that height,
# and their frequency ratio is fixed by it; letting the plane move (zp) and
# the footprint change (xa, yb) lets the rocking modes rise into the band.
name: avionics-box-si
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
  goals:
    - band: {modes: all, min_hz: 30, max_hz: 75}
    - band: {dof: z, min_hz: 40, max_hz: 55}
    - separation: {min_ratio: 1.05}
    - decoupling: {min_fraction: 0.95, dofs: [z]}
  optimizer: {algorithm: auto, max_evaluations: 20000, max_seconds: 60, seed: 1}
