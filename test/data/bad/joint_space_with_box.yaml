# expect: joint_space_with_box.yaml:2:28: constraint.rho0_mm: unknown key; valid keys: space
constraint: {space: joint, rho0_mm: 20}
controllers:
  - {type: pd_gravity}
