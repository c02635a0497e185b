# expect: bad_bounds.yaml:4:36: sweep.draws.plant.gravity.uniform: low must be <= high, got \[10, 9\]
controllers: [{type: pd_gravity}]
sweep:
  draws: {plant.gravity: {uniform: [10, 9]}}
