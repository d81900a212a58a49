<mujoco model="cabinet_0">
  <asset>
    <mesh name="visual0" file="meshes/cabinet_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/cabinet_0_visual1.obj"/>
    <mesh name="visual2" file="meshes/cabinet_0_visual2.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.528 0.359 0.215 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.316 0.209 0.133 1"/>
      <geom name="visual2" type="mesh" mesh="visual2" group="1" contype="0" conaffinity="0" rgba="0.062 0.061 0.072 1"/>
      <geom name="col0" type="box" pos="-0.0075 0 0.3458" size="0.2193 0.837 0.3458" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
