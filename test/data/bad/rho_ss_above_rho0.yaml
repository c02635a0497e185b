# expect: rho_ss_above_rho0.yaml:3:45: bounds.rho_ss_deg.0: must be <= rho0_deg.0 \(120\), got 130
name: t
bounds: {rho0_deg: [120, 185], rho_ss_deg: [130, 3]}
controllers: [{type: proposed}]
