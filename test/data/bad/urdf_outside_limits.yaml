# expect: urdf_outside_limits.yaml:9:40: reference.moves.1.to_deg: outside the joint limits of the plant's description: 'joint2' at 130 deg, its range \[-120, 120\] deg
name: t
plant: {model: urdf, file: ../urdf/synthetic_7dof.urdf, tip: tool}
initial: {q_deg: [0, 30, 0, -60, 0, 30, 0]}
reference:
  start_deg: [0, 30, 0, -60, 0, 30, 0]
  moves:
    - {at: 1, duration: 2, to_deg: [0, 45, 0, -60, 0, 30, 0]}
    - {at: 4, duration: 2, to_deg: [0, 130, 0, -60, 0, 30, 0]}
controllers: [{type: pd_gravity}]
