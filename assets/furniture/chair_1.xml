<mujoco model="chair_1">
  <asset>
    <mesh name="visual0" file="meshes/chair_1_visual0.obj"/>
    <mesh name="visual1" file="meshes/chair_1_visual1.obj"/>
    <mesh name="visual2" file="meshes/chair_1_visual2.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.45 0.471 0.496 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.487 0.508 0.541 1"/>
      <geom name="visual2" type="mesh" mesh="visual2" group="1" contype="0" conaffinity="0" rgba="0.33 0.22 0.139 1"/>
      <geom name="col0" type="box" pos="0 0 0.225" size="0.3791 0.3852 0.225" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="box" pos="-0.2991 0 0.6466" size="0.08 0.3852 0.1966" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col2" type="box" pos="0.08 -0.3152 0.535" size="0.2991 0.07 0.085" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col3" type="box" pos="0.08 0.3152 0.535" size="0.2991 0.07 0.085" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
