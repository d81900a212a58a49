<mujoco model="desk_0">
  <asset>
    <mesh name="visual0" file="meshes/desk_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/desk_0_visual1.obj"/>
    <mesh name="visual2" file="meshes/desk_0_visual2.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.791 0.626 0.435 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.897 0.909 0.876 1"/>
      <geom name="visual2" type="mesh" mesh="visual2" group="1" contype="0" conaffinity="0" rgba="0.827 0.84 0.862 1"/>
      <geom name="col0" type="box" pos="0 0 0.7495" size="0.3086 0.6539 0.015" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="box" pos="-0.01 0.4439 0.3673" size="0.2986 0.21 0.3673" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col2" type="box" pos="-0.005 -0.6389 0.3673" size="0.2836 0.015 0.3673" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col3" type="box" pos="-0.2786 0 0.5423" size="0.01 0.6539 0.1923" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
