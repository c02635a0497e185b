# expect: unknown_controller_integrator.yaml:3:60: controllers.ablf.integrator: unknown integrator .bdf.; valid integrators: dopri5, rk4, cvode_bdf
name: t
controllers: [{type: pd_gravity}, {type: ablf, integrator: bdf}]
