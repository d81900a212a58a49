<mujoco model="potted_plant_0">
  <asset>
    <mesh name="visual0" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/potted_plant_0_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.726 0.402 0.253 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.227 0.462 0.187 1"/>
      <geom name="col0" type="cylinder" pos="0.0118 0.0032 0.1853" size="0.1862 0.1853" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="cylinder" pos="0.0118 0.0032 0.6681" size="0.1942 0.2975" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
