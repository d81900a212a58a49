<mujoco model="Dalby">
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
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="obj/chair/1/main"/>
  </default>

  <asset>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 3.69 0 0 3.69 0 2.5 3.69 0.05 0 3.69 0.05 2.5 -0.05 3.59 0 -0.05 3.59 2.5 -0.05 3.64 0 -0.05 3.64 2.5 2.072 3.59 0 2.072 3.59 2.5 2.072 3.64 0 2.072 3.64 2.5 2.972 3.59 0 2.972 3.59 2.5 2.972 3.64 0 2.972 3.64 2.5 3.69 3.59 0 3.69 3.59 2.5 3.69 3.64 0 3.69 3.64 2.5 2.022 3.59 2.1 2.022 3.59 2.5 2.022 3.64 2.1 2.022 3.64 2.5 3.022 3.59 2.1 3.022 3.59 2.5 3.022 3.64 2.1 3.022 3.64 2.5 0 -0.05 0 0 -0.05 2.5 0 3.69 0 0 3.69 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 3.69 0 0.05 3.69 2.5 3.59 -0.05 0 3.59 -0.05 2.5 3.59 0.3 0 3.59 0.3 2.5 3.64 -0.05 0 3.64 -0.05 2.5 3.64 0.3 0 3.64 0.3 2.5 3.59 3.34 0 3.59 3.34 2.5 3.59 3.69 0 3.59 3.69 2.5 3.64 3.34 0 3.64 3.34 2.5 3.64 3.69 0 3.64 3.69 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room1/walls" vertex="-0.05 3.64 0 -0.05 3.64 2.5 -0.05 3.69 0 -0.05 3.69 2.5 2.072 3.64 0 2.072 3.64 2.5 2.072 3.69 0 2.072 3.69 2.5 2.972 3.64 0 2.972 3.64 2.5 2.972 3.69 0 2.972 3.69 2.5 3.69 3.64 0 3.69 3.64 2.5 3.69 3.69 0 3.69 3.69 2.5 2.022 3.64 2.1 2.022 3.64 2.5 2.022 3.69 2.1 2.022 3.69 2.5 3.022 3.64 2.1 3.022 3.64 2.5 3.022 3.69 2.1 3.022 3.69 2.5 -0.05 5.41 0 -0.05 5.41 2.5 -0.05 5.46 0 -0.05 5.46 2.5 3.69 5.41 0 3.69 5.41 2.5 3.69 5.46 0 3.69 5.46 2.5 0 3.59 0 0 3.59 2.5 0 5.51 0 0 5.51 2.5 0.05 3.59 0 0.05 3.59 2.5 0.05 5.51 0 0.05 5.51 2.5 3.59 3.59 0 3.59 3.59 2.5 3.59 5.51 0 3.59 5.51 2.5 3.64 3.59 0 3.64 3.59 2.5 3.64 5.51 0 3.64 5.51 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="3.59 0 0 3.59 0 2.5 3.59 0.05 0 3.59 0.05 2.5 5.51 0 0 5.51 0 2.5 5.51 0.05 0 5.51 0.05 2.5 3.59 5.41 0 3.59 5.41 2.5 3.59 5.46 0 3.59 5.46 2.5 5.51 5.41 0 5.51 5.41 2.5 5.51 5.46 0 5.51 5.46 2.5 3.64 -0.05 0 3.64 -0.05 2.5 3.64 0.3 0 3.64 0.3 2.5 3.69 -0.05 0 3.69 -0.05 2.5 3.69 0.3 0 3.69 0.3 2.5 3.64 3.34 0 3.64 3.34 2.5 3.64 3.69 0 3.64 3.69 2.5 3.69 3.34 0 3.69 3.34 2.5 3.69 3.69 0 3.69 3.69 2.5 3.64 3.59 0 3.64 3.59 2.5 3.64 5.51 0 3.64 5.51 2.5 3.69 3.59 0 3.69 3.59 2.5 3.69 5.51 0 3.69 5.51 2.5 5.41 -0.05 0 5.41 -0.05 2.5 5.41 3.479 0 5.41 3.479 2.5 5.46 -0.05 0 5.46 -0.05 2.5 5.46 3.479 0 5.46 3.479 2.5 5.41 4.379 0 5.41 4.379 2.5 5.41 5.51 0 5.41 5.51 2.5 5.46 4.379 0 5.46 4.379 2.5 5.46 5.51 0 5.46 5.51 2.5 5.41 3.429 2.1 5.41 3.429 2.5 5.41 4.429 2.1 5.41 4.429 2.5 5.46 3.429 2.1 5.46 3.429 2.5 5.46 4.429 2.1 5.46 4.429 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room3/walls" vertex="5.41 0 0 5.41 0 2.5 5.41 0.05 0 5.41 0.05 2.5 7.33 0 0 7.33 0 2.5 7.33 0.05 0 7.33 0.05 2.5 5.41 5.41 0 5.41 5.41 2.5 5.41 5.46 0 5.41 5.46 2.5 7.33 5.41 0 7.33 5.41 2.5 7.33 5.46 0 7.33 5.46 2.5 5.46 -0.05 0 5.46 -0.05 2.5 5.46 3.479 0 5.46 3.479 2.5 5.51 -0.05 0 5.51 -0.05 2.5 5.51 3.479 0 5.51 3.479 2.5 5.46 4.379 0 5.46 4.379 2.5 5.46 5.51 0 5.46 5.51 2.5 5.51 4.379 0 5.51 4.379 2.5 5.51 5.51 0 5.51 5.51 2.5 5.46 3.429 2.1 5.46 3.429 2.5 5.46 4.429 2.1 5.46 4.429 2.5 5.51 3.429 2.1 5.51 3.429 2.5 5.51 4.429 2.1 5.51 4.429 2.5 7.23 -0.05 0 7.23 -0.05 2.5 7.23 5.51 0 7.23 5.51 2.5 7.28 -0.05 0 7.28 -0.05 2.5 7.28 5.51 0 7.28 5.51 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 3.69 -0.05 0 3.69 -0.05 2.5 3.69 0 0 3.69 0 2.5 3.59 -0.05 0 3.59 -0.05 2.5 3.59 0 0 3.59 0 2.5 5.51 -0.05 0 5.51 -0.05 2.5 5.51 0 0 5.51 0 2.5 5.41 -0.05 0 5.41 -0.05 2.5 5.41 0 0 5.41 0 2.5 7.33 -0.05 0 7.33 -0.05 2.5 7.33 0 0 7.33 0 2.5 -0.05 5.46 0 -0.05 5.46 2.5 -0.05 5.51 0 -0.05 5.51 2.5 3.69 5.46 0 3.69 5.46 2.5 3.69 5.51 0 3.69 5.51 2.5 3.59 5.46 0 3.59 5.46 2.5 3.59 5.51 0 3.59 5.51 2.5 5.51 5.46 0 5.51 5.46 2.5 5.51 5.51 0 5.51 5.51 2.5 5.41 5.46 0 5.41 5.46 2.5 5.41 5.51 0 5.41 5.51 2.5 7.33 5.46 0 7.33 5.46 2.5 7.33 5.51 0 7.33 5.51 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 3.69 0 -0.05 3.69 2.5 0 -0.05 0 0 -0.05 2.5 0 3.69 0 0 3.69 2.5 -0.05 3.59 0 -0.05 3.59 2.5 -0.05 5.51 0 -0.05 5.51 2.5 0 3.59 0 0 3.59 2.5 0 5.51 0 0 5.51 2.5 7.28 -0.05 0 7.28 -0.05 2.5 7.28 5.51 0 7.28 5.51 2.5 7.33 -0.05 0 7.33 -0.05 2.5 7.33 5.51 0 7.33 5.51 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/1/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="4.64 3.73 0.1" pos="3.64 2.73 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="3.69 2.78 0.025" pos="3.64 2.73 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.87 0.05 1.25" pos="1.82 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="0.96 0.05 1.25" pos="4.55 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="0.96 0.05 1.25" pos="6.37 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="1.061 0.05 1.25" pos="1.011 3.64 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.359 0.05 1.25" pos="3.331 3.64 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="1.87 0.05 1.25" pos="1.82 5.46 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.96 0.05 1.25" pos="4.55 5.46 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.96 0.05 1.25" pos="6.37 5.46 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.05 1.87 1.25" pos="0 1.82 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.05 0.96 1.25" pos="0 4.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.05 0.175 1.25" pos="3.64 0.125 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.05 0.175 1.25" pos="3.64 3.515 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 0.96 1.25" pos="3.64 4.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 1.7645 1.25" pos="5.46 1.7145 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 0.5655 1.25" pos="5.46 4.9445 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 2.78 1.25" pos="7.28 2.73 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="1.82 1.82 0.005" pos="1.82 1.82 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.608 0.42 0.318 1"/>
    <geom name="struct/room0/walls" pos="-1.06581e-14 -1.33227e-14 -9.76996e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.82 0.88 0.92 1" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.82 0.91 0.005" pos="1.82 4.55 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.797 0.817 0.874 1"/>
    <geom name="struct/room1/walls" pos="-1.28786e-14 -3.28626e-14 -8.88178e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.95 0.93 0.88 1" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="0.91 2.73 0.005" pos="4.55 2.73 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.764 0.757 0.708 1"/>
    <geom name="struct/room2/walls" pos="-1.42109e-14 -8.88178e-15 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.8 0.84 0.86 1" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="0.91 2.73 0.005" pos="6.37 2.73 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.759 0.534 0.433 1"/>
    <geom name="struct/room3/walls" pos="-1.42109e-14 -6.21725e-15 -2.88658e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.88 0.85 0.93 1" mesh="struct/room3/walls"/>
    <geom name="struct/exterior/walls" pos="-2.75335e-14 -2.04281e-14 -9.76996e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="3.64 2.73 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="3.64 2.73 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="1.1852 0.527 0" quat="0.707107 0 0 0.707107">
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
    <frame pos="1.0328 3.3537 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.328 0.223 0.143 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.06 0.06 0.071 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.099 0.109 0.15 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2918 1.9499 0">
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
    <frame pos="1.7612 5.0862 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.963 0.949 0.937 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.818 0.807 0.791 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.855 0.866 0.879 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.0315 5.08 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.0585 1.3816 0" quat="0 0 0 1">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.881 0.897 0.879 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.214 0.234 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.5466 1.0503 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.876 0.854 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.707 0.644 0.547 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.8805 5.1079 0" quat="0.707107 0 0 -0.707107">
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
