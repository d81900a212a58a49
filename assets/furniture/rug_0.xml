<mujoco model="rug_0">
  <asset>
    <mesh name="visual0" file="meshes/rug_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/rug_0_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.55 0.239 0.197 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.245 0.32 0.465 1"/>
    </body>
  </worldbody>
</mujoco>
