# expect: urdf_locked_not_a_map.yaml:7:18: plant.locked_joints: must be a mapping of names to numbers
name: t
plant:
  model: urdf
  file: ../urdf/gripper_arm.urdf
  tip: tool
  locked_joints: 0.02
