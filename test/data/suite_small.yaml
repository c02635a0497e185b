# A suite small enough for CI: two 2 s scenarios, two laws, two replicas (8 cells).
name: suite_small
scenarios: [tune_small.yaml, sweep_small.yaml]
controllers: [asmc, pd_gravity]
replicas: 2
