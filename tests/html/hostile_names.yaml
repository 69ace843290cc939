# report.html with names that try to be markup (tests/html_check.sh hostile):
# every one must be shown as text, and the page must still run.
name: "</script><script>alert(1)</script> & \"quotes\""
units: SI
body:
  mass: 4.5
  inertia: {Jx: 0.021, Jy: 0.032, Jz: 0.038}
  cg: [0.0, 0.0, 0.05]
  size: [0.3, 0.2, 0.12]
defaults:
  stiffness: [90000, 90000, 120000]
isolators:
  - {name: "</script><script>alert(1)", position: [0.11, 0.07, -0.01]}
  - {name: "<img src=x onerror=alert(2)>", position: [0.11, -0.07, -0.01]}
  - {name: "a&amp;b \"q\" 'q'", position: [-0.11, 0.07, -0.01]}
  - {name: "<\/ end", position: [-0.11, -0.07, -0.01]}
damping:
  ratio: 0.05
