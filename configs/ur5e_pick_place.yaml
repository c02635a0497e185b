# The paper's study on an arm read from MJCF: MuJoCo Menagerie's Universal
# Robots UR5e (models/ur5e/ur5e.xml, google-deepmind/mujoco_menagerie,
# commit 1b428b0, BSD-3-Clause, models/ur5e/LICENSE), with the file's own
# armature (0.1 kg·m² per joint), damping (200 N·m·s/rad on the three large
# joints, 15 on the wrist) and actuator force ranges (150 and 28 N·m) as
# torque limits. Its visual meshes are not shipped: the dynamics take each
# body's <inertial>, and the reader says so once. The arm shuttles between
# the file's "home" keyframe A and a place pose B, 45° round the base and
# lower, in 3 s moves (the file's damping alone takes 100 N·m of the base
# joint's 150 at their peak speed), while payloads of 1 and 2 kg (its rated
# load is 5 kg) ride at the flange. The start is the reference's own
# (e(0) = 0), inside a bound that shrinks from 10° to 1° per joint. Every
# controller with its default gains.
name: ur5e_pick_place
plant:
  model: mjcf
  file: ../models/ur5e/ur5e.xml
  tip: wrist_3_link
  torque_limit: effort
initial: {q_deg: [-90, -90, 90, -90, -90, 0], qd_deg_s: [0, 0, 0, 0, 0, 0]}   # A, the file's home keyframe
reference:
  start_deg: [-90, -90, 90, -90, -90, 0]
  moves:                           # rest-to-rest quintic moves between A and B
    - {at: 2, duration: 3, to_deg: [-45, -75, 105, -120, -90, 0]}    # A -> B
    - {at: 8, duration: 3, to_deg: [-90, -90, 90, -90, -90, 0]}      # B -> A
    - {at: 14, duration: 3, to_deg: [-45, -75, 105, -120, -90, 0]}
    - {at: 20, duration: 3, to_deg: [-90, -90, 90, -90, -90, 0]}
    - {at: 25, duration: 3, to_deg: [-45, -75, 105, -120, -90, 0]}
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
  - {type: cbf_qp}                # within the file's force ranges (torque_limit: effort)
  - {type: slotine_li}
  - {type: mpc}
