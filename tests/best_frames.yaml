# The body of frames_named.yaml with a design whose goal names a frame, for
# best.yaml keeping the problem's frames: section (tests/best_frames_case.sh).
units: SI
body:
  mass: 4.7
  inertia: {tensor: [[0.035, -0.0069282032302755096, 0.0], [-0.0069282032302755096, 0.043000000000000003, 0.0], [0.0, 0.0, 0.058]]}
defaults:
  stiffness: [61000, 83000, 127000]
  axes: [[0.8660254037844387, 0.5, 0], [-0.5, 0.8660254037844387, 0], [0, 0, 1]]
isolators:
  - {name: M1, position: [0.061423048454132635, 0.1336121593216773, 0.05]}
  - {name: M2, position: [0.061423048454132635, 0.1336121593216773, -0.05]}
  - {name: M3, position: [0.14642304845413265, -0.013612159321677295, 0.05]}
  - {name: M4, position: [0.14642304845413265, -0.013612159321677295, -0.05]}
  - {name: M5, position: [-0.14642304845413265, 0.013612159321677295, 0.05]}
  - {name: M6, position: [-0.14642304845413265, 0.013612159321677295, -0.05]}
  - {name: M7, position: [-0.061423048454132635, -0.1336121593216773, 0.05]}
  - {name: M8, position: [-0.061423048454132635, -0.1336121593216773, -0.05]}
damping: {ratio: 0.05}
design:
  variables:
    - {name: kx, set: [M1.kx, M2.kx], bounds: [40000, 90000]}
  goals:
    - decoupling: {min_fraction: 0.8, dofs: [z], frame: tilt}
  optimizer: {max_seconds: 0}
frames:
  tilt: {axes: [[0.8660254037844387, 0.5, 0], [-0.5, 0.8660254037844387, 0], [0, 0, 1]]}
  "tilt low": {axes: [[0.8660254037844387, 0.5, 0], [-0.5, 0.8660254037844387, 0], [0, 0, 1]], origin: [0, 0.02, -0.05]}
