<mujoco model="Carrow">
  <compiler angle="radian" meshdir="../../assets/furniture"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="obj/bed/1/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/couch/0/main"/>
    <default class="obj/tv/0/main"/>
  </default>

  <asset>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 3.97 0 0 3.97 0 2.5 3.97 0.05 0 3.97 0.05 2.5 -0.05 1.91 0 -0.05 1.91 2.5 -0.05 1.96 0 -0.05 1.96 2.5 3.97 1.91 0 3.97 1.91 2.5 3.97 1.96 0 3.97 1.96 2.5 0 -0.05 0 0 -0.05 2.5 0 2.01 0 0 2.01 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 2.01 0 0.05 2.01 2.5 3.87 -0.05 0 3.87 -0.05 2.5 3.87 0.517 0 3.87 0.517 2.5 3.92 -0.05 0 3.92 -0.05 2.5 3.92 0.517 0 3.92 0.517 2.5 3.87 1.417 0 3.87 1.417 2.5 3.87 2.01 0 3.87 2.01 2.5 3.92 1.417 0 3.92 1.417 2.5 3.92 2.01 0 3.92 2.01 2.5 3.87 0.467 2.1 3.87 0.467 2.5 3.87 1.467 2.1 3.87 1.467 2.5 3.92 0.467 2.1 3.92 0.467 2.5 3.92 1.467 2.1 3.92 1.467 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room1/walls" vertex="-0.05 1.96 0 -0.05 1.96 2.5 -0.05 2.01 0 -0.05 2.01 2.5 3.97 1.96 0 3.97 1.96 2.5 3.97 2.01 0 3.97 2.01 2.5 -0.05 3.87 0 -0.05 3.87 2.5 -0.05 3.92 0 -0.05 3.92 2.5 3.97 3.87 0 3.97 3.87 2.5 3.97 3.92 0 3.97 3.92 2.5 0 1.91 0 0 1.91 2.5 0 3.97 0 0 3.97 2.5 0.05 1.91 0 0.05 1.91 2.5 0.05 3.97 0 0.05 3.97 2.5 3.87 1.91 0 3.87 1.91 2.5 3.87 2.617 0 3.87 2.617 2.5 3.92 1.91 0 3.92 1.91 2.5 3.92 2.617 0 3.92 2.617 2.5 3.87 3.517 0 3.87 3.517 2.5 3.87 3.97 0 3.87 3.97 2.5 3.92 3.517 0 3.92 3.517 2.5 3.92 3.97 0 3.92 3.97 2.5 3.87 2.567 2.1 3.87 2.567 2.5 3.87 3.567 2.1 3.87 3.567 2.5 3.92 2.567 2.1 3.92 2.567 2.5 3.92 3.567 2.1 3.92 3.567 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="-0.05 3.92 0 -0.05 3.92 2.5 -0.05 3.97 0 -0.05 3.97 2.5 3.97 3.92 0 3.97 3.92 2.5 3.97 3.97 0 3.97 3.97 2.5 -0.05 5.83 0 -0.05 5.83 2.5 -0.05 5.88 0 -0.05 5.88 2.5 3.97 5.83 0 3.97 5.83 2.5 3.97 5.88 0 3.97 5.88 2.5 0 3.87 0 0 3.87 2.5 0 5.93 0 0 5.93 2.5 0.05 3.87 0 0.05 3.87 2.5 0.05 5.93 0 0.05 5.93 2.5 3.87 3.87 0 3.87 3.87 2.5 3.87 4.466 0 3.87 4.466 2.5 3.92 3.87 0 3.92 3.87 2.5 3.92 4.466 0 3.92 4.466 2.5 3.87 5.366 0 3.87 5.366 2.5 3.87 5.93 0 3.87 5.93 2.5 3.92 5.366 0 3.92 5.366 2.5 3.92 5.93 0 3.92 5.93 2.5 3.87 4.416 2.1 3.87 4.416 2.5 3.87 5.416 2.1 3.87 5.416 2.5 3.92 4.416 2.1 3.92 4.416 2.5 3.92 5.416 2.1 3.92 5.416 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="3.87 0 0 3.87 0 2.5 3.87 0.05 0 3.87 0.05 2.5 7.89 0 0 7.89 0 2.5 7.89 0.05 0 7.89 0.05 2.5 3.87 1.91 0 3.87 1.91 2.5 3.87 1.96 0 3.87 1.96 2.5 4.22 1.91 0 4.22 1.91 2.5 4.22 1.96 0 4.22 1.96 2.5 7.54 1.91 0 7.54 1.91 2.5 7.54 1.96 0 7.54 1.96 2.5 7.89 1.91 0 7.89 1.91 2.5 7.89 1.96 0 7.89 1.96 2.5 3.92 -0.05 0 3.92 -0.05 2.5 3.92 0.517 0 3.92 0.517 2.5 3.97 -0.05 0 3.97 -0.05 2.5 3.97 0.517 0 3.97 0.517 2.5 3.92 1.417 0 3.92 1.417 2.5 3.92 2.01 0 3.92 2.01 2.5 3.97 1.417 0 3.97 1.417 2.5 3.97 2.01 0 3.97 2.01 2.5 3.92 0.467 2.1 3.92 0.467 2.5 3.92 1.467 2.1 3.92 1.467 2.5 3.97 0.467 2.1 3.97 0.467 2.5 3.97 1.467 2.1 3.97 1.467 2.5 7.79 -0.05 0 7.79 -0.05 2.5 7.79 2.01 0 7.79 2.01 2.5 7.84 -0.05 0 7.84 -0.05 2.5 7.84 2.01 0 7.84 2.01 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room4/walls" vertex="3.87 1.96 0 3.87 1.96 2.5 3.87 2.01 0 3.87 2.01 2.5 4.22 1.96 0 4.22 1.96 2.5 4.22 2.01 0 4.22 2.01 2.5 7.54 1.96 0 7.54 1.96 2.5 7.54 2.01 0 7.54 2.01 2.5 7.89 1.96 0 7.89 1.96 2.5 7.89 2.01 0 7.89 2.01 2.5 3.87 5.83 0 3.87 5.83 2.5 3.87 5.88 0 3.87 5.88 2.5 7.89 5.83 0 7.89 5.83 2.5 7.89 5.88 0 7.89 5.88 2.5 3.92 1.91 0 3.92 1.91 2.5 3.92 2.617 0 3.92 2.617 2.5 3.97 1.91 0 3.97 1.91 2.5 3.97 2.617 0 3.97 2.617 2.5 3.92 3.517 0 3.92 3.517 2.5 3.92 3.97 0 3.92 3.97 2.5 3.97 3.517 0 3.97 3.517 2.5 3.97 3.97 0 3.97 3.97 2.5 3.92 2.567 2.1 3.92 2.567 2.5 3.92 3.567 2.1 3.92 3.567 2.5 3.97 2.567 2.1 3.97 2.567 2.5 3.97 3.567 2.1 3.97 3.567 2.5 3.92 3.87 0 3.92 3.87 2.5 3.92 4.466 0 3.92 4.466 2.5 3.97 3.87 0 3.97 3.87 2.5 3.97 4.466 0 3.97 4.466 2.5 3.92 5.366 0 3.92 5.366 2.5 3.92 5.93 0 3.92 5.93 2.5 3.97 5.366 0 3.97 5.366 2.5 3.97 5.93 0 3.97 5.93 2.5 3.92 4.416 2.1 3.92 4.416 2.5 3.92 5.416 2.1 3.92 5.416 2.5 3.97 4.416 2.1 3.97 4.416 2.5 3.97 5.416 2.1 3.97 5.416 2.5 7.79 1.91 0 7.79 1.91 2.5 7.79 5.93 0 7.79 5.93 2.5 7.84 1.91 0 7.84 1.91 2.5 7.84 5.93 0 7.84 5.93 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 3.97 -0.05 0 3.97 -0.05 2.5 3.97 0 0 3.97 0 2.5 3.87 -0.05 0 3.87 -0.05 2.5 3.87 0 0 3.87 0 2.5 7.89 -0.05 0 7.89 -0.05 2.5 7.89 0 0 7.89 0 2.5 -0.05 5.88 0 -0.05 5.88 2.5 -0.05 5.93 0 -0.05 5.93 2.5 3.97 5.88 0 3.97 5.88 2.5 3.97 5.93 0 3.97 5.93 2.5 3.87 5.88 0 3.87 5.88 2.5 3.87 5.93 0 3.87 5.93 2.5 7.89 5.88 0 7.89 5.88 2.5 7.89 5.93 0 7.89 5.93 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 2.01 0 -0.05 2.01 2.5 0 -0.05 0 0 -0.05 2.5 0 2.01 0 0 2.01 2.5 -0.05 1.91 0 -0.05 1.91 2.5 -0.05 3.97 0 -0.05 3.97 2.5 0 1.91 0 0 1.91 2.5 0 3.97 0 0 3.97 2.5 -0.05 3.87 0 -0.05 3.87 2.5 -0.05 5.93 0 -0.05 5.93 2.5 0 3.87 0 0 3.87 2.5 0 5.93 0 0 5.93 2.5 7.84 -0.05 0 7.84 -0.05 2.5 7.84 2.01 0 7.84 2.01 2.5 7.89 -0.05 0 7.89 -0.05 2.5 7.89 2.01 0 7.89 2.01 2.5 7.84 1.91 0 7.84 1.91 2.5 7.84 5.93 0 7.84 5.93 2.5 7.89 1.91 0 7.89 1.91 2.5 7.89 5.93 0 7.89 5.93 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="4.92 3.94 0.1" pos="3.92 2.94 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="3.97 2.99 0.025" pos="3.92 2.94 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="2.01 0.05 1.25" pos="1.96 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="2.01 0.05 1.25" pos="5.88 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="2.01 0.05 1.25" pos="1.96 1.96 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="0.175 0.05 1.25" pos="4.045 1.96 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.175 0.05 1.25" pos="7.715 1.96 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="2.01 0.05 1.25" pos="1.96 3.92 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="2.01 0.05 1.25" pos="1.96 5.88 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="2.01 0.05 1.25" pos="5.88 5.88 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.05 1.03 1.25" pos="0 0.98 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.05 1.03 1.25" pos="0 2.94 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.05 1.03 1.25" pos="0 4.9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.05 0.2835 1.25" pos="3.92 0.2335 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 0.2965 1.25" pos="3.92 1.7135 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 0.3535 1.25" pos="3.92 2.2635 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 0.2265 1.25" pos="3.92 3.7435 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 0.298 1.25" pos="3.92 4.168 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 0.282 1.25" pos="3.92 5.648 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 1.03 1.25" pos="7.84 0.98 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 2.01 1.25" pos="7.84 3.92 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="1.96 0.98 0.005" pos="1.96 0.98 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.762 0.85 0.859 1"/>
    <geom name="struct/room0/walls" pos="-1.46549e-14 -7.88258e-15 -1.02141e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.85 0.91 0.84 1" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.96 0.98 0.005" pos="1.96 2.94 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.735 0.533 0.376 1"/>
    <geom name="struct/room1/walls" pos="-1.46549e-14 -2.35367e-14 -1.02141e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.95 0.93 0.88 1" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.96 0.98 0.005" pos="1.96 4.9 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.671 0.608 0.381 1"/>
    <geom name="struct/room2/walls" pos="-1.31006e-14 -3.4639e-14 -9.10383e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.9 0.82 1" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="1.96 0.98 0.005" pos="5.88 0.98 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.789 0.71 0.668 1"/>
    <geom name="struct/room3/walls" pos="-4.26326e-14 -5.66214e-15 -9.10383e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.9 0.84 0.84 1" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="1.96 1.96 0.005" pos="5.88 3.92 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.605 0.505 0.318 1"/>
    <geom name="struct/room4/walls" pos="-5.32907e-14 -3.81917e-14 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.88 0.78 1" mesh="struct/room4/walls"/>
    <geom name="struct/exterior/walls" pos="-3.4639e-14 -2.62013e-14 -1.06581e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="3.92 2.94 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="3.92 2.94 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="1.5355 0.3738 0" quat="0.707107 0 0 0.707107">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.963 0.949 0.937 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.818 0.807 0.791 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.855 0.866 0.879 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.4821 0.38 0" quat="0.707107 0 0 0.707107">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.082 2.8899 0">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.563 0.374 0.223 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.921 0.896 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.433 0.448 0.481 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.0503 4.9375 0">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.876 0.854 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.707 0.644 0.547 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.9437 0.4015 0" quat="0.707107 0 0 0.707107">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.881 0.897 0.879 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.214 0.234 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.6938 0.2977 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.726 0.402 0.253 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.227 0.462 0.187 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.4257 5.353 0" quat="0.707107 0 0 -0.707107">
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
    <frame pos="7.57 3.7823 0" quat="0 0 0 1">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.224 0.225 0.243 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.101 0.111 0.151 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
