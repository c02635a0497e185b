# expect: bad_global.yaml:5:16: tune.global: must be crs2 or esch, got 'nelder_mead'
controllers: [{type: pd_gravity}]
sweep: {draws: {payloads.0.mass: {uniform: [0.5, 1]}}}
payloads: [{attach: 1, detach: 2, mass: 1}]
tune: {global: nelder_mead}
