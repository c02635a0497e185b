# expect: bad_torque.yaml:5:25: tune.torque_p99.1: must be > 0, got -1
controllers: [{type: pd_gravity}]
sweep: {draws: {payloads.0.mass: {uniform: [0.5, 1]}}}
payloads: [{attach: 1, detach: 2, mass: 1}]
tune: {torque_p99: [10, -1]}
