<mujoco model="bed_1">
  <asset>
    <mesh name="visual0" file="meshes/bed_1_visual0.obj"/>
    <mesh name="visual1" file="meshes/bed_1_visual1.obj"/>
    <mesh name="visual2" file="meshes/bed_1_visual2.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.061 0.061 0.072 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.903 0.876 0.854 1"/>
      <geom name="visual2" type="mesh" mesh="visual2" group="1" contype="0" conaffinity="0" rgba="0.707 0.644 0.547 1"/>
      <geom name="col0" type="box" pos="0.025 0 0.31" size="0.9553 0.486 0.31" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="box" pos="-0.9553 0 0.463" size="0.025 0.486 0.463" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
