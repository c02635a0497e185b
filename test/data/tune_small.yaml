# A tune small enough for CI: 2 s runs, two fast laws, 4 training and 8 test draws.
name: tune_small
disturbance: {amplitude: [2, 2], angular_frequency: 0.1}
initial: {q_deg: [0, 0]}
reference:
  start_deg: [0, 0]
  moves: [{at: 0.5, duration: 1, to_deg: [20, -30]}]
payloads: [{attach: 0.8, detach: 1.6, mass: 0.5}]
bounds: {rho0_deg: [30, 40], rho_ss_deg: [5, 5], omega: [1, 1]}
simulation: {duration: 2, integrator: dopri5}
metrics: {window: [0.5, 2]}
controllers:
  - {type: asmc}
  - {type: pd_gravity}
sweep:
  draws:
    payloads.*.mass: {uniform: [0.25, 3.0]}
tune:
  train: {runs: 4, seed: 1}
  test: {runs: 8, seed: 2}
