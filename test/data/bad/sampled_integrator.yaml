# expect: sampled_integrator.yaml:4:26: simulation.integrator: 'sampled' is a control mode now: write control: sampled
name: t
controllers: [{type: pd_gravity}]
simulation: {integrator: sampled}
