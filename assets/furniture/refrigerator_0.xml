<mujoco model="refrigerator_0">
  <asset>
    <mesh name="visual0" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/refrigerator_0_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.881 0.897 0.879 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.213 0.214 0.234 1"/>
      <geom name="col0" type="box" pos="-0.016 0 0.897" size="0.3155 0.3729 0.897" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
