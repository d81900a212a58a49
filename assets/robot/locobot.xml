<!--
  A LoCoBot-like differential-drive base (Kobuki-sized), primitives only.
  Attached into a scene by mjmultion.robot.attach_robot with the prefix "robot/".

  Frame: the body "base" has its origin on the floor under the base centre, +x forward,
  +z up. The wheels carry the weight: the casters hang 1.5 mm above the floor (a caster
  that shares the load makes the wheels slip), and they are frictionless (condim 1,
  priority 1), like free-rolling ball casters. The wheel joints carry the gear motors'
  reflected rotor inertia (armature): without it the wheel's tiny apparent inertia makes
  MuJoCo's soft friction creep (a 30 deg turn came out 28.4 deg and the base sprang back),
  and the wheel contacts use the stiffest safe solref (2 timesteps). Most of the mass
  (5.34 kg in all) sits in the chassis (battery, motors), so the centre of mass is about
  0.10 m above the floor; at rest the base leans 0.6 deg back onto its rear caster.

  Geom groups: 2 = drawn (and, for the chassis and wheels, colliding), 3 = collision only,
  never drawn. The mast and camera head are visual only: a tall colliding lever would tip
  the base at a table top. Furniture that hangs above the chassis is handled by the
  controller instead (mjmultion.robot.base: it stops the 0.18 m disk before it).
  No geom lies in front of the camera's lens (the camera sits at x = 0, everything
  drawn at that height is behind it; the chassis top is far below its frustum).
-->
<mujoco model="locobot">
  <compiler angle="radian"/>
  <worldbody>
    <body name="base" pos="0 0 0">
      <freejoint name="root"/>
      <!-- chassis: 0.015..0.105 m, radius 0.18 (the navigation footprint) -->
      <geom name="chassis" type="cylinder" size="0.18 0.045" pos="0 0 0.06" mass="4.6"
            group="2" rgba="0.15 0.15 0.17 1" contype="1" conaffinity="1"
            friction="0.2 0.005 0.0001" priority="1"/>
      <!-- passive ball casters, front and back, 1.5 mm above the floor -->
      <geom name="caster_front" type="sphere" size="0.015" pos="0.14 0 0.0165" mass="0.02"
            group="3" contype="1" conaffinity="1" condim="1" priority="1"/>
      <geom name="caster_back" type="sphere" size="0.015" pos="-0.14 0 0.0165" mass="0.02"
            group="3" contype="1" conaffinity="1" condim="1" priority="1"/>
      <!-- slim mast behind the camera, and the camera head behind the lens (visual only) -->
      <geom name="mast" type="cylinder" size="0.012 0.3825" pos="-0.05 0 0.4875" mass="0.25"
            group="2" rgba="0.55 0.55 0.58 1" contype="0" conaffinity="0"/>
      <geom name="camera_head" type="box" size="0.02 0.06 0.015" pos="-0.031 0 0.88" mass="0.15"
            group="2" rgba="0.1 0.1 0.1 1" contype="0" conaffinity="0"/>
      <camera name="camera" pos="0 0 0.88" xyaxes="0 -1 0 0 0 1" fovy="63.44"/>
      <!-- a third-person view from behind and above, for videos and debugging -->
      <camera name="overview" pos="-1.2 0 1.4" xyaxes="0 -1 0 0.6 0 0.8" fovy="60"/>
      <body name="left_wheel" pos="0 0.115 0.035">
        <joint name="left_wheel" type="hinge" axis="0 1 0" damping="0.0005" armature="0.003"/>
        <geom name="left_wheel" type="sphere" size="0.035" mass="0.15" group="2"
              rgba="0.05 0.05 0.05 1" contype="1" conaffinity="1" friction="1.0 0.005 0.0001"
              priority="1" solref="0.008 1"/>
      </body>
      <body name="right_wheel" pos="0 -0.115 0.035">
        <joint name="right_wheel" type="hinge" axis="0 1 0" damping="0.0005" armature="0.003"/>
        <geom name="right_wheel" type="sphere" size="0.035" mass="0.15" group="2"
              rgba="0.05 0.05 0.05 1" contype="1" conaffinity="1" friction="1.0 0.005 0.0001"
              priority="1" solref="0.008 1"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <!-- wheel speed servos: torque = kv * (ctrl - qvel), at most 0.6 N m (a push of ~34 N) -->
    <velocity name="left_wheel" joint="left_wheel" kv="1.0" ctrlrange="-20 20" forcerange="-0.6 0.6"/>
    <velocity name="right_wheel" joint="right_wheel" kv="1.0" ctrlrange="-20 20" forcerange="-0.6 0.6"/>
  </actuator>
</mujoco>
