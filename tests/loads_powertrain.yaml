# A symmetric powertrain-like layout with loads on the body: a static torque, a force off the CG
# with gravity, an idle firing torque sweep and a road-load force PSD at an isolator.
units: SI
body: {mass: 12.5, inertia: [2.385, 3.17, 2.71]}
defaults: {stiffness: [31000, 47000, 39000], loss_factor: 0.1}
isolators:
  - {name: I1, position: [0.31, 0, 0.23]}
  - {name: I2, position: [0.31, 0, -0.23]}
  - {name: I3, position: [-0.31, 0, 0.23]}
  - {name: I4, position: [-0.31, 0, -0.23]}
damping: {ratio: 0.05}
environments:
  - {name: torque, kind: static, moment: [0, 0, 40]}
  - {name: push, kind: static, g: [0, -1, 0], force: [100, 0, 0], at: [0, 0.137, 0]}
  - {name: idle, kind: sine, moment: [0, 0, 40], frequency_hz: [20, 60]}
  - {name: road, kind: psd, force: [0, 1, 0], at: [0.31, 0, 0.23], psd: [[5, 2], [50, 0.5]]}
  - {name: vib, kind: sine, axis: y, amplitude_g: 1, frequency_hz: [5, 200]}
