<mujoco model="chair_0">
  <asset>
    <mesh name="visual0" file="meshes/chair_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/chair_0_visual1.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.574 0.387 0.229 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.578 0.248 0.21 1"/>
      <geom name="col0" type="box" pos="0.2018 -0.2068 0.1913" size="0.02 0.02 0.1913" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col1" type="box" pos="0.2018 0.2068 0.1913" size="0.02 0.02 0.1913" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col2" type="box" pos="-0.2018 -0.2068 0.1913" size="0.02 0.02 0.1913" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col3" type="box" pos="-0.2018 0.2068 0.1913" size="0.02 0.02 0.1913" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col4" type="box" pos="0 0 0.4101" size="0.2218 0.2268 0.0275" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
      <geom name="col5" type="box" pos="-0.2018 0 0.6557" size="0.02 0.2268 0.2181" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
