# expect: conditions_not_a_map.yaml:5:30: tune.conditions.sensing: must be a mapping of the scenario's sensing keys
controllers: [{type: pd_gravity}]
sweep: {draws: {payloads.0.mass: {uniform: [0.5, 1]}}}
payloads: [{attach: 1, detach: 2, mass: 1}]
tune: {conditions: {sensing: 5}}
