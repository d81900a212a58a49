<mujoco model="rug_1">
  <asset>
    <mesh name="visual0" file="meshes/rug_1_visual0.obj"/>
    <mesh name="visual1" file="meshes/rug_1_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.252 0.335 0.485 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.317 0.444 0.334 1"/>
    </body>
  </worldbody>
</mujoco>
