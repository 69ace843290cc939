# A layout in mm-N-kg (lengths mm, stiffness N/mm, inertia kg mm^2) with
# units typed as SI: it runs, with plausibility warnings (modes below 0.5 Hz
# and above 2 kHz).  tests/mount.cmake runs it as SI and as mm-N-kg.
units: SI
body: {mass: 23.9, inertia: [7.1e5, 9.3e5, 1.22e6]}
defaults: {stiffness: [41, 41, 63]}
isolators:
  - {position: [200, 150, -100]}
  - {position: [-200, 150, -100]}
  - {position: [200, -150, -100]}
  - {position: [-200, -150, -100]}
damping: {ratio: 0.05}
