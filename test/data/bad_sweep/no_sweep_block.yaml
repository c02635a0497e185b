# expect: no_sweep_block.yaml:2:1: no 'sweep:' block
controllers: [{type: pd_gravity}]
