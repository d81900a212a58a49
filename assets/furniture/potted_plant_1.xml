<mujoco model="potted_plant_1">
  <asset>
    <mesh name="visual0" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="visual1" file="meshes/potted_plant_1_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.908 0.906 0.889 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.172 0.366 0.162 1"/>
      <geom name="col0" type="box" pos="0 0 0.2071" size="0.1538 0.1538 0.2071" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="box" pos="0 0 0.8183" size="0.08 0.08 0.4042" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
