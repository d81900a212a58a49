<mujoco model="coffee_table_0">
  <asset>
    <mesh name="visual0" file="meshes/coffee_table_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/coffee_table_0_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.333 0.224 0.141 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.346 0.226 0.144 1"/>
      <geom name="col0" type="box" pos="0 0 0.4006" size="0.3083 0.5578 0.015" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="box" pos="0 0 0.11" size="0.2683 0.5178 0.01" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col2" type="box" pos="-0.2558 -0.5053 0.1928" size="0.0225 0.0225 0.1928" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col3" type="box" pos="-0.2558 0.5053 0.1928" size="0.0225 0.0225 0.1928" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col4" type="box" pos="0.2558 -0.5053 0.1928" size="0.0225 0.0225 0.1928" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col5" type="box" pos="0.2558 0.5053 0.1928" size="0.0225 0.0225 0.1928" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
