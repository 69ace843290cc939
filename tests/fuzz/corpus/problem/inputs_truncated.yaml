# Seed document, Appendix A, Example 1, cut off in the middle of a line.
name: seed-example-1
units: in-lbf
gravity: 386
body:
  mass: 35                    # lbm
  inertia: [804, 1213, 1035]  # Jx Jy Jz, lbm in^2
defaults:
  stiffness: [1200, 1600, 1200]   # kx ky kz, lbf/in
isolators:
  - {name: I1, position: [5.0, -3.91, -5.3]}
  - {name: I2, position: [5.0, -3.91, 5.3]}
  - {name: I3, position: [7.1, -3.9