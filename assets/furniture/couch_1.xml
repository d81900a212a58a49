<mujoco model="couch_1">
  <asset>
    <mesh name="visual0" file="meshes/couch_1_visual0.obj"/>
    <mesh name="visual1" file="meshes/couch_1_visual1.obj"/>
    <mesh name="visual2" file="meshes/couch_1_visual2.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.301 0.425 0.32 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.468 0.486 0.524 1"/>
      <geom name="visual2" type="mesh" mesh="visual2" group="1" contype="0" conaffinity="0" rgba="0.062 0.063 0.073 1"/>
      <geom name="col0" type="box" pos="0 0 0.265" size="0.4275 0.7364 0.265" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="box" pos="-0.3375 0 0.6747" size="0.09 0.5764 0.1447" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col2" type="box" pos="0 -0.6564 0.585" size="0.4275 0.08 0.055" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col3" type="box" pos="0 0.6564 0.585" size="0.4275 0.08 0.055" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
