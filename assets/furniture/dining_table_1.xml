<mujoco model="dining_table_1">
  <asset>
    <mesh name="visual0" file="meshes/dining_table_1_visual0.obj"/>
    <mesh name="visual1" file="meshes/dining_table_1_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.757 0.602 0.414 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.059 0.058 0.069 1"/>
      <geom name="col0" type="cylinder" pos="0 0 0.727" size="0.4945 0.0325" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="cylinder" pos="0 0 0.4222" size="0.06 0.2722" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col2" type="cylinder" pos="0 0 0.075" size="0.28 0.075" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
