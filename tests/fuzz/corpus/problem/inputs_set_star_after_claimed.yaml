units: SI
body: {mass: 5, inertia: [1, 2, 2]}
defaults: {stiffness: [1000, 1000, 1000]}
isolators:
  - {name: I1, position: [1, 0, 0]}
  - {name: I2, position: [0, 1, 0]}
  - {name: I3, position: [0, 0, 1]}
design:
  variables:
    - {name: a, set: [I2.x], bounds: [-1, 1]}
    # '*' reaches I2.x, which a already drives: found after I1.x was linked
    # (the fuzzer's crash: links and set texts must stay in step).
    - {name: b, set: ["*.x"], bounds: [-1, 1]}
  goals:
    - band: {modes: all, min_hz: 1, max_hz: 100}
