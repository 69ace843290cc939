# Seed document, Appendix A, Example 1: a 35 lbm box on six isolators.
# Positions are measured from the box CG (inches).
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
  - {name: I3, position: [7.1, -3.91, 0]}
  - {name: I4, position: [-5.0, -3.91, 5.3]}
  - {name: I5, position: [-5.0, -3.91, -5.3]}
  - {name: I6, position: [-7.1, -3.91, 0]}
damping:
  ratio: 0.10                 # 10 %, Q = 5
