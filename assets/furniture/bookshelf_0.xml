<mujoco model="bookshelf_0">
  <asset>
    <mesh name="visual0" file="meshes/bookshelf_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/bookshelf_0_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.567 0.383 0.227 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.913 0.921 0.9 1"/>
      <geom name="col0" type="box" pos="0 -0.4227 0.9437" size="0.157 0.01 0.9437" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="box" pos="0 0.4227 0.9437" size="0.157 0.01 0.9437" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col2" type="box" pos="-0.151 0 0.9437" size="0.006 0.4327 0.9437" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col3" type="box" pos="0 0 0.035" size="0.157 0.4327 0.035" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col4" type="box" pos="0 0 1.8774" size="0.157 0.4327 0.01" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col5" type="box" pos="0.0035 0 0.5094" size="0.1485 0.4327 0.01" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col6" type="box" pos="0.0035 0 0.9587" size="0.1485 0.4327 0.01" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col7" type="box" pos="0.0035 0 1.4081" size="0.1485 0.4327 0.01" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
