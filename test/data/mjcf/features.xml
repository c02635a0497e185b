<!-- An MJCF arm built to use what a reader must get right: degrees, a
     tilted base, <default> classes, two joints in one body, joint refs, a
     slide joint, an oblique axis, rotated principal axes, a jointless
     bracket, a site as the tip, a finger off the chain, a free body beside
     the arm, motors and force-limited servos, damping, armature, friction
     loss and a keyframe. -->
<mujoco model="features">
  <compiler angle="degree" autolimits="true"/>
  <option gravity="0 0 -9.81"/>
  <default>
    <joint damping="0.5" armature="0.02"/>
    <default class="wrist">
      <joint damping="0.1" armature="0.005" frictionloss="0.2"/>
    </default>
  </default>
  <worldbody>
    <body name="pedestal" pos="0.1 0.2 0.3" euler="10 0 30">
      <inertial pos="0 0 0.05" mass="5" diaginertia="0.1 0.1 0.05"/>
      <body name="link1" pos="0 0 0.2">
        <joint name="j1" axis="0 0 1" range="-170 170"/>
        <inertial pos="0.02 0.01 0.1" quat="0.9 0.1 0.2 0.3" mass="2" diaginertia="0.03 0.025 0.01"/>
        <body name="link2" pos="0.05 0 0.2" euler="90 0 0">
          <joint name="j2a" axis="0 0 1" pos="0 0 0.01" ref="20"/>
          <joint name="j2b" axis="1 0 0" pos="0.01 0 0"/>
          <inertial pos="0.15 0 0" mass="1.5" fullinertia="0.01 0.02 0.02 0.001 0.0005 0.0002"/>
          <body name="slider" pos="0.3 0 0">
            <joint name="j3" type="slide" axis="1 0 0" range="-0.1 0.2" ref="0.05"/>
            <inertial pos="0.05 0 0" mass="0.8" diaginertia="0.002 0.003 0.003"/>
            <body name="bracket" pos="0.1 0 0" quat="0.7071068 0 0.7071068 0">
              <inertial pos="0 0 0.02" mass="0.3" diaginertia="0.0005 0.0005 0.0003"/>
              <body name="wrist" pos="0 0 0.05">
                <joint name="j4" class="wrist" axis="0.3 0.4 0.866"/>
                <inertial pos="0 0.01 0.03" mass="0.4" diaginertia="0.0004 0.0005 0.0003"/>
                <site name="tool" pos="0.01 0.02 0.08"/>
                <body name="finger" pos="0.02 0 0.06">
                  <joint name="finger_joint" type="slide" axis="0 1 0" range="0 0.04"/>
                  <inertial pos="0 0.01 0" mass="0.1" diaginertia="1e-5 1e-5 1e-5"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="box" pos="1 0 0.1">
      <freejoint/>
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
    </body>
  </worldbody>
  <actuator>
    <motor joint="j1" gear="50" ctrlrange="-2 2" ctrllimited="true"/>
    <position joint="j2a" kp="100" forcerange="-40 40" forcelimited="true"/>
    <motor joint="j2b" gear="20" ctrlrange="-1.5 1.5" ctrllimited="true"/>
    <motor joint="j3" ctrlrange="-30 30" ctrllimited="true"/>
    <position joint="j4" kp="10" forcerange="-5 5" forcelimited="true"/>
  </actuator>
  <keyframe>
    <key name="spare" qpos="0 0 0 0 0 0 1 0 0.1 1 0 0 0"/>
    <key name="home" qpos="0.3 0.5 -0.2 0.25 0.4 0.01 1 0 0.1 1 0 0 0"/>
  </keyframe>
</mujoco>
