<mujoco model="floor_lamp_0">
  <asset>
    <mesh name="visual0" file="meshes/floor_lamp_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/floor_lamp_0_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.826 0.836 0.851 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.947 0.924 0.903 1"/>
      <geom name="col0" type="cylinder" pos="0 0 0.015" size="0.14 0.015" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="cylinder" pos="0 0 0.6524" size="0.015 0.6224" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
