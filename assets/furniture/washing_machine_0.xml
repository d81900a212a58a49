<mujoco model="washing_machine_0">
  <asset>
    <mesh name="visual0" file="meshes/washing_machine_0_visual0.obj"/>
    <mesh name="visual1" file="meshes/washing_machine_0_visual1.obj"/>
    <mesh name="visual2" file="meshes/washing_machine_0_visual2.obj"/>
  </asset>
  <worldbody>
    <body name="root">
      <geom name="visual0" type="mesh" mesh="visual0" group="1" contype="0" conaffinity="0" rgba="0.688 0.697 0.724 1"/>
      <geom name="visual1" type="mesh" mesh="visual1" group="1" contype="0" conaffinity="0" rgba="0.866 0.874 0.876 1"/>
      <geom name="visual2" type="mesh" mesh="visual2" group="1" contype="0" conaffinity="0" rgba="0.709 0.786 0.836 1"/>
      <geom name="col0" type="box" pos="-0.025 0 0.4194" size="0.2765 0.3047 0.4194" group="3" contype="1" conaffinity="1" rgba="0.9 0.3 0.3 0.4"/>
    </body>
  </worldbody>
</mujoco>
