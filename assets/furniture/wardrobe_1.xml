<mujoco model="wardrobe_1">
  <asset>
    <mesh name="visual0" file="meshes/wardrobe_1_visual0.obj"/>
    <mesh name="visual1" file="meshes/wardrobe_1_visual1.obj"/>
    <mesh name="visual2" file="meshes/wardrobe_1_visual2.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.734 0.578 0.411 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.608 0.614 0.629 1"/>
      <geom name="visual2" type="mesh" mesh="visual2" group="1" contype="0" conaffinity="0" rgba="0.803 0.811 0.832 1"/>
      <geom name="col0" type="box" pos="-0.0075 0 1.0787" size="0.2894 0.8257 1.0787" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
