# A suite naming a law its scenario lacks.
scenarios: [../tune_small.yaml]
controllers: [asmc, pd_gravity, nope]
