units: in-lbf
name: "seed example 1
body:
  mass: 35
