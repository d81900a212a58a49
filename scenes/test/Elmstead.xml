<mujoco model="Elmstead">
  <compiler angle="radian" meshdir="../../assets/furniture"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="obj/tv/1/main"/>
    <default class="obj/chair/1/main"/>
  </default>

  <asset>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 3.93 0 0 3.93 0 2.5 3.93 0.05 0 3.93 0.05 2.5 -0.05 3.83 0 -0.05 3.83 2.5 -0.05 3.88 0 -0.05 3.88 2.5 0.547 3.83 0 0.547 3.83 2.5 0.547 3.88 0 0.547 3.88 2.5 1.447 3.83 0 1.447 3.83 2.5 1.447 3.88 0 1.447 3.88 2.5 3.93 3.83 0 3.93 3.83 2.5 3.93 3.88 0 3.93 3.88 2.5 0.497 3.83 2.1 0.497 3.83 2.5 0.497 3.88 2.1 0.497 3.88 2.5 1.497 3.83 2.1 1.497 3.83 2.5 1.497 3.88 2.1 1.497 3.88 2.5 0 -0.05 0 0 -0.05 2.5 0 3.93 0 0 3.93 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 3.93 0 0.05 3.93 2.5 3.83 -0.05 0 3.83 -0.05 2.5 3.83 2.553 0 3.83 2.553 2.5 3.88 -0.05 0 3.88 -0.05 2.5 3.88 2.553 0 3.88 2.553 2.5 3.83 3.453 0 3.83 3.453 2.5 3.83 3.93 0 3.83 3.93 2.5 3.88 3.453 0 3.88 3.453 2.5 3.88 3.93 0 3.88 3.93 2.5 3.83 2.503 2.1 3.83 2.503 2.5 3.83 3.503 2.1 3.83 3.503 2.5 3.88 2.503 2.1 3.88 2.503 2.5 3.88 3.503 2.1 3.88 3.503 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room1/walls" vertex="-0.05 3.88 0 -0.05 3.88 2.5 -0.05 3.93 0 -0.05 3.93 2.5 0.547 3.88 0 0.547 3.88 2.5 0.547 3.93 0 0.547 3.93 2.5 1.447 3.88 0 1.447 3.88 2.5 1.447 3.93 0 1.447 3.93 2.5 3.93 3.88 0 3.93 3.88 2.5 3.93 3.93 0 3.93 3.93 2.5 0.497 3.88 2.1 0.497 3.88 2.5 0.497 3.93 2.1 0.497 3.93 2.5 1.497 3.88 2.1 1.497 3.88 2.5 1.497 3.93 2.1 1.497 3.93 2.5 -0.05 5.77 0 -0.05 5.77 2.5 -0.05 5.82 0 -0.05 5.82 2.5 3.93 5.77 0 3.93 5.77 2.5 3.93 5.82 0 3.93 5.82 2.5 0 3.83 0 0 3.83 2.5 0 5.87 0 0 5.87 2.5 0.05 3.83 0 0.05 3.83 2.5 0.05 5.87 0 0.05 5.87 2.5 3.83 3.83 0 3.83 3.83 2.5 3.83 5.87 0 3.83 5.87 2.5 3.88 3.83 0 3.88 3.83 2.5 3.88 5.87 0 3.88 5.87 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="3.83 0 0 3.83 0 2.5 3.83 0.05 0 3.83 0.05 2.5 5.87 0 0 5.87 0 2.5 5.87 0.05 0 5.87 0.05 2.5 3.83 5.77 0 3.83 5.77 2.5 3.83 5.82 0 3.83 5.82 2.5 5.87 5.77 0 5.87 5.77 2.5 5.87 5.82 0 5.87 5.82 2.5 3.88 -0.05 0 3.88 -0.05 2.5 3.88 2.553 0 3.88 2.553 2.5 3.93 -0.05 0 3.93 -0.05 2.5 3.93 2.553 0 3.93 2.553 2.5 3.88 3.453 0 3.88 3.453 2.5 3.88 3.93 0 3.88 3.93 2.5 3.93 3.453 0 3.93 3.453 2.5 3.93 3.93 0 3.93 3.93 2.5 3.88 2.503 2.1 3.88 2.503 2.5 3.88 3.503 2.1 3.88 3.503 2.5 3.93 2.503 2.1 3.93 2.503 2.5 3.93 3.503 2.1 3.93 3.503 2.5 3.88 3.83 0 3.88 3.83 2.5 3.88 5.87 0 3.88 5.87 2.5 3.93 3.83 0 3.93 3.83 2.5 3.93 5.87 0 3.93 5.87 2.5 5.77 -0.05 0 5.77 -0.05 2.5 5.77 5.87 0 5.77 5.87 2.5 5.82 -0.05 0 5.82 -0.05 2.5 5.82 5.87 0 5.82 5.87 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 3.93 -0.05 0 3.93 -0.05 2.5 3.93 0 0 3.93 0 2.5 3.83 -0.05 0 3.83 -0.05 2.5 3.83 0 0 3.83 0 2.5 5.87 -0.05 0 5.87 -0.05 2.5 5.87 0 0 5.87 0 2.5 -0.05 5.82 0 -0.05 5.82 2.5 -0.05 5.87 0 -0.05 5.87 2.5 3.93 5.82 0 3.93 5.82 2.5 3.93 5.87 0 3.93 5.87 2.5 3.83 5.82 0 3.83 5.82 2.5 3.83 5.87 0 3.83 5.87 2.5 5.87 5.82 0 5.87 5.82 2.5 5.87 5.87 0 5.87 5.87 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 3.93 0 -0.05 3.93 2.5 0 -0.05 0 0 -0.05 2.5 0 3.93 0 0 3.93 2.5 -0.05 3.83 0 -0.05 3.83 2.5 -0.05 5.87 0 -0.05 5.87 2.5 0 3.83 0 0 3.83 2.5 0 5.87 0 0 5.87 2.5 5.82 -0.05 0 5.82 -0.05 2.5 5.82 5.87 0 5.82 5.87 2.5 5.87 -0.05 0 5.87 -0.05 2.5 5.87 5.87 0 5.87 5.87 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="obj/tv/1/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/1/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/1/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="3.91 3.91 0.1" pos="2.91 2.91 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="2.96 2.96 0.025" pos="2.91 2.91 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.99 0.05 1.25" pos="1.94 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.02 0.05 1.25" pos="4.85 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="0.2985 0.05 1.25" pos="0.2485 3.88 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="1.2415 0.05 1.25" pos="2.6885 3.88 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="1.99 0.05 1.25" pos="1.94 5.82 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="1.02 0.05 1.25" pos="4.85 5.82 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.05 1.99 1.25" pos="0 1.94 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.05 1.02 1.25" pos="0 4.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.05 1.3015 1.25" pos="3.88 1.2515 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.05 0.2385 1.25" pos="3.88 3.6915 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.05 1.02 1.25" pos="3.88 4.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.05 2.96 1.25" pos="5.82 2.91 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="1.94 1.94 0.005" pos="1.94 1.94 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.65 0.451 0.305 1"/>
    <geom name="struct/room0/walls" pos="-1.70974e-14 -1.64313e-14 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.8 0.84 0.86 1" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.94 0.97 0.005" pos="1.94 4.85 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.79 0.817 0.857 1"/>
    <geom name="struct/room1/walls" pos="-1.4877e-14 -3.64153e-14 -9.54792e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.88 0.85 0.93 1" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="0.97 2.91 0.005" pos="4.85 2.91 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.702 0.555 0.438 1"/>
    <geom name="struct/room2/walls" pos="-2.84217e-14 -1.68754e-14 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.9 0.84 0.84 1" mesh="struct/room2/walls"/>
    <geom name="struct/exterior/walls" pos="-1.55431e-14 -1.55431e-14 -6.66134e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="2.91 2.91 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="2.91 2.91 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="1.5085 0.527 0" quat="0.707107 0 0 0.707107">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="4.02456e-16 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.29 0.405 0.305 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="1.51788e-17 0 -2.88658e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.339 0.478 0.362 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="0 0 -2.63678e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.331 0.217 0.138 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.457 1.0234 0.26" pos="0 0 0.26" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.175 0.8434 0.158" pos="-0.282 0 0.678" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.457 0.09 0.055" pos="0 -0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.457 0.09 0.055" pos="0 0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.27 2.1142 0">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.224 0.225 0.243 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.101 0.111 0.151 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.4309 1.1702 0" quat="0 0 0 1">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.45 0.471 0.496 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.487 0.508 0.541 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.33 0.22 0.139 1" mesh="obj/chair/0/visual2"/>
        <geom name="obj/chair/0/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.5062 5.1241 0" quat="0 0 0 1">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.963 0.949 0.937 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.818 0.807 0.791 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.855 0.866 0.879 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.38 5.3159 0">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.85 4.7697 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.876 0.854 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.707 0.644 0.547 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.0156 0.27 0" quat="0.707107 0 0 0.707107">
      <body name="obj/tv/1/root">
        <geom name="obj/tv/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.224 0.225 0.243 1" mesh="obj/tv/1/visual0"/>
        <geom name="obj/tv/1/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/tv/1/visual1"/>
        <geom name="obj/tv/1/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.101 0.111 0.151 1" mesh="obj/tv/1/visual2"/>
        <geom name="obj/tv/1/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/1/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/1/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.5282 1.9667 0" quat="0 0 0 1">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.574 0.387 0.229 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.578 0.248 0.21 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
