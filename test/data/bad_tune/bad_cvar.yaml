# expect: bad_cvar.yaml:5:14: tune.cvar: must be from 0 \(the mean\) to below 1, got 1
controllers: [{type: pd_gravity}]
sweep: {draws: {payloads.0.mass: {uniform: [0.5, 1]}}}
payloads: [{attach: 1, detach: 2, mass: 1}]
tune: {cvar: 1}
