<mujoco model="shower_0">
  <asset>
    <mesh name="visual0" file="meshes/shower_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/shower_0_visual1.obj"/>
    <mesh name="visual2" file="meshes/shower_0_visual2.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.96 0.95 0.939 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.71 0.797 0.839 1"/>
      <geom name="visual2" type="mesh" mesh="visual2" group="1" contype="0" conaffinity="0" rgba="0.845 0.864 0.882 1"/>
      <geom name="col0" type="box" pos="0 0 0.9892" size="0.4437 0.4461 0.9892" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
