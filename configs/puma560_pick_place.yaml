# The paper's study on a real arm: the Unimation PUMA 560 (models/puma560.urdf,
# generated from the cited parameter table models/puma560.yaml) shuttling
# between two poses, inside its joint limits, while payloads of 1 and 2 kg
# (its rated load is 2.5 kg) ride at the tool frame, which in this DH table
# is the wrist centre (d6 = 0): the wrist joints do not feel them. The start is the reference's own (e(0) = 0), inside a
# bound that shrinks from 10° to 1° per joint. Every controller with its
# default gains, which the spec's two-link tuning chose.
name: puma560_pick_place
plant:
  model: urdf
  file: ../models/puma560.urdf
  tip: tool
  allow_inconsistent_inertia: true   # as published: link 1 has inertia but no mass, link 3 breaks the triangle inequality
  armature: [0.78403, 2.32481, 0.576873, 0.190791, 0.170706, 0.194065]   # kg·m², Jm·G² from models/puma560.yaml
  torque_limit: null
initial: {q_deg: [0, 45, -180, 0, 45, 0], qd_deg_s: [0, 0, 0, 0, 0, 0]}   # qn, robotics-toolbox's nominal pose (q3 = 180° written as −180°: within the file's [−225°, 45°])
reference:
  start_deg: [0, 45, -180, 0, 45, 0]
  moves:                           # rest-to-rest quintic moves between A and B
    - {at: 2, duration: 3, to_deg: [30, 30, -200, 10, 60, 20]}     # qn -> A
    - {at: 8, duration: 3, to_deg: [-30, 60, -160, -10, 30, -20]}  # A -> B
    - {at: 14, duration: 3, to_deg: [30, 30, -200, 10, 60, 20]}    # B -> A
    - {at: 20, duration: 2, to_deg: [-30, 60, -160, -10, 30, -20]}
    - {at: 25, duration: 2, to_deg: [30, 30, -200, 10, 60, 20]}
payloads:                          # flange point masses, present on [attach, detach)
  - {attach: 7, detach: 13, mass: 1.0}
  - {attach: 19, detach: 24, mass: 2.0}
disturbance: {amplitude: [1, 1, 1, 0.1, 0.1, 0.1], angular_frequency: 0.5}
bounds: {rho0_deg: [10, 10, 10, 10, 10, 10], rho_ss_deg: [1, 1, 1, 1, 1, 1], omega: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5]}
simulation: {duration: 30, integrator: dopri5, rtol: 1.0e-7, atol: 1.0e-9, max_step: 0.01, log_rate: 500}
metrics: {window: [5, 30]}
controllers:
  - {type: proposed, integrator: cvode_bdf}
  - {type: ablf}
  - {type: asmc}
  - {type: pd_gravity}
  - {type: computed_torque}
  - {type: ppc}
  - {type: funnel}
  - {type: blf_model}
  - {type: cbf}
  - {type: cbf_qp, tau_max: [16, 75, 25, 1, 1, 1]}   # within the tune block's torque_p99 budget: the arm has no limit
  - {type: slotine_li}
  - {type: mpc, tau_max: [16, 75, 25, 1, 1, 1]}
sweep:                             # the draws elbench tune chooses and scores gains on (docs/tuning.md)
  runs: 100
  seed: 5600
  draws:
    payloads.*.mass: {uniform: [0.5, 2.5]}    # up to the rated load
tune:
  train: {runs: 8, seed: 1}
  test: {runs: 32, seed: 2}
  torque_p99: [16, 75, 25, 1, 1, 1]          # N·m: 1.5x the peaks computed torque needs (10.8, 50.5, 16.3; wrist under 0.5), 1 N·m at least
  torque_rms: [8, 38, 12, 0.5, 0.5, 0.5]     # N·m: half of those, a continuous rating as in configs/pick_place.yaml
  work_budget: 5.0e4                         # rhs evaluations per simulated second, 5x what the most costly default law needs (funnel, 9.9e3):
                                             # gains stiffer than that end budget_exhausted, so no evaluation takes minutes
  integrator: auto                           # dopri5 until a tuned loop turns stiff, BDF after (docs/scenario.md)
