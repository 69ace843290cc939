units: in-lbf
body:
  mass: 35
  ? 1:	-
