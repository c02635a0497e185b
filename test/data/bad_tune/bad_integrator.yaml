# expect: bad_integrator.yaml:5:20: tune.integrator: unknown integrator 'bogus'; valid integrators: dopri5, rk4, cvode_bdf, auto
controllers: [{type: pd_gravity}]
sweep: {draws: {payloads.0.mass: {uniform: [0.5, 1]}}}
payloads: [{attach: 1, detach: 2, mass: 1}]
tune: {integrator: bogus}
