# expect: loguniform_nonpositive.yaml:4:39: sweep.draws.plant.gravity.loguniform: loguniform bounds must be > 0, got 0
controllers: [{type: pd_gravity}]
sweep:
  draws: {plant.gravity: {loguniform: [0, 9]}}
