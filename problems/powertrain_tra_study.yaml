# Powertrain study: a 128 kg transverse four-cylinder engine and gearbox on
# four mounts (engine-side and gearbox-side mounts near the crank axis, a
# front and a rear roll restrictor below it), in mm-N-kg.  The inertia
# tensor is full (products of inertia from CAD), so the torque roll axis
# (TRA: the axis the free powertrain turns about under a torque about the
# crankshaft, along J^-1 e_crank) is not the crank axis.
#
# Goals: the roll mode (the mode assigned to rotation about the TRA in the
# tra frame) at least 95 % rotation about the TRA, so the idle and drive
# torque pulses excite one mode only; every mode in 5-18 Hz (below the
# 25 Hz second order of a 750 rpm idle, above the body's road inputs);
# the bounce mode at least 85 % vertical in the TRA frame; modes at least
# 5 % apart (two close modes would mix: their shares are not those of one).
#
# Mount data are of the published kind (rubber mounts of a few hundred
# N/mm dynamic rate, loss factors 0.1-0.25, inclined mount axes given as
# direction cosines from CAD).
#
# Load cases: the drive torque (first gear at full load: about 1.6 kN m
# of reaction torque about the crank axis, with the powertrain's weight)
# and the idle firing torque (a 30 N m pulsation at the second order of a
# 600-900 rpm idle, 20-30 Hz).  The goals hold the largest mount force
# under each: what the mounts pass into the body structure.
name: powertrain-tra-study
units: mm-N-kg
body:
  mass: 128                                   # kg
  inertia: {tensor: [[ 4.9e6, -0.35e6,  0.62e6],
                     [-0.35e6, 3.6e6,  -0.28e6],
                     [ 0.62e6, -0.28e6, 5.8e6]]}   # kg mm^2, about the CG
  cg: [0, 0, 0]                               # mm
  crank_axis: [0, 1, 0]                       # transverse engine: crank along y
  size: [560, 820, 620]                       # mm, for the pictures
isolators:
  - name: ENG                                 # engine-side mount, on the crank axis side
    position: [40, 390, 170]
    stiffness: [160, 110, 260]                # N/mm, dynamic
    dynamic_factor: 1.3
    loss_factor: 0.12
    axes: [[0.9659258, 0, -0.2588190], [0, 1, 0], [0.2588190, 0, 0.9659258]]   # 15 deg about y
  - name: TRN                                 # gearbox-side mount
    position: [10, -400, 160]
    stiffness: [150, 100, 240]
    dynamic_factor: 1.3
    loss_factor: 0.12
    axes: [[0.9659258, 0, 0.2588190], [0, 1, 0], [-0.2588190, 0, 0.9659258]]   # -15 deg about y
  - name: FRT                                 # front roll restrictor, below the crank
    position: [-330, 30, -150]
    stiffness: [90, 60, 80]
    dynamic_factor: 1.5
    loss_factor: 0.25
    axes: [[0.8660254, 0, 0.5], [0, 1, 0], [-0.5, 0, 0.8660254]]            # -30 deg about y
  - name: RR                                  # rear roll restrictor (torque rod end)
    position: [350, -20, -170]
    stiffness: [110, 70, 90]
    dynamic_factor: 1.5
    loss_factor: 0.25
    axes: [[0.8660254, 0, -0.5], [0, 1, 0], [0.5, 0, 0.8660254]]            # 30 deg about y
damping:
  ratio: 0.08
environments:
  - {name: drive_torque, kind: static, g: [0, 0, 1], moment: [0, 1.6e6, 0]}   # N mm
  - {name: idle_firing, kind: sine, moment: [0, 3.0e4, 0], frequency_hz: [20, 30]}
design:
  variables:
    - {name: x_eng, set: [ENG.x], bounds: [-80, 120]}
    - {name: x_trn, set: [TRN.x], bounds: [-80, 120]}
    - {name: z_mounts, set: [ENG.z, TRN.z], bounds: [100, 220]}
    - {name: x_frt, set: [FRT.x], bounds: [-400, -250]}
    - {name: x_rr, set: [RR.x], bounds: [250, 420]}
    - {name: kz_eng, set: [ENG.kz], bounds: [120, 450]}
    - {name: kz_trn, set: [TRN.kz], bounds: [120, 450]}
    - {name: kx_eng, set: [ENG.kx, TRN.kx], bounds: [60, 300]}
    - {name: kx_rod, set: [FRT.kx, RR.kx], bounds: [60, 250]}
    - {name: kz_rod, set: [FRT.kz, RR.kz], bounds: [60, 250]}
  goals:
    - tra: {min_fraction: 0.95}
    - band: {modes: all, min_hz: 5, max_hz: 18, hard: true}
    - decoupling: {min_fraction: 0.85, dofs: [z], frame: tra}
    - separation: {min_ratio: 1.05}             # so that the shares are those of one mode
    - mount_force: {environment: drive_torque, max: 2500}   # N, the largest mount's
    - mount_force: {environment: idle_firing, max: 70}      # N amplitude
  objective: {maximize: margin}                 # centre the layout inside its goals
  optimizer: {algorithm: auto, max_evaluations: 6000, max_seconds: 0, seed: 1}
