# expect: unknown_key.yaml:5:8: tune.budget: unknown key; valid keys: train, test, seeds, objective, cvar, torque_p99, torque_rms, global, prune, work_budget
controllers: [{type: pd_gravity}]
sweep: {draws: {payloads.0.mass: {uniform: [0.5, 1]}}}
payloads: [{attach: 1, detach: 2, mass: 1}]
tune: {budget: 10}
