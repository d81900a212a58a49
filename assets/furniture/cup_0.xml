<mujoco model="cup_0">
  <asset>
    <mesh name="visual0" file="meshes/cup_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/cup_0_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.916 0.925 0.908 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.25 0.142 0.07 1"/>
      <geom name="col0" type="cylinder" pos="0 -0.0182 0.0499" size="0.0413 0.0499" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
