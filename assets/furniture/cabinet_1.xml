<mujoco model="cabinet_1">
  <asset>
    <mesh name="visual0" file="meshes/cabinet_1_visual0.obj"/>
    <mesh name="visual1" file="meshes/cabinet_1_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.544 0.614 0.513 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.813 0.822 0.837 1"/>
      <geom name="col0" type="box" pos="-0.0125 0 0.9028" size="0.1602 0.2975 0.9028" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
