<mujoco model="bookshelf_1">
  <asset>
    <mesh name="visual0" file="meshes/bookshelf_1_visual0.obj"/>
    <mesh name="visual1" file="meshes/bookshelf_1_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.52 0.356 0.208 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.058 0.059 0.068 1"/>
      <geom name="col0" type="box" pos="0 -0.4791 0.9269" size="0.168 0.0125 0.9269" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="box" pos="0 0.4791 0.9269" size="0.168 0.0125 0.9269" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col2" type="box" pos="0 0 0.1075" size="0.168 0.4866 0.0125" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col3" type="box" pos="0 0 0.5347" size="0.168 0.4866 0.0125" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col4" type="box" pos="0 0 0.9619" size="0.168 0.4866 0.0125" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col5" type="box" pos="0 0 1.3891" size="0.168 0.4866 0.0125" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col6" type="box" pos="0 0 1.8413" size="0.168 0.4866 0.0125" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
