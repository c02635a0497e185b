# expect: bad_runs.yaml:5:22: tune.train.runs: must be a whole number from 1 to 10000, got 0.5
controllers: [{type: pd_gravity}]
sweep: {draws: {payloads.0.mass: {uniform: [0.5, 1]}}}
payloads: [{attach: 1, detach: 2, mass: 1}]
tune: {train: {runs: 0.5}}
