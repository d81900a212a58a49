<mujoco model="side_table_0">
  <asset>
    <mesh name="visual0" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/side_table_0_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.335 0.223 0.142 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.059 0.059 0.07 1"/>
      <geom name="col0" type="box" pos="-0.0225 -0.2021 0.2631" size="0.1713 0.01 0.2631" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="box" pos="-0.0225 0.2021 0.2631" size="0.1713 0.01 0.2631" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col2" type="box" pos="-0.1888 0 0.2631" size="0.005 0.2121 0.2631" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col3" type="box" pos="-0.0225 0 0.05" size="0.1713 0.2121 0.05" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col4" type="box" pos="-0.0125 0 0.4612" size="0.1813 0.2121 0.085" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
