<mujoco model="bottle_0">
  <asset>
    <mesh name="visual0" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="visual2" file="meshes/bottle_0_visual2.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.151 0.406 0.199 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.955 0.921 0.84 1"/>
      <geom name="visual2" type="mesh" mesh="visual2" group="1" contype="0" conaffinity="0" rgba="0.815 0.81 0.836 1"/>
      <geom name="col0" type="cylinder" pos="0 0 0.1554" size="0.0349 0.1554" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
