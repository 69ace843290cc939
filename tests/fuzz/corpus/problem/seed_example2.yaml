# Seed document, Appendix B, Example 2: a 9 lbm box on six isolators.
# Positions are measured from the box CG (inches).
name: seed-example-2
units: in-lbf
gravity: 386
body:
  mass: 9.0                       # lbm
  inertia: [90.17, 105.2, 42.08]  # Jx Jy Jz, lbm in^2
defaults:
  stiffness: [500, 500, 500]      # lbf/in
isolators:
  - {name: I1, position: [-3, -2, -3]}
  - {name: I2, position: [-3, -2, 1]}
  - {name: I3, position: [-3, -2, 5]}
  - {name: I4, position: [3, -2, -3]}
  - {name: I5, position: [3, -2, 1]}
  - {name: I6, position: [3, -2, 5]}
damping:
  Q: 5
