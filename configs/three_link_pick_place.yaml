# A planar three-link arm (shoulder, elbow, wrist) doing pick-and-place in
# the paper's manner: start far from the reference, converge inside the
# shrinking bound, then shuttle between two poses while payloads come and
# go at the tip. Shows that nothing above model/ is two-joint.
name: three_link_pick_place
plant:
  model: three_link
  mass: [1.0, 1.0, 0.5]            # kg
  length: [1.0, 0.8, 0.4]          # m
  com: [0.5, 0.4, 0.2]             # m from the joint
  radius: 0.05                     # m
  gravity: 9.81                    # m/s²
  viscous_friction: [0.1, 0.1, 0.1]  # N·m·s/rad
  torque_limit: null
initial: {q_deg: [0, 0, 0], qd_deg_s: [0, 0, 0]}
reference:
  start_deg: [60, -90, 30]         # home
  moves:                           # rest-to-rest quintic moves, in time order
    - {at: 10, duration: 10, to_deg: [45, -100, 40]}   # home -> A
    - {at: 24, duration: 8, to_deg: [90, -60, 20]}     # A -> B
    - {at: 36, duration: 8, to_deg: [45, -100, 40]}    # B -> A
    - {at: 48, duration: 6, to_deg: [90, -60, 20]}
    - {at: 58, duration: 6, to_deg: [45, -100, 40]}
    - {at: 68, duration: 8, to_deg: [90, -60, 20]}
    - {at: 80, duration: 8, to_deg: [45, -100, 40]}
payloads:                          # tip point masses, present on [attach, detach)
  - {attach: 22, detach: 34, mass: 0.5}
  - {attach: 46, detach: 56, mass: 1.0}
  - {attach: 66, detach: 78, mass: 1.5}
disturbance: {amplitude: [2.0, 2.0, 0.2], angular_frequency: 0.1}   # d = [A1 sin, A2 cos, A3 sin](w t); the wrist is light
bounds: {rho0_deg: [90, 120, 60], rho_ss_deg: [3, 3, 3], omega: [0.1, 0.1, 0.1]}
simulation: {duration: 90, integrator: cvode_bdf, rtol: 1.0e-7, atol: 1.0e-9, max_step: 0.01, log_rate: 1000}
metrics: {window: [20, 90]}
controllers:   # cvode_bdf: 1.6-16x faster than dopri5 here, except the smooth computed_torque (bench/README.md)
  - {type: proposed, Phi: [1.2, 1.2, 1.2], Lambda: [4, 4, 4], K0: 0.1, eta: 0.1, boundary_layer: 0.05}
  - {type: ablf, k1: [1.2, 1.2, 1.2], k2: [4, 4, 4], beta: 1.0e-3, gamma: 5, sigma: 0.1, K0: 0.1, boundary_layer: 0.05}
  - {type: asmc, lambda: [1.2, 1.2, 1.2], K: [4, 4, 4], gamma: 5, sigma: 0.1, K0: 0.1, boundary_layer: 0.05}
  - {type: pd_gravity, Kp: [100, 100, 100], Kd: [20, 20, 20]}
  - {type: computed_torque, Kp: [100, 100, 100], Kd: [20, 20, 20], integrator: dopri5}
  # constraint-control baselines (docs/baselines.md)
  - {type: ppc, k1: [1, 1, 1], k2: [100, 100, 100], rho_v0: [20, 20, 20], rho_vinf: [1, 1, 1], l_v: [0.5, 0.5, 0.5]}
  - {type: funnel, gain: [1, 1, 1], psi0: [100, 100, 100], psi_inf: [1, 1, 1], lambda: [1, 1, 1]}
  - {type: blf_model, kappa: [1.2, 1.2, 1.2], K2: [20, 20, 20], beta: 1.0e-3}
  - {type: cbf, k1: 20, k0: 100, Kp: [25, 25, 25], Kd: [10, 10, 10]}   # a nominal slower than the barrier: the filter acts
  # the peers a reviewer names (docs/baselines.md); the planning laws within 1.5x the peaks
  # computed_torque needs (44.5, 26.8, 7.1 N·m), since this arm has no torque limit; mpc holds
  # its torque for 1 ms, which restarts a multistep method: dopri5
  - {type: cbf_qp, tau_max: [67, 40, 11]}
  - {type: slotine_li}
  - {type: mpc, tau_max: [67, 40, 11], integrator: dopri5}
