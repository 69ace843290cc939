# A body whose principal axes are the model axes turned 30 degrees about z
# (J = A^T diag(0.031, 0.047, 0.058) A), on eight equal mounts at the
# corners (+-0.12, +-0.085, +-0.05) of a box on those axes, each mount's
# local axes the principal ones: on the principal axes K and M are both
# diagonal, so every mode is one principal DOF.  tests/frames_named_case.sh
# checks the KED table in the frame `tilt` (the principal axes given by hand)
# against that and against --frame principal; in the model frame a mode
# along or about the principal x axis has the shares cos^2 30 = 0.75 and
# sin^2 30 = 0.25.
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
frames:
  tilt: {axes: [[0.8660254037844387, 0.5, 0], [-0.5, 0.8660254037844387, 0], [0, 0, 1]]}
  tilt_low: {axes: [[0.8660254037844387, 0.5, 0], [-0.5, 0.8660254037844387, 0], [0, 0, 1]], origin: [0, 0, -0.05]}
