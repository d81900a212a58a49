<mujoco model="potted_plant_2">
  <asset>
    <mesh name="visual0" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="visual1" file="meshes/potted_plant_2_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.919 0.909 0.9 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.164 0.348 0.153 1"/>
      <geom name="col0" type="cylinder" pos="-0.0013 -0.0008 0.0667" size="0.0703 0.0667" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="cylinder" pos="-0.0013 -0.0008 0.2486" size="0.055 0.1153" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
