# The pick-and-place study with every controller as a 1 kHz digital controller
# (zero-order hold). Expected: proposed leaves its domain within 5 ms (the
# cubic term of its robust gain and the Euler update of K-hat feed each
# other through the held torque: docs/reproduction.md), so its row is
# "violated at 0.004 s" with no window metrics.
name: pick_place_sampled_1khz
plant:
  model: two_link
  variant: consistent          # consistent | as_printed (the paper's equations with their typos)
  mass: [1.0, 1.0]             # kg
  length: [1.0, 1.0]           # m
  com: [0.5, 0.5]              # m from the joint
  radius: 0.05                 # m
  gravity: 9.81                # m/s²
  viscous_friction: [0.1, 0.1] # N·m·s/rad
  torque_limit: null           # N·m per joint, optional actuator saturation
initial: {q_deg: [0, 0], qd_deg_s: [0, 0]}
reference:
  start_deg: [90, -180]        # the paper's "initial orientation" (home)
  moves:                       # rest-to-rest quintic moves, in time order
    - {at: 10, duration: 10, to_deg: [45, -135]}    # home -> A
    # cycle 0 (payload 0.5 kg on [30, 52) s)
    - {at: 32, duration: 8, to_deg: [90, -90]}      # A -> B
    - {at: 42, duration: 8, to_deg: [45, -135]}     # B -> C (printed with A's angles)
    - {at: 54, duration: 6, to_deg: [90, -90]}      # C -> B
    - {at: 62, duration: 6, to_deg: [45, -135]}     # B -> A
    # cycle 1 (payload 1.0 kg on [70, 92) s)
    - {at: 72, duration: 8, to_deg: [90, -90]}
    - {at: 82, duration: 8, to_deg: [45, -135]}
    - {at: 94, duration: 6, to_deg: [90, -90]}
    - {at: 102, duration: 6, to_deg: [45, -135]}
    # cycle 2 (payload 1.5 kg on [110, 132) s)
    - {at: 112, duration: 8, to_deg: [90, -90]}
    - {at: 122, duration: 8, to_deg: [45, -135]}
    - {at: 134, duration: 6, to_deg: [90, -90]}
    - {at: 142, duration: 6, to_deg: [45, -135]}
payloads:                      # tip point masses, present on [attach, detach)
  - {attach: 30, detach: 52, mass: 0.5}
  - {attach: 70, detach: 92, mass: 1.0}
  - {attach: 110, detach: 132, mass: 1.5}
disturbance: {amplitude: [2.0, 2.0], angular_frequency: 0.1, phase_deg: [0, 90]}   # d_i = A_i sin(w t + φ_i): the paper's [A1 sin(w t), A2 cos(w t)]
bounds: {rho0_deg: [120, 185], rho_ss_deg: [3, 3], omega: [0.1, 0.1]}   # paper eq. 2
# Between ticks the plant is smooth under the held torque: dopri5, restarted
# at every tick, takes about one step per 1-ms period (7 right-hand sides)
# where rk4 at dt = 1e-4 s took 40; every verdict is the same, every figure
# agrees with rk4's to 4e-6 relative, and a crossing time moved by 3e-4 of
# itself, towards the accurate one (bench/README.md).
simulation: {duration: 150, integrator: dopri5, control: sampled, rtol: 1.0e-7, atol: 1.0e-9,
             max_step: 0.01, dt: 1.0e-4, control_rate: 1000, log_rate: 1000}
metrics: {window: [20, 150]}   # the paper's "after t = 20 s", for every controller
controllers:                   # run in this order
  - {type: proposed, Phi: [1.2, 1.2], Lambda: [4, 4], K0: 0.1, eta: 0.1, boundary_layer: 0.05}
  - {type: ablf, k1: [1.2, 1.2], k2: [4, 4], beta: 1.0e-3, gamma: 5, sigma: 0.1, K0: 0.1, boundary_layer: 0.05}
  - {type: asmc, lambda: [1.2, 1.2], K: [4, 4], gamma: 5, sigma: 0.1, K0: 0.1, boundary_layer: 0.05}
  - {type: pd_gravity, Kp: [100, 100], Kd: [20, 20]}
  - {type: computed_torque, Kp: [100, 100], Kd: [20, 20]}
  # constraint-control baselines (docs/baselines.md)
  - {type: ppc, k1: [1, 1], k2: [100, 100], rho_v0: [20, 20], rho_vinf: [1, 1], l_v: [0.5, 0.5]}
  - {type: funnel, gain: [1, 1], psi0: [100, 100], psi_inf: [1, 1], lambda: [1, 1]}
  - {type: blf_model, kappa: [1.2, 1.2], K2: [20, 20], beta: 1.0e-3}
  - {type: cbf, k1: 20, k0: 100, Kp: [25, 25], Kd: [10, 10]}   # a nominal slower than the barrier: the filter acts
  # the peers a reviewer names (docs/baselines.md); the planning laws within the realistic
  # actuators' box (configs/pick_place_realistic.yaml's torque_limit), since this arm has none
  - {type: cbf_qp, k1: 20, k0: 100, Kp: [25, 25], Kd: [10, 10], tau_max: [40, 30]}
  - {type: slotine_li}
  - {type: mpc, N: 10, step: 0.02, Q: [1.0e+4, 1.0e+4], Qd: [200, 200], R: [1, 1], tau_max: [40, 30]}
