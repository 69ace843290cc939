# Decoupling study: a 24 kg instrument on eight isolators in two groups
# (four outer corner mounts, four inner mounts), 15 variables.  Goal: each
# of the six modes at least 90 % in one DOF (by kinetic energy), all modes in
# 8-30 Hz, modes at least 8 % apart; the band is a hard goal.
#
# Feasible because the mounts may tilt (focalized mounting): with every mount
# in one plane below the CG, the x-ry and y-rx couplings are fixed by the
# plane height, and no in-plane move or stiffness change removes them.
# Tilting the mounts about the x and y axes (rx, ry variables) and letting the
# two groups sit at different heights moves the elastic centre onto the CG,
# which is what decouples the rocking modes.
name: decoupling-study
units: SI
body:
  mass: 24.0                                      # kg
  inertia: {Jx: 0.62, Jy: 0.95, Jz: 1.10, Jxz: 0.03}   # kg m^2
  cg: [0.01, 0.0, 0.16]                           # m
defaults:
  stiffness: [40000, 40000, 60000]                # N/m
isolators:
  - {name: O1, position: [ 0.25,  0.16, 0.0]}
  - {name: O2, position: [ 0.25, -0.16, 0.0]}
  - {name: O3, position: [-0.25,  0.16, 0.0]}
  - {name: O4, position: [-0.25, -0.16, 0.0]}
  - {name: N1, position: [ 0.10,  0.16, 0.0]}
  - {name: N2, position: [ 0.10, -0.16, 0.0]}
  - {name: N3, position: [-0.10,  0.16, 0.0]}
  - {name: N4, position: [-0.10, -0.16, 0.0]}
damping:
  ratio: 0.06
design:
  variables:
    - {name: xo, set: [O1.x, O2.x, -O3.x, -O4.x], bounds: [0.18, 0.30]}
    - {name: xn, set: [N1.x, N2.x, -N3.x, -N4.x], bounds: [0.04, 0.16]}
    - {name: yo, set: [O1.y, -O2.y, O3.y, -O4.y], bounds: [0.10, 0.22]}
    - {name: yn, set: [N1.y, -N2.y, N3.y, -N4.y], bounds: [0.10, 0.22]}
    - {name: zo, set: [O1.z, O2.z, O3.z, O4.z], bounds: [0.0, 0.12]}
    - {name: zn, set: [N1.z, N2.z, N3.z, N4.z], bounds: [0.0, 0.12]}
    - {name: tilt_o, set: [O1.rx, -O2.rx, O3.rx, -O4.rx], bounds: [-40, 40]}
    - {name: tilt_n, set: [N1.rx, -N2.rx, N3.rx, -N4.rx], bounds: [-40, 40]}
    - {name: pitch_o, set: [-O1.ry, -O2.ry, O3.ry, O4.ry], bounds: [-40, 40]}
    - {name: kxo, set: [O1.kx, O2.kx, O3.kx, O4.kx], bounds: [5000, 120000]}
    - {name: kyo, set: [O1.ky, O2.ky, O3.ky, O4.ky], bounds: [5000, 120000]}
    - {name: kzo, set: [O1.kz, O2.kz, O3.kz, O4.kz], bounds: [5000, 120000]}
    - {name: kxn, set: [N1.kx, N2.kx, N3.kx, N4.kx], bounds: [5000, 120000]}
    - {name: kyn, set: [N1.ky, N2.ky, N3.ky, N4.ky], bounds: [5000, 120000]}
    - {name: kzn, set: [N1.kz, N2.kz, N3.kz, N4.kz], bounds: [5000, 120000]}
  goals:
    - decoupling: {min_fraction: 0.90}
    - band: {modes: all, min_hz: 8, max_hz: 30, hard: true}
    - separation: {min_ratio: 1.08}
  optimizer: {algorithm: auto, max_evaluations: 20000, max_seconds: 60, seed: 1}
