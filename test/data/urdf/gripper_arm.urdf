<?xml version="1.0"?>
<!-- A test-only arm with a gripper: spatial_3dof.urdf's three joints (a yaw,
     a pitch and an oblique axis; products of inertia in every link) with
     branches off the chain that elbench folds into the link they hang from. -->
<robot name="gripper_arm">
  <link name="base"/>
  <joint name="yaw" type="revolute">
    <parent link="base"/><child link="link1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="80" velocity="2"/>
    <dynamics damping="0.2"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.05 0.02 0.15" rpy="0.3 0.1 -0.2"/><mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.025"/>
    </inertial>
  </link>
  <joint name="pitch" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="60" velocity="2"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.2 0.01 -0.02" rpy="0 0.2 0.1"/><mass value="1.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.035"/>
    </inertial>
  </link>
  <joint name="oblique" type="continuous">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0.4 0 0" rpy="0.1 0.2 0.3"/><axis xyz="0 0.6 0.8"/>
    <limit effort="20" velocity="3"/>
    <dynamics damping="0.05"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.12 0 0.01" rpy="0.4 0 0"/><mass value="0.8"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.007"/>
    </inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="link3"/><child link="tool"/><origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
  <!-- The branches: a camera on a revolute joint off link 2, whose limits
       exclude zero (it is held at its lower limit); a hand on link 3 with two
       prismatic fingers, the right one mimicking the left. -->
  <joint name="camera_pan" type="revolute">
    <parent link="link2"/><child link="camera"/>
    <origin xyz="0.1 0 0.05" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="0.2" upper="1.0" effort="1" velocity="1"/>
  </joint>
  <link name="camera">
    <inertial>
      <origin xyz="0.02 0 0" rpy="0 0 0"/><mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
  <joint name="hand_mount" type="fixed">
    <parent link="link3"/><child link="hand"/><origin xyz="0.05 0 0" rpy="0 0 0"/>
  </joint>
  <link name="hand">
    <inertial>
      <origin xyz="0.03 0 0" rpy="0 0 0"/><mass value="0.6"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="left_finger_joint" type="prismatic">
    <parent link="hand"/><child link="left_finger"/>
    <origin xyz="0.08 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
  </joint>
  <link name="left_finger">
    <inertial>
      <origin xyz="0.01 0 0" rpy="0 0 0"/><mass value="0.05"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/>
    </inertial>
  </link>
  <joint name="right_finger_joint" type="prismatic">
    <parent link="hand"/><child link="right_finger"/>
    <origin xyz="0.08 0 0" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
    <mimic joint="left_finger_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="right_finger">
    <inertial>
      <origin xyz="0.01 0 0" rpy="0 0 0"/><mass value="0.05"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/>
    </inertial>
  </link>
</robot>
