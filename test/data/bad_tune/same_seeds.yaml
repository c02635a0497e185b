# expect: same_seeds.yaml:5:32: tune.test: the test draws. seed must differ from the training draws. \(3\)
controllers: [{type: pd_gravity}]
sweep: {draws: {payloads.0.mass: {uniform: [0.5, 1]}}}
payloads: [{attach: 1, detach: 2, mass: 1}]
tune: {train: {seed: 3}, test: {seed: 3}}
