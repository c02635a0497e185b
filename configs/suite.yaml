# The benchmark suite: every law on every scenario elbench ships, ranked
# across them (docs/suite.md). elbench suite configs/suite.yaml --out out/suite
name: constrained_tracking
scenarios:                          # relative to this file
  - pick_place.yaml                 # the paper's study, the consistent model
  - pick_place_as_printed.yaml      # the paper's equations as printed
  - pick_place_realistic.yaml       # sensing, actuation, friction, 1 kHz sampled control
  - pick_place_sampled_1khz.yaml    # sampled control alone
  - three_link_pick_place.yaml      # a third link
  - puma560_pick_place.yaml         # the PUMA 560 from its published parameters
  - fr3_pick_place.yaml             # a seven-joint arm
controllers: [proposed, ablf, asmc, pd_gravity, computed_torque, ppc, funnel, blf_model, cbf,
              cbf_qp, slotine_li, mpc]
replicas: 3                         # q(0) moved by at most 1e-6 deg: the chaotic figures' spread
metric: rms_e_deg                   # the worst joint's RMS tracking error over each scenario's window
