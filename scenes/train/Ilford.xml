<mujoco model="Ilford">
  <compiler angle="radian" meshdir="../../assets/furniture"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/oven/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/couch/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/1/main"/>
    <default class="obj/bed/0/main"/>
    <default class="obj/tv/1/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/bottle/0/main"/>
  </default>

  <asset>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 1.87 0 0 1.87 0 2.5 1.87 0.05 0 1.87 0.05 2.5 -0.05 5.41 0 -0.05 5.41 2.5 -0.05 5.46 0 -0.05 5.46 2.5 0.547 5.41 0 0.547 5.41 2.5 0.547 5.46 0 0.547 5.46 2.5 1.447 5.41 0 1.447 5.41 2.5 1.447 5.46 0 1.447 5.46 2.5 1.87 5.41 0 1.87 5.41 2.5 1.87 5.46 0 1.87 5.46 2.5 0.497 5.41 2.1 0.497 5.41 2.5 0.497 5.46 2.1 0.497 5.46 2.5 1.497 5.41 2.1 1.497 5.41 2.5 1.497 5.46 2.1 1.497 5.46 2.5 0 -0.05 0 0 -0.05 2.5 0 5.51 0 0 5.51 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 5.51 0 0.05 5.51 2.5 1.77 -0.05 0 1.77 -0.05 2.5 1.77 0.3 0 1.77 0.3 2.5 1.82 -0.05 0 1.82 -0.05 2.5 1.82 0.3 0 1.82 0.3 2.5 1.77 3.34 0 1.77 3.34 2.5 1.77 3.69 0 1.77 3.69 2.5 1.82 3.34 0 1.82 3.34 2.5 1.82 3.69 0 1.82 3.69 2.5 1.77 3.59 0 1.77 3.59 2.5 1.77 5.51 0 1.77 5.51 2.5 1.82 3.59 0 1.82 3.59 2.5 1.82 5.51 0 1.82 5.51 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room1/walls" vertex="1.77 0 0 1.77 0 2.5 1.77 0.05 0 1.77 0.05 2.5 5.51 0 0 5.51 0 2.5 5.51 0.05 0 5.51 0.05 2.5 1.77 3.59 0 1.77 3.59 2.5 1.77 3.64 0 1.77 3.64 2.5 2.618 3.59 0 2.618 3.59 2.5 2.618 3.64 0 2.618 3.64 2.5 3.518 3.59 0 3.518 3.59 2.5 3.518 3.64 0 3.518 3.64 2.5 5.51 3.59 0 5.51 3.59 2.5 5.51 3.64 0 5.51 3.64 2.5 2.568 3.59 2.1 2.568 3.59 2.5 2.568 3.64 2.1 2.568 3.64 2.5 3.568 3.59 2.1 3.568 3.59 2.5 3.568 3.64 2.1 3.568 3.64 2.5 1.82 -0.05 0 1.82 -0.05 2.5 1.82 0.3 0 1.82 0.3 2.5 1.87 -0.05 0 1.87 -0.05 2.5 1.87 0.3 0 1.87 0.3 2.5 1.82 3.34 0 1.82 3.34 2.5 1.82 3.69 0 1.82 3.69 2.5 1.87 3.34 0 1.87 3.34 2.5 1.87 3.69 0 1.87 3.69 2.5 5.41 -0.05 0 5.41 -0.05 2.5 5.41 3.69 0 5.41 3.69 2.5 5.46 -0.05 0 5.46 -0.05 2.5 5.46 3.69 0 5.46 3.69 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room2/walls" vertex="1.77 3.64 0 1.77 3.64 2.5 1.77 3.69 0 1.77 3.69 2.5 2.618 3.64 0 2.618 3.64 2.5 2.618 3.69 0 2.618 3.69 2.5 3.518 3.64 0 3.518 3.64 2.5 3.518 3.69 0 3.518 3.69 2.5 5.51 3.64 0 5.51 3.64 2.5 5.51 3.69 0 5.51 3.69 2.5 2.568 3.64 2.1 2.568 3.64 2.5 2.568 3.69 2.1 2.568 3.69 2.5 3.568 3.64 2.1 3.568 3.64 2.5 3.568 3.69 2.1 3.568 3.69 2.5 1.77 5.41 0 1.77 5.41 2.5 1.77 5.46 0 1.77 5.46 2.5 5.51 5.41 0 5.51 5.41 2.5 5.51 5.46 0 5.51 5.46 2.5 1.82 3.59 0 1.82 3.59 2.5 1.82 5.51 0 1.82 5.51 2.5 1.87 3.59 0 1.87 3.59 2.5 1.87 5.51 0 1.87 5.51 2.5 5.41 3.59 0 5.41 3.59 2.5 5.41 5.51 0 5.41 5.51 2.5 5.46 3.59 0 5.46 3.59 2.5 5.46 5.51 0 5.46 5.51 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="-0.05 5.46 0 -0.05 5.46 2.5 -0.05 5.51 0 -0.05 5.51 2.5 0.547 5.46 0 0.547 5.46 2.5 0.547 5.51 0 0.547 5.51 2.5 1.447 5.46 0 1.447 5.46 2.5 1.447 5.51 0 1.447 5.51 2.5 1.87 5.46 0 1.87 5.46 2.5 1.87 5.51 0 1.87 5.51 2.5 0.497 5.46 2.1 0.497 5.46 2.5 0.497 5.51 2.1 0.497 5.51 2.5 1.497 5.46 2.1 1.497 5.46 2.5 1.497 5.51 2.1 1.497 5.51 2.5 1.77 5.46 0 1.77 5.46 2.5 1.77 5.51 0 1.77 5.51 2.5 5.51 5.46 0 5.51 5.46 2.5 5.51 5.51 0 5.51 5.51 2.5 -0.05 7.23 0 -0.05 7.23 2.5 -0.05 7.28 0 -0.05 7.28 2.5 5.51 7.23 0 5.51 7.23 2.5 5.51 7.28 0 5.51 7.28 2.5 0 5.41 0 0 5.41 2.5 0 7.33 0 0 7.33 2.5 0.05 5.41 0 0.05 5.41 2.5 0.05 7.33 0 0.05 7.33 2.5 5.41 5.41 0 5.41 5.41 2.5 5.41 7.33 0 5.41 7.33 2.5 5.46 5.41 0 5.46 5.41 2.5 5.46 7.33 0 5.46 7.33 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 1.87 -0.05 0 1.87 -0.05 2.5 1.87 0 0 1.87 0 2.5 1.77 -0.05 0 1.77 -0.05 2.5 1.77 0 0 1.77 0 2.5 5.51 -0.05 0 5.51 -0.05 2.5 5.51 0 0 5.51 0 2.5 -0.05 7.28 0 -0.05 7.28 2.5 -0.05 7.33 0 -0.05 7.33 2.5 5.51 7.28 0 5.51 7.28 2.5 5.51 7.33 0 5.51 7.33 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 5.51 0 -0.05 5.51 2.5 0 -0.05 0 0 -0.05 2.5 0 5.51 0 0 5.51 2.5 -0.05 5.41 0 -0.05 5.41 2.5 -0.05 7.33 0 -0.05 7.33 2.5 0 5.41 0 0 5.41 2.5 0 7.33 0 0 7.33 2.5 5.46 -0.05 0 5.46 -0.05 2.5 5.46 3.69 0 5.46 3.69 2.5 5.51 -0.05 0 5.51 -0.05 2.5 5.51 3.69 0 5.51 3.69 2.5 5.46 3.59 0 5.46 3.59 2.5 5.46 5.51 0 5.46 5.51 2.5 5.51 3.59 0 5.51 3.59 2.5 5.51 5.51 0 5.51 5.51 2.5 5.46 5.41 0 5.46 5.41 2.5 5.46 7.33 0 5.46 7.33 2.5 5.51 5.41 0 5.51 5.41 2.5 5.51 7.33 0 5.51 7.33 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/oven/0/visual0" content_type="model/obj" file="meshes/oven_0_visual0.obj"/>
    <mesh name="obj/oven/0/visual1" content_type="model/obj" file="meshes/oven_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/1/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/1/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="obj/tv/1/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/1/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/1/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="3.73 4.64 0.1" pos="2.73 3.64 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="2.78 3.69 0.025" pos="2.73 3.64 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="0.96 0.05 1.25" pos="0.91 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.87 0.05 1.25" pos="3.64 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="0.424 0.05 1.25" pos="2.194 3.64 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="0.996 0.05 1.25" pos="4.514 3.64 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.2985 0.05 1.25" pos="0.2485 5.46 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.2115 0.05 1.25" pos="1.6585 5.46 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="1.87 0.05 1.25" pos="3.64 5.46 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="2.78 0.05 1.25" pos="2.73 7.28 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.05 2.78 1.25" pos="0 2.73 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.05 0.96 1.25" pos="0 6.37 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.05 0.175 1.25" pos="1.82 0.125 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.05 0.175 1.25" pos="1.82 3.515 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 0.96 1.25" pos="1.82 4.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 1.87 1.25" pos="5.46 1.82 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 0.96 1.25" pos="5.46 4.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 0.96 1.25" pos="5.46 6.37 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="0.91 2.73 0.005" pos="0.91 2.73 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.779 0.764 0.652 1"/>
    <geom name="struct/room0/walls" pos="-3.10862e-15 -1.02141e-14 -5.10703e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.95 0.93 0.88 1" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.82 1.82 0.005" pos="3.64 1.82 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.608 0.516 0.327 1"/>
    <geom name="struct/room1/walls" pos="-1.77636e-14 -7.77156e-15 -5.55112e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.88 0.85 0.93 1" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.82 0.91 0.005" pos="3.64 4.55 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.792 0.88 0.901 1"/>
    <geom name="struct/room2/walls" pos="-2.22045e-14 -2.84217e-14 -7.77156e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.9 0.84 0.84 1" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="2.73 0.91 0.005" pos="2.73 6.37 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.718 0.536 0.448 1"/>
    <geom name="struct/room3/walls" pos="-1.9984e-14 -4.52971e-14 -8.88178e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.82 0.88 0.92 1" mesh="struct/room3/walls"/>
    <geom name="struct/exterior/walls" pos="-1.68754e-14 -2.26485e-14 -7.54952e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="2.73 3.64 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="2.73 3.64 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="0.4015 1.3112 0">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.881 0.897 0.879 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.214 0.234 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.38 2.2827 0">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.794 0.624 0.433 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.813 0.803 0.764 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.821 0.834 0.861 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.391 3.1775 0">
      <body name="obj/oven/0/root">
        <geom name="obj/oven/0/visual0" pos="-3.98986e-17 8.47033e-21 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.728 0.744 0.761 1" mesh="obj/oven/0/visual0"/>
        <geom name="obj/oven/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.062 0.06 0.072 1" mesh="obj/oven/0/visual1"/>
        <geom name="obj/oven/0/col0" size="0.31 0.2962 0.4583" pos="-0.011 0 0.4583" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.38 3.8818 0">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.9625 2.2725 0" quat="0 0 0 1">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="3.05311e-16 0 -2.16493e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.301 0.425 0.32 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="-1.94289e-16 0 -3.21965e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.468 0.486 0.524 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="4.26205e-18 0 -4.02456e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.062 0.063 0.073 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.4275 0.7364 0.265" pos="0 0 0.265" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.09 0.5764 0.1447" pos="-0.3375 0 0.6747" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.4275 0.08 0.055" pos="0 -0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.4275 0.08 0.055" pos="0 0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.6462 0.2863 0" quat="0.707107 0 0 0.707107">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.328 0.223 0.143 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.06 0.06 0.071 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.099 0.109 0.15 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.2579 0.2238 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.7479 5.0862 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.963 0.949 0.937 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.818 0.807 0.791 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.855 0.866 0.879 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.9008 5.08 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/sink/1/root">
        <geom name="obj/sink/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/1/visual0"/>
        <geom name="obj/sink/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/1/visual1"/>
        <geom name="obj/sink/1/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/1/visual2"/>
        <geom name="obj/sink/1/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/1/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.4097 6.6412 0" quat="0 0 0 1">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.876 0.854 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.707 0.644 0.547 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.3868 7.01 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/tv/1/root">
        <geom name="obj/tv/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.224 0.225 0.243 1" mesh="obj/tv/1/visual0"/>
        <geom name="obj/tv/1/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/tv/1/visual1"/>
        <geom name="obj/tv/1/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.101 0.111 0.151 1" mesh="obj/tv/1/visual2"/>
        <geom name="obj/tv/1/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/1/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/1/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2538 7.0262 0" quat="0 0 0 1">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.5032 2.2447 0.8879" quat="0.991379 0 0 0.131022">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.916 0.925 0.908 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.25 0.142 0.07 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.25 2.3964 0.8879" quat="0.999868 0 0 0.0162493">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.151 0.406 0.199 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.955 0.921 0.84 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.815 0.81 0.836 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
