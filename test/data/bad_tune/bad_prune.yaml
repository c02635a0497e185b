# expect: bad_prune.yaml:5:15: tune.prune: must be race or none, got 'maybe'
controllers: [{type: pd_gravity}]
sweep: {draws: {payloads.0.mass: {uniform: [0.5, 1]}}}
payloads: [{attach: 1, detach: 2, mass: 1}]
tune: {prune: maybe}
