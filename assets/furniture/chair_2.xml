<mujoco model="chair_2">
  <asset>
    <mesh name="visual0" file="meshes/chair_2_visual0.obj"/>
    <mesh name="visual1" file="meshes/chair_2_visual1.obj"/>
    <mesh name="visual2" file="meshes/chair_2_visual2.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.436 0.453 0.479 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.222 0.222 0.239 1"/>
      <geom name="visual2" type="mesh" mesh="visual2" group="1" contype="0" conaffinity="0" rgba="0.822 0.838 0.853 1"/>
      <geom name="col0" type="cylinder" pos="0.0243 0 0.055" size="0.2449 0.055" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="cylinder" pos="0.0243 0 0.2577" size="0.03 0.1477" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col2" type="box" pos="0.0243 0 0.4454" size="0.23 0.24 0.04" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col3" type="box" pos="-0.1957 0 0.7493" size="0.03 0.22 0.2639" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col4" type="box" pos="-0.0007 -0.23 0.6004" size="0.125 0.03 0.115" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col5" type="box" pos="-0.0007 0.23 0.6004" size="0.125 0.03 0.115" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
