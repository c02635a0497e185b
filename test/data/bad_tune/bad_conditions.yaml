# expect: bad_conditions.yaml:5:21: tune.conditions.plant: unknown key; valid keys: simulation, sensing, actuation
controllers: [{type: pd_gravity}]
sweep: {draws: {payloads.0.mass: {uniform: [0.5, 1]}}}
payloads: [{attach: 1, detach: 2, mass: 1}]
tune: {conditions: {plant: {mass: [1, 1]}}}
