# Band study on the seed's Example 1 box (seed Appendix A): place the six
# isolators and choose their stiffnesses so that all six modes land in
# 40-80 Hz, keeping the pattern mirror-symmetric about the YZ plane and the
# same isolator type (shared stiffnesses) at every mount.
name: seed-band-study
units: in-lbf
gravity: 386
body:
  mass: 35
  inertia: [804, 1213, 1035]
defaults:
  stiffness: [1200, 1600, 1200]
isolators:
  - {name: I1, position: [5.0, -3.91, -5.3]}
  - {name: I2, position: [5.0, -3.91, 5.3]}
  - {name: I3, position: [7.1, -3.91, 0]}
  - {name: I4, position: [-5.0, -3.91, 5.3]}
  - {name: I5, position: [-5.0, -3.91, -5.3]}
  - {name: I6, position: [-7.1, -3.91, 0]}
damping:
  ratio: 0.10
design:
  variables:
    - {name: xa, set: [I1.x, I2.x, -I4.x, -I5.x], bounds: [3, 9]}
    - {name: za, set: [I2.z, -I1.z, I4.z, -I5.z], bounds: [3, 8]}
    - {name: xc, set: [I3.x, -I6.x], bounds: [4, 10]}
    - {name: yp, set: ["*.y"], bounds: [-6, -1]}
    - {name: kx, set: ["*.kx"], bounds: [300, 4000]}
    - {name: ky, set: ["*.ky"], bounds: [300, 4000]}
    - {name: kz, set: ["*.kz"], bounds: [300, 4000]}
  goals:
    - band: {modes: all, min_hz: 40, max_hz: 80}
    - separation: {min_ratio: 1.05}
  optimizer: {algorithm: auto, max_evaluations: 20000, max_seconds: 60, seed: 1}
