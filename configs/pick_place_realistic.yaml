# The pick-and-place study under the conditions of a real arm (issue 12,
# docs/realism.md): every controller as a 1 kHz digital controller that reads
# 16-bit encoders, estimates velocity by a filtered difference, applies its
# torque one period late through saturating actuators, on an arm with
# Coulomb friction. elbench run configs/pick_place_realistic.yaml
name: pick_place_realistic
plant:
  model: two_link
  variant: consistent          # consistent | as_printed (the paper's equations with their typos)
  mass: [1.0, 1.0]             # kg
  length: [1.0, 1.0]           # m
  com: [0.5, 0.5]              # m from the joint
  radius: 0.05                 # m
  gravity: 9.81                # m/s²
  viscous_friction: [0.1, 0.1] # N·m·s/rad
  coulomb_friction: [0.5, 0.3] # N·m, dry friction F_c tanh(q̇/w): about 2% of the references' peak torques
  coulomb_width: 0.01          # rad/s, the smoothing width w
  torque_limit: [40, 30]       # N·m: 1.6x and 1.4x the peaks the model-based references need (25.6, 21.5 N·m)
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
simulation: {duration: 150, integrator: rk4, control: sampled, rtol: 1.0e-7, atol: 1.0e-9,
             max_step: 0.01, dt: 1.0e-4, control_rate: 1000, log_rate: 1000}
metrics: {window: [20, 150]}   # the paper's "after t = 20 s", for every controller
sensing:                       # what the digital controller measures (docs/realism.md)
  encoder_counts: 65536        # a 16-bit encoder on each joint: 0.0055 deg per count
  velocity: difference         # q̇ from the difference of encoder readings at 1 kHz ...
  velocity_cutoff_hz: 100      # ... through a first-order low-pass at 100 Hz
actuation:
  delay: 0.001                 # one control period: the torque computed at tick k is applied from tick k+1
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
  # the peers a reviewer names (docs/baselines.md), the planning ones within the actuators'
  # box (plant.torque_limit, their tau_max's default)
  - {type: cbf_qp, k1: 20, k0: 100, Kp: [25, 25], Kd: [10, 10]}
  - {type: slotine_li}
  - {type: mpc, N: 10, step: 0.02, Q: [1.0e+4, 1.0e+4], Qd: [200, 200], R: [1, 1]}
sweep:                         # the draws elbench tune chooses and scores gains on, as configs/pick_place.yaml's
  runs: 100
  seed: 20232
  draws:
    payloads.*.mass: {uniform: [0.25, 2.0]}
    disturbance.amplitude.*: {uniform: [0, 3]}
tune:                          # fewer draws than the paper scenario's: a run here costs 7 times as much (rk4 at 10 kHz)
  train: {runs: 4, seed: 1}
  test: {runs: 16, seed: 2}
  torque_rms: [20, 15]         # N·m: half the actuators' limits, their continuous rating (p99: the limits themselves)
