<mujoco model="dining_table_0">
  <asset>
    <mesh name="visual0" file="meshes/dining_table_0_visual0.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.557 0.372 0.224 1"/>
      <geom name="col0" type="box" pos="0 0 0.6732" size="0.4399 0.6821 0.0575" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="box" pos="-0.3699 -0.6121 0.3078" size="0.03 0.03 0.3078" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col2" type="box" pos="-0.3699 0.6121 0.3078" size="0.03 0.03 0.3078" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col3" type="box" pos="0.3699 -0.6121 0.3078" size="0.03 0.03 0.3078" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col4" type="box" pos="0.3699 0.6121 0.3078" size="0.03 0.03 0.3078" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
