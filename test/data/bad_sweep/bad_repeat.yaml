# expect: bad_repeat.yaml:3:35: sweep.repeat: must be a whole number from 1 to 1000, got 2.5
controllers: [{type: pd_gravity}]
sweep: {runs: 2, seed: 1, repeat: 2.5}
