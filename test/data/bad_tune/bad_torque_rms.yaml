# expect: bad_torque_rms.yaml:5:21: tune.torque_rms.0: must be > 0, got 0
controllers: [{type: pd_gravity}]
sweep: {draws: {payloads.0.mass: {uniform: [0.5, 1]}}}
payloads: [{attach: 1, detach: 2, mass: 1}]
tune: {torque_rms: [0, 1]}
