# expect: task_box_steady_wider.yaml:2:52: constraint.rho_ss_mm.0: must be <= rho0_mm.0 \(20\), got 30
constraint: {space: task, rho0_mm: 20, rho_ss_mm: [30, 5, 5]}
controllers:
  - {type: pd_gravity}
