<mujoco model="counter_0">
  <asset>
    <mesh name="visual0" file="meshes/counter_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/counter_0_visual1.obj"/>
    <mesh name="visual2" file="meshes/counter_0_visual2.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.794 0.624 0.433 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.813 0.803 0.764 1"/>
      <geom name="visual2" type="mesh" mesh="visual2" group="1" contype="0" conaffinity="0" rgba="0.821 0.834 0.861 1"/>
      <geom name="col0" type="box" pos="0 0 0.4439" size="0.31 0.5886 0.4439" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
