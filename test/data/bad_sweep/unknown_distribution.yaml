# expect: unknown_distribution.yaml:4:37: sweep.draws.plant.gravity.gaussian: unknown distribution 'gaussian'; valid distributions: uniform, normal, loguniform, choice
controllers: [{type: pd_gravity}]
sweep:
  draws: {plant.gravity: {gaussian: [9.81, 0.1]}}
