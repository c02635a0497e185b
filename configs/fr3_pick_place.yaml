# The paper's study on a real 7-joint arm: the Franka Research 3
# (models/fr3.urdf, Franka Robotics' published inertials, Apache-2.0)
# shuttling between its "ready" pose A and a place pose B, 60° round and
# 0.27 m lower, inside its joint limits, while payloads of 1 and 2 kg (its
# rated load is 3 kg) ride at the flange. Its actuators saturate at the
# file's effort limits (87 N·m on joints 1-4, 12 N·m on 5-7), as the real
# arm's do. Its motors' reflected inertia (armature) and viscous damping,
# which Franka does not publish and a URDF cannot carry, are those of MuJoCo
# Menagerie's franka_fr3/fr3.xml (google-deepmind/mujoco_menagerie, commit
# 7618485, Apache-2.0); its dry friction (frictionloss) is left out. Without
# the armature joint 7 turns 1.2e-4 kg·m² (link 7 about its axis) and every
# law's default gains make the loop stiff beyond any solver's budget.
# The start is the reference's own (e(0) = 0), inside a bound
# that shrinks from 10° to 1° per joint. Every controller with its default
# gains, which the spec's two-link tuning chose.
name: fr3_pick_place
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
         omega: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5]}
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
