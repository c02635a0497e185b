# expect: no_draws.yaml:3:7: tune: tuning draws its training and test scenarios from the .sweep:. block.s draws: it has none
controllers: [{type: pd_gravity}]
tune: {train: {runs: 2}}
