# expect: bad_work_budget.yaml:5:21: tune.work_budget: must be > 0 \(right-hand-side evaluations per simulated second\), got 0
controllers: [{type: pd_gravity}]
sweep: {draws: {payloads.0.mass: {uniform: [0.5, 1]}}}
payloads: [{attach: 1, detach: 2, mass: 1}]
tune: {work_budget: 0}
