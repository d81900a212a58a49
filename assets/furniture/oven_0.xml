<mujoco model="oven_0">
  <asset>
    <mesh name="visual0" file="meshes/oven_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/oven_0_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.728 0.744 0.761 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.062 0.06 0.072 1"/>
      <geom name="col0" type="box" pos="-0.011 0 0.4583" size="0.31 0.2962 0.4583" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
