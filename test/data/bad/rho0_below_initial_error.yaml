# expect: rho0_below_initial_error.yaml:4:26: bounds.rho0_deg.1: must exceed the initial error .e1\(0\). = .q0 - q_d\(0\). = 180 deg, got 170
name: t
reference: {start_deg: [90, -180]}
bounds: {rho0_deg: [120, 170]}
controllers: [{type: proposed}]
