<mujoco model="side_table_1">
  <asset>
    <mesh name="visual0" file="meshes/side_table_1_visual0.obj"/>
    <mesh name="visual1" file="meshes/side_table_1_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.347 0.231 0.148 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.813 0.821 0.852 1"/>
      <geom name="col0" type="cylinder" pos="0 0 0.5208" size="0.2559 0.0125" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="cylinder" pos="0 0 0.2641" size="0.02 0.2441" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col2" type="cylinder" pos="0 0 0.01" size="0.18 0.01" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
