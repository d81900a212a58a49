<mujoco model="Whitby">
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
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="obj/chair/1/main"/>
  </default>

  <asset>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 4.17 0 0 4.17 0 2.5 4.17 0.05 0 4.17 0.05 2.5 -0.05 4.07 0 -0.05 4.07 2.5 -0.05 4.12 0 -0.05 4.12 2.5 4.17 4.07 0 4.17 4.07 2.5 4.17 4.12 0 4.17 4.12 2.5 0 -0.05 0 0 -0.05 2.5 0 4.17 0 0 4.17 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 4.17 0 0.05 4.17 2.5 4.07 -0.05 0 4.07 -0.05 2.5 4.07 0.676 0 4.07 0.676 2.5 4.12 -0.05 0 4.12 -0.05 2.5 4.12 0.676 0 4.12 0.676 2.5 4.07 1.576 0 4.07 1.576 2.5 4.07 2.11 0 4.07 2.11 2.5 4.12 1.576 0 4.12 1.576 2.5 4.12 2.11 0 4.12 2.11 2.5 4.07 0.626 2.1 4.07 0.626 2.5 4.07 1.626 2.1 4.07 1.626 2.5 4.12 0.626 2.1 4.12 0.626 2.5 4.12 1.626 2.1 4.12 1.626 2.5 4.07 2.01 0 4.07 2.01 2.5 4.07 2.446 0 4.07 2.446 2.5 4.12 2.01 0 4.12 2.01 2.5 4.12 2.446 0 4.12 2.446 2.5 4.07 3.346 0 4.07 3.346 2.5 4.07 4.17 0 4.07 4.17 2.5 4.12 3.346 0 4.12 3.346 2.5 4.12 4.17 0 4.12 4.17 2.5 4.07 2.396 2.1 4.07 2.396 2.5 4.07 3.396 2.1 4.07 3.396 2.5 4.12 2.396 2.1 4.12 2.396 2.5 4.12 3.396 2.1 4.12 3.396 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="struct/room1/walls" vertex="4.07 0 0 4.07 0 2.5 4.07 0.05 0 4.07 0.05 2.5 10.35 0 0 10.35 0 2.5 10.35 0.05 0 10.35 0.05 2.5 4.07 2.01 0 4.07 2.01 2.5 4.07 2.06 0 4.07 2.06 2.5 10.35 2.01 0 10.35 2.01 2.5 10.35 2.06 0 10.35 2.06 2.5 4.12 -0.05 0 4.12 -0.05 2.5 4.12 0.676 0 4.12 0.676 2.5 4.17 -0.05 0 4.17 -0.05 2.5 4.17 0.676 0 4.17 0.676 2.5 4.12 1.576 0 4.12 1.576 2.5 4.12 2.11 0 4.12 2.11 2.5 4.17 1.576 0 4.17 1.576 2.5 4.17 2.11 0 4.17 2.11 2.5 4.12 0.626 2.1 4.12 0.626 2.5 4.12 1.626 2.1 4.12 1.626 2.5 4.17 0.626 2.1 4.17 0.626 2.5 4.17 1.626 2.1 4.17 1.626 2.5 10.25 -0.05 0 10.25 -0.05 2.5 10.25 2.11 0 10.25 2.11 2.5 10.3 -0.05 0 10.3 -0.05 2.5 10.3 2.11 0 10.3 2.11 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="4.07 2.06 0 4.07 2.06 2.5 4.07 2.11 0 4.07 2.11 2.5 10.35 2.06 0 10.35 2.06 2.5 10.35 2.11 0 10.35 2.11 2.5 4.07 4.07 0 4.07 4.07 2.5 4.07 4.12 0 4.07 4.12 2.5 10.35 4.07 0 10.35 4.07 2.5 10.35 4.12 0 10.35 4.12 2.5 4.12 2.01 0 4.12 2.01 2.5 4.12 2.446 0 4.12 2.446 2.5 4.17 2.01 0 4.17 2.01 2.5 4.17 2.446 0 4.17 2.446 2.5 4.12 3.346 0 4.12 3.346 2.5 4.12 4.17 0 4.12 4.17 2.5 4.17 3.346 0 4.17 3.346 2.5 4.17 4.17 0 4.17 4.17 2.5 4.12 2.396 2.1 4.12 2.396 2.5 4.12 3.396 2.1 4.12 3.396 2.5 4.17 2.396 2.1 4.17 2.396 2.5 4.17 3.396 2.1 4.17 3.396 2.5 10.25 2.01 0 10.25 2.01 2.5 10.25 4.17 0 10.25 4.17 2.5 10.3 2.01 0 10.3 2.01 2.5 10.3 4.17 0 10.3 4.17 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 4.17 -0.05 0 4.17 -0.05 2.5 4.17 0 0 4.17 0 2.5 4.07 -0.05 0 4.07 -0.05 2.5 4.07 0 0 4.07 0 2.5 10.35 -0.05 0 10.35 -0.05 2.5 10.35 0 0 10.35 0 2.5 -0.05 4.12 0 -0.05 4.12 2.5 -0.05 4.17 0 -0.05 4.17 2.5 4.17 4.12 0 4.17 4.12 2.5 4.17 4.17 0 4.17 4.17 2.5 4.07 4.12 0 4.07 4.12 2.5 4.07 4.17 0 4.07 4.17 2.5 10.35 4.12 0 10.35 4.12 2.5 10.35 4.17 0 10.35 4.17 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 4.17 0 -0.05 4.17 2.5 0 -0.05 0 0 -0.05 2.5 0 4.17 0 0 4.17 2.5 10.3 -0.05 0 10.3 -0.05 2.5 10.3 2.11 0 10.3 2.11 2.5 10.35 -0.05 0 10.35 -0.05 2.5 10.35 2.11 0 10.35 2.11 2.5 10.3 2.01 0 10.3 2.01 2.5 10.3 4.17 0 10.3 4.17 2.5 10.35 2.01 0 10.35 2.01 2.5 10.35 4.17 0 10.35 4.17 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/1/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="6.15 3.06 0.1" pos="5.15 2.06 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="5.2 2.11 0.025" pos="5.15 2.06 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="2.11 0.05 1.25" pos="2.06 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="3.14 0.05 1.25" pos="7.21 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="3.14 0.05 1.25" pos="7.21 2.06 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="2.11 0.05 1.25" pos="2.06 4.12 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="3.14 0.05 1.25" pos="7.21 4.12 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.05 2.11 1.25" pos="0 2.06 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.05 0.363 1.25" pos="4.12 0.313 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.05 0.267 1.25" pos="4.12 1.843 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.05 0.218 1.25" pos="4.12 2.228 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.05 0.412 1.25" pos="4.12 3.758 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.05 1.08 1.25" pos="10.3 1.03 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.05 1.08 1.25" pos="10.3 3.09 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="2.06 2.06 0.005" pos="2.06 2.06 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.629 0.449 0.287 1"/>
    <geom name="struct/room0/walls" pos="-9.54792e-15 -1.02141e-14 -6.21725e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.85 0.91 0.84 1" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="3.09 1.03 0.005" pos="7.21 1.03 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.849 0.898 0.887 1"/>
    <geom name="struct/room1/walls" pos="-5.9508e-14 -8.21565e-15 -1.02141e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.9 0.84 0.84 1" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="3.09 1.03 0.005" pos="7.21 3.09 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.694 0.554 0.433 1"/>
    <geom name="struct/room2/walls" pos="-6.57252e-14 -2.75335e-14 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.88 0.85 0.93 1" mesh="struct/room2/walls"/>
    <geom name="struct/exterior/walls" pos="-4.08562e-14 -1.64313e-14 -9.99201e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="5.15 2.06 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="5.15 2.06 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="2.0966 0.527 0" quat="0.707107 0 0 0.707107">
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
    <frame pos="2.06 3.8337 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.328 0.223 0.143 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.06 0.06 0.071 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.099 0.109 0.15 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2918 2.2476 0">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.574 0.387 0.229 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.578 0.248 0.21 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.8662 0.2538 0" quat="0 0 0 1">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.8868 1.122 0" quat="0 0 0 1">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="2.77556e-16 1.13659e-17 -1.16573e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.961 0.936 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" pos="-4.23273e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.973 0.971 0.958 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/col0" size="0.2483 0.1839 0.22" pos="0.09 0 0.22" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.0975 0.205 0.2041" pos="-0.2458 0 0.5841" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.4857 0.38 0" quat="0.707107 0 0 0.707107">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.2497 3.4614 0" quat="0 0 0 1">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.876 0.854 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.707 0.644 0.547 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.6964 3.7679 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.436 0.453 0.479 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.222 0.222 0.239 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/visual2" pos="-1.38778e-16 0 -6.66134e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.822 0.838 0.853 1" mesh="obj/chair/1/visual2"/>
        <geom name="obj/chair/1/col0" size="0.2449 0.055" pos="0.0243 0 0.055" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.03 0.1477" pos="0.0243 0 0.2577" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.23 0.24 0.04" pos="0.0243 0 0.4454" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.03 0.22 0.2639" pos="-0.1957 0 0.7493" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col4" size="0.125 0.03 0.115" pos="-0.0007 -0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col5" size="0.125 0.03 0.115" pos="-0.0007 0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
