<mujoco model="sink_0">
  <asset>
    <mesh name="visual0" file="meshes/sink_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/sink_0_visual1.obj"/>
    <mesh name="visual2" file="meshes/sink_0_visual2.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.803 0.629 0.44 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.596 0.594 0.575 1"/>
      <geom name="visual2" type="mesh" mesh="visual2" group="1" contype="0" conaffinity="0" rgba="0.841 0.861 0.87 1"/>
      <geom name="col0" type="box" pos="0 0 0.4569" size="0.31 0.3981 0.4569" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="cylinder" pos="-0.25 0 1.0337" size="0.03 0.12" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
