# expect: task_box_too_small.yaml:3:41: constraint.rho0_mm.1: must exceed the tip's initial error on y, \|p\(q0\) - p\(q_d\(0\)\)\| = 34.9048 mm, got 10
initial: {q_deg: [1, 0]}
constraint: {space: task, rho0_mm: [10, 10, 10], rho_ss_mm: 1}
controllers:
  - {type: pd_gravity}
