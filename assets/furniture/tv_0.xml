<mujoco model="tv_0">
  <asset>
    <mesh name="visual0" file="meshes/tv_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/tv_0_visual1.obj"/>
    <mesh name="visual2" file="meshes/tv_0_visual2.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.328 0.223 0.143 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.06 0.06 0.071 1"/>
      <geom name="visual2" type="mesh" mesh="visual2" group="1" contype="0" conaffinity="0" rgba="0.099 0.109 0.15 1"/>
      <geom name="col0" type="box" pos="-0.006 0 0.2341" size="0.2103 0.651 0.2341" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="box" pos="-0.0695 0 0.8324" size="0.0465 0.5762 0.3642" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
