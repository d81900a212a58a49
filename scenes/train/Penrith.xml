<mujoco model="Penrith">
  <compiler angle="radian" meshdir="../../assets/furniture"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/bed/0/main"/>
    <default class="obj/bed/1/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/couch/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/clock/0/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/bottle/0/main"/>
  </default>

  <asset>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 2.13 0 0 2.13 0 2.5 2.13 0.05 0 2.13 0.05 2.5 -0.05 4.11 0 -0.05 4.11 2.5 -0.05 4.16 0 -0.05 4.16 2.5 0.717 4.11 0 0.717 4.11 2.5 0.717 4.16 0 0.717 4.16 2.5 1.617 4.11 0 1.617 4.11 2.5 1.617 4.16 0 1.617 4.16 2.5 2.13 4.11 0 2.13 4.11 2.5 2.13 4.16 0 2.13 4.16 2.5 0.667 4.11 2.1 0.667 4.11 2.5 0.667 4.16 2.1 0.667 4.16 2.5 1.667 4.11 2.1 1.667 4.11 2.5 1.667 4.16 2.1 1.667 4.16 2.5 0 -0.05 0 0 -0.05 2.5 0 4.21 0 0 4.21 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 4.21 0 0.05 4.21 2.5 2.03 -0.05 0 2.03 -0.05 2.5 2.03 4.21 0 2.03 4.21 2.5 2.08 -0.05 0 2.08 -0.05 2.5 2.08 4.21 0 2.08 4.21 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room1/walls" vertex="2.03 0 0 2.03 0 2.5 2.03 0.05 0 2.03 0.05 2.5 4.21 0 0 4.21 0 2.5 4.21 0.05 0 4.21 0.05 2.5 2.03 4.11 0 2.03 4.11 2.5 2.03 4.16 0 2.03 4.16 2.5 2.812 4.11 0 2.812 4.11 2.5 2.812 4.16 0 2.812 4.16 2.5 3.712 4.11 0 3.712 4.11 2.5 3.712 4.16 0 3.712 4.16 2.5 4.21 4.11 0 4.21 4.11 2.5 4.21 4.16 0 4.21 4.16 2.5 2.762 4.11 2.1 2.762 4.11 2.5 2.762 4.16 2.1 2.762 4.16 2.5 3.762 4.11 2.1 3.762 4.11 2.5 3.762 4.16 2.1 3.762 4.16 2.5 2.08 -0.05 0 2.08 -0.05 2.5 2.08 4.21 0 2.08 4.21 2.5 2.13 -0.05 0 2.13 -0.05 2.5 2.13 4.21 0 2.13 4.21 2.5 4.11 -0.05 0 4.11 -0.05 2.5 4.11 4.21 0 4.11 4.21 2.5 4.16 -0.05 0 4.16 -0.05 2.5 4.16 4.21 0 4.16 4.21 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="4.11 0 0 4.11 0 2.5 4.11 0.05 0 4.11 0.05 2.5 6.29 0 0 6.29 0 2.5 6.29 0.05 0 6.29 0.05 2.5 4.11 4.11 0 4.11 4.11 2.5 4.11 4.16 0 4.11 4.16 2.5 4.779 4.11 0 4.779 4.11 2.5 4.779 4.16 0 4.779 4.16 2.5 5.679 4.11 0 5.679 4.11 2.5 5.679 4.16 0 5.679 4.16 2.5 6.29 4.11 0 6.29 4.11 2.5 6.29 4.16 0 6.29 4.16 2.5 4.729 4.11 2.1 4.729 4.11 2.5 4.729 4.16 2.1 4.729 4.16 2.5 5.729 4.11 2.1 5.729 4.11 2.5 5.729 4.16 2.1 5.729 4.16 2.5 4.16 -0.05 0 4.16 -0.05 2.5 4.16 4.21 0 4.16 4.21 2.5 4.21 -0.05 0 4.21 -0.05 2.5 4.21 4.21 0 4.21 4.21 2.5 6.19 -0.05 0 6.19 -0.05 2.5 6.19 4.21 0 6.19 4.21 2.5 6.24 -0.05 0 6.24 -0.05 2.5 6.24 4.21 0 6.24 4.21 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="-0.05 4.16 0 -0.05 4.16 2.5 -0.05 4.21 0 -0.05 4.21 2.5 0.717 4.16 0 0.717 4.16 2.5 0.717 4.21 0 0.717 4.21 2.5 1.617 4.16 0 1.617 4.16 2.5 1.617 4.21 0 1.617 4.21 2.5 2.13 4.16 0 2.13 4.16 2.5 2.13 4.21 0 2.13 4.21 2.5 0.667 4.16 2.1 0.667 4.16 2.5 0.667 4.21 2.1 0.667 4.21 2.5 1.667 4.16 2.1 1.667 4.16 2.5 1.667 4.21 2.1 1.667 4.21 2.5 2.03 4.16 0 2.03 4.16 2.5 2.03 4.21 0 2.03 4.21 2.5 2.812 4.16 0 2.812 4.16 2.5 2.812 4.21 0 2.812 4.21 2.5 3.712 4.16 0 3.712 4.16 2.5 3.712 4.21 0 3.712 4.21 2.5 4.21 4.16 0 4.21 4.16 2.5 4.21 4.21 0 4.21 4.21 2.5 2.762 4.16 2.1 2.762 4.16 2.5 2.762 4.21 2.1 2.762 4.21 2.5 3.762 4.16 2.1 3.762 4.16 2.5 3.762 4.21 2.1 3.762 4.21 2.5 -0.05 8.27 0 -0.05 8.27 2.5 -0.05 8.32 0 -0.05 8.32 2.5 4.21 8.27 0 4.21 8.27 2.5 4.21 8.32 0 4.21 8.32 2.5 0 4.11 0 0 4.11 2.5 0 8.37 0 0 8.37 2.5 0.05 4.11 0 0.05 4.11 2.5 0.05 8.37 0 0.05 8.37 2.5 4.11 4.11 0 4.11 4.11 2.5 4.11 4.46 0 4.11 4.46 2.5 4.16 4.11 0 4.16 4.11 2.5 4.16 4.46 0 4.16 4.46 2.5 4.11 8.02 0 4.11 8.02 2.5 4.11 8.37 0 4.11 8.37 2.5 4.16 8.02 0 4.16 8.02 2.5 4.16 8.37 0 4.16 8.37 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78"/>
    <mesh name="struct/room4/walls" vertex="4.11 4.16 0 4.11 4.16 2.5 4.11 4.21 0 4.11 4.21 2.5 4.779 4.16 0 4.779 4.16 2.5 4.779 4.21 0 4.779 4.21 2.5 5.679 4.16 0 5.679 4.16 2.5 5.679 4.21 0 5.679 4.21 2.5 6.29 4.16 0 6.29 4.16 2.5 6.29 4.21 0 6.29 4.21 2.5 4.729 4.16 2.1 4.729 4.16 2.5 4.729 4.21 2.1 4.729 4.21 2.5 5.729 4.16 2.1 5.729 4.16 2.5 5.729 4.21 2.1 5.729 4.21 2.5 4.11 8.27 0 4.11 8.27 2.5 4.11 8.32 0 4.11 8.32 2.5 6.29 8.27 0 6.29 8.27 2.5 6.29 8.32 0 6.29 8.32 2.5 4.16 4.11 0 4.16 4.11 2.5 4.16 4.46 0 4.16 4.46 2.5 4.21 4.11 0 4.21 4.11 2.5 4.21 4.46 0 4.21 4.46 2.5 4.16 8.02 0 4.16 8.02 2.5 4.16 8.37 0 4.16 8.37 2.5 4.21 8.02 0 4.21 8.02 2.5 4.21 8.37 0 4.21 8.37 2.5 6.19 4.11 0 6.19 4.11 2.5 6.19 8.37 0 6.19 8.37 2.5 6.24 4.11 0 6.24 4.11 2.5 6.24 8.37 0 6.24 8.37 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 2.13 -0.05 0 2.13 -0.05 2.5 2.13 0 0 2.13 0 2.5 2.03 -0.05 0 2.03 -0.05 2.5 2.03 0 0 2.03 0 2.5 4.21 -0.05 0 4.21 -0.05 2.5 4.21 0 0 4.21 0 2.5 4.11 -0.05 0 4.11 -0.05 2.5 4.11 0 0 4.11 0 2.5 6.29 -0.05 0 6.29 -0.05 2.5 6.29 0 0 6.29 0 2.5 -0.05 8.32 0 -0.05 8.32 2.5 -0.05 8.37 0 -0.05 8.37 2.5 4.21 8.32 0 4.21 8.32 2.5 4.21 8.37 0 4.21 8.37 2.5 4.11 8.32 0 4.11 8.32 2.5 4.11 8.37 0 4.11 8.37 2.5 6.29 8.32 0 6.29 8.32 2.5 6.29 8.37 0 6.29 8.37 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 4.21 0 -0.05 4.21 2.5 0 -0.05 0 0 -0.05 2.5 0 4.21 0 0 4.21 2.5 -0.05 4.11 0 -0.05 4.11 2.5 -0.05 8.37 0 -0.05 8.37 2.5 0 4.11 0 0 4.11 2.5 0 8.37 0 0 8.37 2.5 6.24 -0.05 0 6.24 -0.05 2.5 6.24 4.21 0 6.24 4.21 2.5 6.29 -0.05 0 6.29 -0.05 2.5 6.29 4.21 0 6.29 4.21 2.5 6.24 4.11 0 6.24 4.11 2.5 6.24 8.37 0 6.24 8.37 2.5 6.29 4.11 0 6.29 4.11 2.5 6.29 8.37 0 6.29 8.37 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/clock/0/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/0/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="4.12 5.16 0.1" pos="3.12 4.16 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="3.17 4.21 0.025" pos="3.12 4.16 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.09 0.05 1.25" pos="1.04 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.09 0.05 1.25" pos="3.12 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="1.09 0.05 1.25" pos="5.2 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="0.3835 0.05 1.25" pos="0.3335 4.16 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.2565 0.05 1.25" pos="1.8735 4.16 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.391 0.05 1.25" pos="2.421 4.16 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.249 0.05 1.25" pos="3.961 4.16 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.3345 0.05 1.25" pos="4.4445 4.16 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.3055 0.05 1.25" pos="5.9845 4.16 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="2.13 0.05 1.25" pos="2.08 8.32 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="1.09 0.05 1.25" pos="5.2 8.32 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.05 2.13 1.25" pos="0 2.08 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 2.13 1.25" pos="0 6.24 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 2.13 1.25" pos="2.08 2.08 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 2.13 1.25" pos="4.16 2.08 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 0.175 1.25" pos="4.16 4.285 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 0.175 1.25" pos="4.16 8.195 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 2.13 1.25" pos="6.24 2.08 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 2.13 1.25" pos="6.24 6.24 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="1.04 2.08 0.005" pos="1.04 2.08 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.727 0.573 0.376 1"/>
    <geom name="struct/room0/walls" pos="-5.10703e-15 -9.54792e-15 -6.21725e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.88 0.85 0.93 1" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.04 2.08 0.005" pos="3.12 2.08 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.718 0.533 0.431 1"/>
    <geom name="struct/room1/walls" pos="-1.5099e-14 -9.54792e-15 -6.21725e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.82 0.88 0.92 1" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.04 2.08 0.005" pos="5.2 2.08 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.81 0.855 0.926 1"/>
    <geom name="struct/room2/walls" pos="-3.4639e-14 -1.31006e-14 -8.43769e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.9 0.82 1" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="2.08 2.08 0.005" pos="2.08 6.24 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.59 0.505 0.376 1"/>
    <geom name="struct/room3/walls" pos="-1.02141e-14 -3.9968e-14 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.88 0.78 1" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="1.04 2.08 0.005" pos="5.2 6.24 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.779 0.707 0.686 1"/>
    <geom name="struct/room4/walls" pos="-3.81917e-14 -4.52971e-14 -9.10383e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.9 0.84 0.84 1" mesh="struct/room4/walls"/>
    <geom name="struct/exterior/walls" pos="-1.64313e-14 -2.22045e-14 -6.43929e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="3.12 4.16 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="3.12 4.16 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="1.04 1.0503 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.876 0.854 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.707 0.644 0.547 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.12 1.082 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.563 0.374 0.223 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.921 0.896 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.433 0.448 0.481 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.8662 1.0275 0" quat="0 0 0 1">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.963 0.949 0.937 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.818 0.807 0.791 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.855 0.866 0.879 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.86 2.4114 0" quat="0 0 0 1">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.1127 7.8225 0" quat="0.707107 0 0 -0.707107">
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
    <frame pos="0.27 5.2303 0">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.224 0.225 0.243 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.101 0.111 0.151 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.725 7.8709 0" quat="0.707107 0 0 -0.707107">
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
    <frame pos="0.2976 6.6585 0">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.726 0.402 0.253 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.227 0.462 0.187 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.3235 4.3838 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.8385 6.2895 0" quat="0 0 0 1">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.881 0.897 0.879 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.214 0.234 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.86 7.261 0" quat="0 0 0 1">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.794 0.624 0.433 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.813 0.803 0.764 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.821 0.834 0.861 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.8246 6.9098 0.8879" quat="0.959521 0 0 0.281637">
      <body name="obj/clock/0/root">
        <geom name="obj/clock/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.67 0.142 0.115 1" mesh="obj/clock/0/visual0"/>
        <geom name="obj/clock/0/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.951 0.945 0.905 1" mesh="obj/clock/0/visual1"/>
        <geom name="obj/clock/0/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.063 0.063 0.074 1" mesh="obj/clock/0/visual2"/>
        <geom name="obj/clock/0/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.0214 7.013 0.8879" quat="0.995458 0 0 -0.0952056">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.916 0.925 0.908 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.25 0.142 0.07 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.7796 7.4114 0.8879" quat="0.161585 0 0 0.986859">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.869 0.844 0.766 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.0452 6.802 0.8879" quat="0.568882 0 0 0.822419">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.151 0.406 0.199 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.955 0.921 0.84 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.815 0.81 0.836 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
