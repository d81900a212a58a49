<mujoco model="Thirsk">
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
    <default class="obj/counter/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/clock/0/main"/>
    <default class="obj/bottle/0/main"/>
  </default>

  <asset>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 4.19 0 0 4.19 0 2.5 4.19 0.05 0 4.19 0.05 2.5 -0.05 4.09 0 -0.05 4.09 2.5 -0.05 4.14 0 -0.05 4.14 2.5 1.19 4.09 0 1.19 4.09 2.5 1.19 4.14 0 1.19 4.14 2.5 2.09 4.09 0 2.09 4.09 2.5 2.09 4.14 0 2.09 4.14 2.5 4.19 4.09 0 4.19 4.09 2.5 4.19 4.14 0 4.19 4.14 2.5 1.14 4.09 2.1 1.14 4.09 2.5 1.14 4.14 2.1 1.14 4.14 2.5 2.14 4.09 2.1 2.14 4.09 2.5 2.14 4.14 2.1 2.14 4.14 2.5 0 -0.05 0 0 -0.05 2.5 0 4.19 0 0 4.19 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 4.19 0 0.05 4.19 2.5 4.09 -0.05 0 4.09 -0.05 2.5 4.09 0.607 0 4.09 0.607 2.5 4.14 -0.05 0 4.14 -0.05 2.5 4.14 0.607 0 4.14 0.607 2.5 4.09 1.507 0 4.09 1.507 2.5 4.09 4.19 0 4.09 4.19 2.5 4.14 1.507 0 4.14 1.507 2.5 4.14 4.19 0 4.14 4.19 2.5 4.09 0.557 2.1 4.09 0.557 2.5 4.09 1.557 2.1 4.09 1.557 2.5 4.14 0.557 2.1 4.14 0.557 2.5 4.14 1.557 2.1 4.14 1.557 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room1/walls" vertex="-0.05 4.14 0 -0.05 4.14 2.5 -0.05 4.19 0 -0.05 4.19 2.5 1.19 4.14 0 1.19 4.14 2.5 1.19 4.19 0 1.19 4.19 2.5 2.09 4.14 0 2.09 4.14 2.5 2.09 4.19 0 2.09 4.19 2.5 4.19 4.14 0 4.19 4.14 2.5 4.19 4.19 0 4.19 4.19 2.5 1.14 4.14 2.1 1.14 4.14 2.5 1.14 4.19 2.1 1.14 4.19 2.5 2.14 4.14 2.1 2.14 4.14 2.5 2.14 4.19 2.1 2.14 4.19 2.5 -0.05 6.16 0 -0.05 6.16 2.5 -0.05 6.21 0 -0.05 6.21 2.5 4.19 6.16 0 4.19 6.16 2.5 4.19 6.21 0 4.19 6.21 2.5 0 4.09 0 0 4.09 2.5 0 6.26 0 0 6.26 2.5 0.05 4.09 0 0.05 4.09 2.5 0.05 6.26 0 0.05 6.26 2.5 4.09 4.09 0 4.09 4.09 2.5 4.09 6.26 0 4.09 6.26 2.5 4.14 4.09 0 4.14 4.09 2.5 4.14 6.26 0 4.14 6.26 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="4.09 0 0 4.09 0 2.5 4.09 0.05 0 4.09 0.05 2.5 6.26 0 0 6.26 0 2.5 6.26 0.05 0 6.26 0.05 2.5 4.09 6.16 0 4.09 6.16 2.5 4.09 6.21 0 4.09 6.21 2.5 4.732 6.16 0 4.732 6.16 2.5 4.732 6.21 0 4.732 6.21 2.5 5.632 6.16 0 5.632 6.16 2.5 5.632 6.21 0 5.632 6.21 2.5 6.26 6.16 0 6.26 6.16 2.5 6.26 6.21 0 6.26 6.21 2.5 4.682 6.16 2.1 4.682 6.16 2.5 4.682 6.21 2.1 4.682 6.21 2.5 5.682 6.16 2.1 5.682 6.16 2.5 5.682 6.21 2.1 5.682 6.21 2.5 4.14 -0.05 0 4.14 -0.05 2.5 4.14 0.607 0 4.14 0.607 2.5 4.19 -0.05 0 4.19 -0.05 2.5 4.19 0.607 0 4.19 0.607 2.5 4.14 1.507 0 4.14 1.507 2.5 4.14 4.19 0 4.14 4.19 2.5 4.19 1.507 0 4.19 1.507 2.5 4.19 4.19 0 4.19 4.19 2.5 4.14 0.557 2.1 4.14 0.557 2.5 4.14 1.557 2.1 4.14 1.557 2.5 4.19 0.557 2.1 4.19 0.557 2.5 4.19 1.557 2.1 4.19 1.557 2.5 4.14 4.09 0 4.14 4.09 2.5 4.14 6.26 0 4.14 6.26 2.5 4.19 4.09 0 4.19 4.09 2.5 4.19 6.26 0 4.19 6.26 2.5 6.16 -0.05 0 6.16 -0.05 2.5 6.16 6.26 0 6.16 6.26 2.5 6.21 -0.05 0 6.21 -0.05 2.5 6.21 6.26 0 6.21 6.26 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="struct/room3/walls" vertex="-0.05 6.21 0 -0.05 6.21 2.5 -0.05 6.26 0 -0.05 6.26 2.5 4.19 6.21 0 4.19 6.21 2.5 4.19 6.26 0 4.19 6.26 2.5 4.09 6.21 0 4.09 6.21 2.5 4.09 6.26 0 4.09 6.26 2.5 4.732 6.21 0 4.732 6.21 2.5 4.732 6.26 0 4.732 6.26 2.5 5.632 6.21 0 5.632 6.21 2.5 5.632 6.26 0 5.632 6.26 2.5 6.26 6.21 0 6.26 6.21 2.5 6.26 6.26 0 6.26 6.26 2.5 4.682 6.21 2.1 4.682 6.21 2.5 4.682 6.26 2.1 4.682 6.26 2.5 5.682 6.21 2.1 5.682 6.21 2.5 5.682 6.26 2.1 5.682 6.26 2.5 -0.05 8.23 0 -0.05 8.23 2.5 -0.05 8.28 0 -0.05 8.28 2.5 6.26 8.23 0 6.26 8.23 2.5 6.26 8.28 0 6.26 8.28 2.5 0 6.16 0 0 6.16 2.5 0 8.33 0 0 8.33 2.5 0.05 6.16 0 0.05 6.16 2.5 0.05 8.33 0 0.05 8.33 2.5 6.16 6.16 0 6.16 6.16 2.5 6.16 8.33 0 6.16 8.33 2.5 6.21 6.16 0 6.21 6.16 2.5 6.21 8.33 0 6.21 8.33 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 4.19 -0.05 0 4.19 -0.05 2.5 4.19 0 0 4.19 0 2.5 4.09 -0.05 0 4.09 -0.05 2.5 4.09 0 0 4.09 0 2.5 6.26 -0.05 0 6.26 -0.05 2.5 6.26 0 0 6.26 0 2.5 -0.05 8.28 0 -0.05 8.28 2.5 -0.05 8.33 0 -0.05 8.33 2.5 6.26 8.28 0 6.26 8.28 2.5 6.26 8.33 0 6.26 8.33 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 4.19 0 -0.05 4.19 2.5 0 -0.05 0 0 -0.05 2.5 0 4.19 0 0 4.19 2.5 -0.05 4.09 0 -0.05 4.09 2.5 -0.05 6.26 0 -0.05 6.26 2.5 0 4.09 0 0 4.09 2.5 0 6.26 0 0 6.26 2.5 -0.05 6.16 0 -0.05 6.16 2.5 -0.05 8.33 0 -0.05 8.33 2.5 0 6.16 0 0 6.16 2.5 0 8.33 0 0 8.33 2.5 6.21 -0.05 0 6.21 -0.05 2.5 6.21 6.26 0 6.21 6.26 2.5 6.26 -0.05 0 6.26 -0.05 2.5 6.26 6.26 0 6.26 6.26 2.5 6.21 6.16 0 6.21 6.16 2.5 6.21 8.33 0 6.21 8.33 2.5 6.26 6.16 0 6.26 6.16 2.5 6.26 8.33 0 6.26 8.33 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/0/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="4.105 5.14 0.1" pos="3.105 4.14 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="3.155 4.19 0.025" pos="3.105 4.14 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="2.12 0.05 1.25" pos="2.07 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.085 0.05 1.25" pos="5.175 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="0.62 0.05 1.25" pos="0.57 4.14 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="1.05 0.05 1.25" pos="3.14 4.14 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="2.12 0.05 1.25" pos="2.07 6.21 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.321 0.05 1.25" pos="4.411 6.21 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.314 0.05 1.25" pos="5.946 6.21 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="3.155 0.05 1.25" pos="3.105 8.28 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.05 2.12 1.25" pos="0 2.07 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.05 1.085 1.25" pos="0 5.175 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.05 1.085 1.25" pos="0 7.245 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.05 0.3285 1.25" pos="4.14 0.2785 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 1.3415 1.25" pos="4.14 2.8485 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 1.085 1.25" pos="4.14 5.175 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 3.155 1.25" pos="6.21 3.105 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 1.085 1.25" pos="6.21 7.245 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="2.07 2.07 0.005" pos="2.07 2.07 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.638 0.479 0.336 1"/>
    <geom name="struct/room0/walls" pos="-1.68754e-14 -1.73195e-14 -1.06581e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.88 0.78 1" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="2.07 1.035 0.005" pos="2.07 5.175 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.842 0.876 0.909 1"/>
    <geom name="struct/room1/walls" pos="-1.77636e-14 -4.35207e-14 -1.06581e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.9 0.84 0.84 1" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.035 3.105 0.005" pos="5.175 3.105 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.725 0.738 0.734 1"/>
    <geom name="struct/room2/walls" pos="-3.64153e-14 -2.08722e-14 -9.10383e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.85 0.91 0.84 1" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="3.105 1.035 0.005" pos="3.105 7.245 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.748 0.541 0.445 1"/>
    <geom name="struct/room3/walls" pos="-2.88658e-14 -6.75016e-14 -1.17684e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.95 0.93 0.88 1" mesh="struct/room3/walls"/>
    <geom name="struct/exterior/walls" pos="-1.64313e-14 -2.22045e-14 -7.10543e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="3.105 4.14 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="3.105 4.14 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="1.6844 0.527 0" quat="0.707107 0 0 0.707107">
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
    <frame pos="3.3583 3.8537 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.328 0.223 0.143 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.06 0.06 0.071 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.099 0.109 0.15 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.3522 2.9723 0">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.436 0.453 0.479 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.222 0.222 0.239 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/visual2" pos="-1.38778e-16 0 -6.66134e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.822 0.838 0.853 1" mesh="obj/chair/0/visual2"/>
        <geom name="obj/chair/0/col0" size="0.2449 0.055" pos="0.0243 0 0.055" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.03 0.1477" pos="0.0243 0 0.2577" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.23 0.24 0.04" pos="0.0243 0 0.4454" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.03 0.22 0.2639" pos="-0.1957 0 0.7493" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col4" size="0.125 0.03 0.115" pos="-0.0007 -0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col5" size="0.125 0.03 0.115" pos="-0.0007 0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.7226 5.7967 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="2.77556e-16 1.13659e-17 -1.16573e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.961 0.936 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" pos="-4.23273e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.973 0.971 0.958 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/col0" size="0.2483 0.1839 0.22" pos="0.09 0 0.22" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.0975 0.205 0.2041" pos="-0.2458 0 0.5841" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.38 5.5902 0">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.8085 0.8399 0" quat="0 0 0 1">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.881 0.897 0.879 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.214 0.234 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.83 1.8114 0" quat="0 0 0 1">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.794 0.624 0.433 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.813 0.803 0.764 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.821 0.834 0.861 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.082 7.245 0">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.563 0.374 0.223 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.921 0.896 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.433 0.448 0.481 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.8979 1.5675 0.8879" quat="0.850874 0 0 -0.52537">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.916 0.925 0.908 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.25 0.142 0.07 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.7554 1.7756 0.8879" quat="0.824035 0 0 -0.566539">
      <body name="obj/clock/0/root">
        <geom name="obj/clock/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.67 0.142 0.115 1" mesh="obj/clock/0/visual0"/>
        <geom name="obj/clock/0/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.951 0.945 0.905 1" mesh="obj/clock/0/visual1"/>
        <geom name="obj/clock/0/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.063 0.063 0.074 1" mesh="obj/clock/0/visual2"/>
        <geom name="obj/clock/0/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.6713 2.0226 0.8879" quat="0.417458 0 0 0.908696">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.151 0.406 0.199 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.955 0.921 0.84 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.815 0.81 0.836 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
