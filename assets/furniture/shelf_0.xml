<mujoco model="shelf_0">
  <asset>
    <mesh name="visual0" file="meshes/shelf_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/shelf_0_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.914 0.913 0.881 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.34 0.226 0.142 1"/>
      <geom name="col0" type="box" pos="0 -0.4751 0.6658" size="0.1538 0.0125 0.6658" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="box" pos="0 0.4751 0.6658" size="0.1538 0.0125 0.6658" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col2" type="box" pos="0 0 0.05" size="0.1538 0.4876 0.05" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col3" type="box" pos="0 0 0.4897" size="0.1538 0.4626 0.0125" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col4" type="box" pos="0 0 0.8918" size="0.1538 0.4626 0.0125" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col5" type="box" pos="0 0 1.319" size="0.1538 0.4626 0.0125" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
