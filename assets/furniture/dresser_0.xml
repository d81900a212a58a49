<mujoco model="dresser_0">
  <asset>
    <mesh name="visual0" file="meshes/dresser_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/dresser_0_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.324 0.217 0.14 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.855 0.857 0.879 1"/>
      <geom name="col0" type="box" pos="-0.0125 0 0.4409" size="0.2137 0.5157 0.4409" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
