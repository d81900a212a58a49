<mujoco model="book_0">
  <asset>
    <mesh name="visual0" file="meshes/book_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/book_0_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.628 0.105 0.106 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.946 0.912 0.814 1"/>
      <geom name="col0" type="box" pos="0 0 0.0192" size="0.0776 0.1092 0.0192" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
