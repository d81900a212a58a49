<mujoco model="vase_0">
  <asset>
    <mesh name="visual0" file="meshes/vase_0_visual0.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.869 0.844 0.766 1"/>
      <geom name="col0" type="cylinder" pos="0 0 0.1459" size="0.045 0.1459" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
