# expect: no_tune_block.yaml:2:1: no .tune:. block: elbench tune needs one
controllers: [{type: pd_gravity}]
