# expect: urdf_locked_on_chain.yaml:7:26: plant.locked_joints.pitch: joint 'pitch' is on the chain from base to tip: it is simulated, not held
name: t
plant:
  model: urdf
  file: ../urdf/gripper_arm.urdf
  tip: tool
  locked_joints: {pitch: 0.1}
