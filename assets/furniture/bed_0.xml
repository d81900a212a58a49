<mujoco model="bed_0">
  <asset>
    <mesh name="visual0" file="meshes/bed_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/bed_0_visual1.obj"/>
    <mesh name="visual2" file="meshes/bed_0_visual2.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.563 0.374 0.223 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.947 0.921 0.896 1"/>
      <geom name="visual2" type="mesh" mesh="visual2" group="1" contype="0" conaffinity="0" rgba="0.433 0.448 0.481 1"/>
      <geom name="col0" type="box" pos="0.03 0 0.305" size="0.982 0.8058 0.305" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="box" pos="-0.982 0 0.535" size="0.03 0.8058 0.535" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
