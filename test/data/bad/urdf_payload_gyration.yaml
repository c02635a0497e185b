# expect: urdf_payload_gyration.yaml:6:21: plant.payload_gyration: no body has these radii
name: t
plant:
  model: urdf
  file: ../../../models/two_link.urdf
  payload_gyration: [0.01, 0.01, 0.1]
  tip: tool
controllers: [{type: pd_gravity}]
