# A skewed layout whose modes 1 and 3 are both led by x: modes prints the
# one-to-one assignment (y goes to mode 3) and says the dominant DOFs repeat.
units: in-lbf
body: {mass: 35, inertia: [804, 1213, 1035]}
isolators:
  - {position: [2.42, -5.67, 7.66], stiffness: [300, 4000, 2000], rotation: [30, 30, 30]}
  - {position: [2.09, 4.61, -6.29], stiffness: [4000, 2000, 800], rotation: [0, 60, 45]}
  - {position: [-5.74, 6.75, 1.93], stiffness: [800, 4000, 4000], rotation: [45, 60, 45]}
  - {position: [-3.34, -1.54, -5.66], stiffness: [4000, 800, 4000], rotation: [45, 30, 0]}
damping: {ratio: 0.1}
