<mujoco model="book_1">
  <asset>
    <mesh name="visual0" file="meshes/book_1_visual0.obj"/>
    <mesh name="visual1" file="meshes/book_1_visual1.obj"/>
    <mesh name="visual2" file="meshes/book_1_visual2.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.624 0.104 0.103 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.148 0.345 0.199 1"/>
      <geom name="visual2" type="mesh" mesh="visual2" group="1" contype="0" conaffinity="0" rgba="0.917 0.889 0.785 1"/>
      <geom name="col0" type="box" pos="0.012 0 0.1062" size="0.0769 0.0692 0.1062" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
