<mujoco model="toilet_0">
  <asset>
    <mesh name="visual0" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/toilet_0_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.947 0.961 0.936 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.973 0.971 0.958 1"/>
      <geom name="col0" type="box" pos="0.09 0 0.22" size="0.2483 0.1839 0.22" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="box" pos="-0.2458 0 0.5841" size="0.0975 0.205 0.2041" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
