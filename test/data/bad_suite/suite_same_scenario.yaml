# One scenario named two ways: a suite would rank it twice.
name: same_scenario
scenarios: [../tune_small.yaml, ./../tune_small.yaml]
controllers: [asmc, pd_gravity]
