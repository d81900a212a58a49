<mujoco model="couch_0">
  <asset>
    <mesh name="visual0" file="meshes/couch_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/couch_0_visual1.obj"/>
    <mesh name="visual2" file="meshes/couch_0_visual2.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.29 0.405 0.305 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.339 0.478 0.362 1"/>
      <geom name="visual2" type="mesh" mesh="visual2" group="1" contype="0" conaffinity="0" rgba="0.331 0.217 0.138 1"/>
      <geom name="col0" type="box" pos="0 0 0.26" size="0.457 1.0234 0.26" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="box" pos="-0.282 0 0.678" size="0.175 0.8434 0.158" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col2" type="box" pos="0 -0.9334 0.575" size="0.457 0.09 0.055" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col3" type="box" pos="0 0.9334 0.575" size="0.457 0.09 0.055" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
