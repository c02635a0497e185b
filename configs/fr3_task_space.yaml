# The FR3's pick-and-place of configs/fr3_pick_place.yaml judged where
# the task is: the flange (the `tip` link) must stay inside a box around
# the reference's flange, 5 mm per base axis at steady state, while the
# joint-space laws keep their own 1° bands (the joints' verdict is still
# reported beside the tip's). A 1° band per joint allows the flange
# several centimetres: keeping every joint inside its band does not keep
# the tip inside its box (docs/verdicts.md). task_cbf filters the same
# soft nominal as cbf_qp through barriers on the tip's position.
name: fr3_task_space
plant:
  model: urdf
  file: ../models/fr3.urdf
  tip: tool
  torque_limit: effort
  armature: [0.195, 0.195, 0.195, 0.195, 0.074, 0.074, 0.074]   # kg·m², Menagerie's fr3.xml
  viscous_friction: [0.21, 0.21, 0.21, 0.21, 0.21, 0.21, 0.21]   # N·m·s/rad, its joint damping
initial: {q_deg: [0, -45, 0, -135, 0, 90, 45], qd_deg_s: [0, 0, 0, 0, 0, 0, 0]}   # A, Franka's "ready" pose
reference:
  start_deg: [0, -45, 0, -135, 0, 90, 45]
  moves:                           # rest-to-rest quintic moves between A and B
    - {at: 2, duration: 3, to_deg: [60, 25, 0, -100, 0, 125, 45]}    # A -> B
    - {at: 8, duration: 3, to_deg: [0, -45, 0, -135, 0, 90, 45]}     # B -> A
    - {at: 14, duration: 3, to_deg: [60, 25, 0, -100, 0, 125, 45]}
    - {at: 20, duration: 2, to_deg: [0, -45, 0, -135, 0, 90, 45]}
    - {at: 25, duration: 2, to_deg: [60, 25, 0, -100, 0, 125, 45]}
payloads:                          # flange point masses, present on [attach, detach)
  - {attach: 7, detach: 13, mass: 1.0}
  - {attach: 19, detach: 24, mass: 2.0}
disturbance: {amplitude: [1, 1, 1, 1, 0.1, 0.1, 0.1], angular_frequency: 0.5}
bounds: {rho0_deg: [10, 10, 10, 10, 10, 10, 10], rho_ss_deg: [1, 1, 1, 1, 1, 1, 1],
         omega: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5]}   # the joint-space laws' own bound, and the joints' verdict
# The true constraint: the flange within a box around the reference's
# flange, shrinking from 50 mm to 5 mm per base axis.
constraint: {space: task, rho0_mm: 50, rho_ss_mm: 5, omega: 0.5}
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
  - {type: cbf_qp}                # within the URDF's effort limits (torque_limit: effort)
  - {type: slotine_li}
  - {type: mpc}
  # the law that acts on the tip's box: cbf_qp's QP with the tip's barriers
  - {type: task_cbf}
