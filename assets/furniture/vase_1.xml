<mujoco model="vase_1">
  <asset>
    <mesh name="visual0" file="meshes/vase_1_visual0.obj"/>
    <mesh name="visual1" file="meshes/vase_1_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.864 0.844 0.766 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.178 0.373 0.168 1"/>
      <geom name="col0" type="cylinder" pos="-0.0054 -0.0057 0.1108" size="0.0598 0.1108" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
