# Qualification environments for the four-mount avionics box (SI).  The same
# chassis as problems/avionics_box_si.yaml, with grommet limits from the
# vendor sheet (rated load 180 N, 6 mm of sway space) and the environments
# of its qualification spec:
#   random_z   random vibration along z (a 6 GRMS, 20-2000 Hz profile)
#   shock_z    20 G, 11 ms half-sine shock along z
#   pyro_z     a recorded shock along z (problems/shock_z.csv, time s, G)
#   sine_x     1 G sine sweep along x, 5-500 Hz
#   crash      quasi-static crash load factors (9 G forward, 3 G down, 1.5 G side)
# The design section moves the mounts and chooses the grommet stiffness so
# that the modes stay in band, the box sees at most 3.0 GRMS at its CG in the
# random environment and at most 28 G in the shock, no grommet uses more than
# 70 % of its sway space in the shock, and none is loaded past its rating in
# the crash case.
#
# The goals pull against each other: softer grommets lower the random
# response and the shock peak but use more sway space.  With 60 % of the
# sway space the search ends on the boundary of all four goals (infeasible by
# a hair); with 70 % auto finds a layout meeting all of them, reported in
# results/avionics_environments/.
name: avionics-environments
units: SI
body:
  mass: 4.5
  inertia: {Jx: 0.021, Jy: 0.032, Jz: 0.038, Jxy: 0.0012}
  cg: [0.004, -0.003, 0.0]
defaults:
  stiffness: [90000, 90000, 120000]
  rated_load: 180        # N
  sway_space: 0.006      # m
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
  - {name: shock_z, kind: half_sine, axis: z, peak_g: 20, duration_ms: 11}
  - {name: pyro_z, kind: time_history, axis: z, file: shock_z.csv}
  - {name: sine_x, kind: sine, axis: x, amplitude_g: 1, frequency_hz: [5, 500]}
  - {name: crash, kind: static, g: [9, 1.5, -3]}
design:
  variables:
    - {name: xa, set: [FL.x, FR.x, -RL.x, -RR.x], bounds: [0.06, 0.14]}
    - {name: yb, set: [FL.y, -FR.y, RL.y, -RR.y], bounds: [0.04, 0.10]}
    - {name: zp, set: ["*.z"], bounds: [-0.08, -0.01]}
    - {name: kxy, set: ["*.kx", "*.ky"], bounds: [20000, 400000]}
    - {name: kz, set: ["*.kz"], bounds: [20000, 400000]}
  goals:
    - band: {modes: all, min_hz: 25, max_hz: 90}
    - grms: {environment: random_z, dof: z, max: 3.0}
    - peak_acceleration: {environment: shock_z, dof: z, max_g: 28}
    - sway: {environment: shock_z, max_fraction: 0.7}
    - isolator_load: {environment: crash, max_fraction: 1.0, hard: true}
  optimizer: {algorithm: auto, max_evaluations: 20000, max_seconds: 60, seed: 1}
