# A valid problem for `isolayout pareto`: its design lists two objectives.
units: SI
body: {mass: 2.385, inertia: [0.021, 0.033, 0.041], cg: [0, 0, 0]}
defaults: {stiffness: [40000, 45000, 60000]}
isolators:
  - {name: A, position: [0.12, 0.08, 0]}
  - {name: B, position: [0.12, -0.08, 0]}
  - {name: C, position: [-0.12, 0.08, 0]}
  - {name: D, position: [-0.12, -0.08, 0]}
environments:
  - {name: up, kind: static, g: [0, 0, 1]}
design:
  variables:
    - {name: kz, set: ["*.kz"], bounds: [20000, 200000]}
  goals:
    - band: {modes: all, min_hz: 1, max_hz: 1000}
  objective:
    - {minimize: frequency, dof: z}
    - {minimize: static_deflection, environment: up, dof: z}
