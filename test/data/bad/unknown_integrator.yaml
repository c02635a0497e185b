# expect: unknown_integrator.yaml:3:26: simulation.integrator: unknown integrator .euler.; valid integrators: dopri5, rk4, cvode_bdf
name: t
simulation: {integrator: euler}
controllers: [{type: proposed}]
