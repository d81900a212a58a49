<mujoco model="bathtub_0">
  <asset>
    <mesh name="visual0" file="meshes/bathtub_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/bathtub_0_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.943 0.957 0.949 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.805 0.817 0.839 1"/>
      <geom name="col0" type="box" pos="0 0 0.249" size="0.3672 0.8151 0.249" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
