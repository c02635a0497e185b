# expect: bad_runs.yaml:3:15: sweep.runs: must be a whole number from 1 to 1000000, got 2.5
controllers: [{type: pd_gravity}]
sweep: {runs: 2.5}
