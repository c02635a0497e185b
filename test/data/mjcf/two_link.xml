<!-- models/two_link.urdf as MJCF, number for number: the same arm read by
     the other reader. -->
<mujoco model="two_link">
  <compiler angle="radian"/>
  <default>
    <joint axis="0 -1 0" damping="0.1"/>
  </default>
  <worldbody>
    <body name="link1">
      <joint name="shoulder"/>
      <inertial pos="0.5 0 0" mass="1" diaginertia="0.00125 0.08395833333333333 0.08395833333333333"/>
      <body name="link2" pos="1 0 0">
        <joint name="elbow"/>
        <inertial pos="0.5 0 0" mass="1" diaginertia="0.00125 0.08395833333333333 0.08395833333333333"/>
        <site name="tool" pos="1 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
