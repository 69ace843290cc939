# Eight equal isolators at the corners of a box around the CG: the
# translations are decoupled SDOFs, f_n = sqrt(8 k / m) / (2 pi)
# (tests/frf_peak_case.sh checks frf's refined peak against the closed form).
units: SI
body: {mass: 12.7, inertia: [2.385, 3.17, 4.41]}
defaults: {stiffness: [38300, 38300, 38300]}
isolators:
  - {position: [0.21, 0.17, 0.13]}
  - {position: [-0.21, 0.17, 0.13]}
  - {position: [0.21, -0.17, 0.13]}
  - {position: [-0.21, -0.17, 0.13]}
  - {position: [0.21, 0.17, -0.13]}
  - {position: [-0.21, 0.17, -0.13]}
  - {position: [0.21, -0.17, -0.13]}
  - {position: [-0.21, -0.17, -0.13]}
damping: {ratio: 0.1}
