# expect: urdf_huge_gravity.yaml:6:12: plant.gravity: must be within \[0, 100\] m/s² \(gravity: none up to ten g\), got 981
name: t
plant:
  model: urdf
  file: ../../../models/two_link.urdf
  gravity: [0, 0, -981]
  tip: tool
controllers: [{type: pd_gravity}]
