# expect: unknown_sweep_key.yaml:3:9: sweep.draw: unknown key; valid keys: runs, seed, repeat, draws, grid
controllers: [{type: pd_gravity}]
sweep: {draw: {}}
