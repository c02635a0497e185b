# The seed paper's pick-and-place study (Section 5, Table 1), gaps filled as
# documented in docs/scenario.md. Units: SI unless the key says _deg / _deg_s.
name: pick_place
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
simulation: {duration: 150, integrator: dopri5, rtol: 1.0e-7, atol: 1.0e-9,
             max_step: 0.01, dt: 1.0e-4, control_rate: 1000, log_rate: 1000}
metrics: {window: [20, 150]}   # the paper's "after t = 20 s", for every controller
controllers:                   # run in this order
  - {type: proposed, Phi: [1.2, 1.2], Lambda: [4, 4], K0: 0.1, eta: 0.1, boundary_layer: 0.05,
     integrator: cvode_bdf}   # stiff near the bound: 5x faster than dopri5 (bench/README.md)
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
published:
  source: "Table 1 of the seed paper (Simulink; ABLF figures over 20-69 s only)"
  note: "reproduce the paper's ABLF window with --set metrics.window=[20,69]"
  controllers:
    ablf: {rms_e_deg: [2.296, 1.458], rms_ed_deg: [0.463, 0.363], peak_e_deg: [2.677, 1.792], peak_ed_deg: [5.783, 3.970]}
    asmc: {rms_e_deg: [19.450, 9.316], rms_ed_deg: [2.217, 2.172], peak_e_deg: [36.279, 19.313], peak_ed_deg: [11.166, 7.422]}
    proposed: {rms_e_deg: [0.182, 0.114], rms_ed_deg: [0.093, 0.070], peak_e_deg: [0.445, 0.285], peak_ed_deg: [2.884, 2.123]}
  improvement_pct: [92.07, 92.18, 79.91, 80.72]
# What elbench tune draws its training and test scenarios from (docs/tuning.md):
# the payloads' masses around the paper's 0.5/1.0/1.5 kg and the disturbance's
# amplitude around its 2 N·m. elbench run ignores both blocks; elbench sweep
# runs the draws.
sweep:
  runs: 100
  seed: 20232
  draws:
    payloads.*.mass: {uniform: [0.25, 2.0]}
    disturbance.amplitude.*: {uniform: [0, 3]}
tune:
  train: {runs: 8, seed: 1}
  test: {runs: 32, seed: 2}
  cvar: 0.9
  torque_p99: [40, 30]   # N·m: the realistic scenario's actuators (configs/pick_place_realistic.yaml)
  torque_rms: [20, 15]   # N·m: their continuous rating, taken as half the peak: a budget on bursts' energy
  integrator: auto       # tuned high-gain loops turn stiff: dopri5 until then, BDF after (docs/scenario.md)
