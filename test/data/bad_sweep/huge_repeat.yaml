# expect: huge_repeat.yaml:3:41: sweep.repeat: the sweep would be 1e\+06 runs × 2 replicas; at most 1e\+06 simulations per controller
controllers: [{type: pd_gravity}]
sweep: {runs: 1000000, seed: 1, repeat: 2}
