<?xml version="1.0"?>
<!-- A test-only arm whose fixed joints carry mass: a massive bracket on a
     rotated fixed joint between two revolute joints (folded into the first
     joint's body), a heavy base plate fixed to the base before the first
     joint (it counts in V only), and a massive tool on a rotated fixed
     joint after the last one. Every inertia has products; each link's
     principal moments meet the triangle inequality. -->
<robot name="fixed_between">
  <link name="base"/>
  <joint name="plate_joint" type="fixed">
    <parent link="base"/><child link="plate"/>
    <origin xyz="0.05 -0.02 0.1" rpy="0.2 -0.1 0.4"/>
  </joint>
  <link name="plate">
    <inertial>
      <origin xyz="0.01 0.02 0.03" rpy="0 0 0"/><mass value="5.0"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.08"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="plate"/><child link="link1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0.3"/><axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="80" velocity="2"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.05 0.02 0.15" rpy="0.3 0.1 -0.2"/><mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.025"/>
    </inertial>
  </link>
  <joint name="bracket_joint" type="fixed">
    <parent link="link1"/><child link="bracket"/>
    <origin xyz="0.02 0.1 0.3" rpy="0.5 -0.3 0.2"/>
  </joint>
  <link name="bracket">
    <inertial>
      <origin xyz="0.03 -0.01 0.04" rpy="0.1 0.2 0.3"/><mass value="1.2"/>
      <inertia ixx="0.006" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.009"/>
    </inertial>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="bracket"/><child link="link2"/>
    <origin xyz="0.1 0 0.05" rpy="-0.2 0.1 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="60" velocity="2"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.2 0.01 -0.02" rpy="0 0.2 0.1"/><mass value="1.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.035"/>
    </inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="link2"/><child link="tool"/><origin xyz="0.4 0.02 0" rpy="0 0.4 -0.3"/>
  </joint>
  <link name="tool">
    <inertial>
      <origin xyz="0.02 0 0.01" rpy="0 0 0"/><mass value="0.7"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/>
    </inertial>
  </link>
</robot>
