<mujoco model="wardrobe_0">
  <asset>
    <mesh name="visual0" file="meshes/wardrobe_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/wardrobe_0_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.319 0.213 0.134 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.809 0.822 0.831 1"/>
      <geom name="col0" type="box" pos="-0.0075 0 1.0424" size="0.2912 0.5148 1.0424" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
