<mujoco model="toilet_1">
  <asset>
    <mesh name="visual0" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="visual1" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="visual2" file="meshes/toilet_1_visual2.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.963 0.949 0.937 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.818 0.807 0.791 1"/>
      <geom name="visual2" type="mesh" mesh="visual2" group="1" contype="0" conaffinity="0" rgba="0.855 0.866 0.879 1"/>
      <geom name="col0" type="box" pos="-0.2288 0 0.4213" size="0.075 0.2 0.4213" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="box" pos="0.075 0 0.335" size="0.2288 0.17 0.095" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
