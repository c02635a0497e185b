# expect: tiny_max_step.yaml:3:44: simulation.max_step: must be >= 1e-12 s \(the smallest step a scheme takes\), got 1e-300
name: t
simulation: {integrator: dopri5, max_step: 1.0e-300}
controllers: [{type: pd_gravity}]
