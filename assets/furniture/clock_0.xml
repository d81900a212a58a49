<mujoco model="clock_0">
  <asset>
    <mesh name="visual0" file="meshes/clock_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/clock_0_visual1.obj"/>
    <mesh name="visual2" file="meshes/clock_0_visual2.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.67 0.142 0.115 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.951 0.945 0.905 1"/>
      <geom name="visual2" type="mesh" mesh="visual2" group="1" contype="0" conaffinity="0" rgba="0.063 0.063 0.074 1"/>
      <geom name="col0" type="box" pos="-0.005 0 0.1268" size="0.03 0.1 0.1268" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
