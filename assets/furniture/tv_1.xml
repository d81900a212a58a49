<mujoco model="tv_1">
  <asset>
    <mesh name="visual0" file="meshes/tv_1_visual0.obj"/>
    <mesh name="visual1" file="meshes/tv_1_visual1.obj"/>
    <mesh name="visual2" file="meshes/tv_1_visual2.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.224 0.225 0.243 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.061 0.061 0.072 1"/>
      <geom name="visual2" type="mesh" mesh="visual2" group="1" contype="0" conaffinity="0" rgba="0.101 0.111 0.151 1"/>
      <geom name="col0" type="box" pos="0 0 0.015" size="0.2 0.3 0.015" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="box" pos="-0.09 0 0.29" size="0.03 0.05 0.26" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col2" type="box" pos="-0.0685 0 0.8832" size="0.0515 0.5846 0.3332" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
