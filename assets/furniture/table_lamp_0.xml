<mujoco model="table_lamp_0">
  <asset>
    <mesh name="visual0" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="visual2" file="meshes/table_lamp_0_visual2.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.935 0.929 0.919 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.911 0.9 0.872 1"/>
      <geom name="visual2" type="mesh" mesh="visual2" group="1" contype="0" conaffinity="0" rgba="0.829 0.845 0.862 1"/>
      <geom name="col0" type="cylinder" pos="0 0 0.11" size="0.075 0.11" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="cylinder" pos="0 0 0.3412" size="0.1 0.09" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
