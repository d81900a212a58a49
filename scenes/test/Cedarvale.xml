<mujoco model="Cedarvale">
  <compiler angle="radian" meshdir="../../assets/furniture"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/bed/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/couch/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/couch/1/main"/>
    <default class="obj/dining_table/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="obj/potted_plant/3/main"/>
    <default class="obj/clock/0/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/book/1/main"/>
  </default>

  <asset>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 6.2 0 0 6.2 0 2.5 6.2 0.05 0 6.2 0.05 2.5 -0.05 2 0 -0.05 2 2.5 -0.05 2.05 0 -0.05 2.05 2.5 2.1 2 0 2.1 2 2.5 2.1 2.05 0 2.1 2.05 2.5 2 2 0 2 2 2.5 2 2.05 0 2 2.05 2.5 3.371 2 0 3.371 2 2.5 3.371 2.05 0 3.371 2.05 2.5 4.271 2 0 4.271 2 2.5 4.271 2.05 0 4.271 2.05 2.5 6.2 2 0 6.2 2 2.5 6.2 2.05 0 6.2 2.05 2.5 3.321 2 2.1 3.321 2 2.5 3.321 2.05 2.1 3.321 2.05 2.5 4.321 2 2.1 4.321 2 2.5 4.321 2.05 2.1 4.321 2.05 2.5 0 -0.05 0 0 -0.05 2.5 0 2.1 0 0 2.1 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 2.1 0 0.05 2.1 2.5 6.1 -0.05 0 6.1 -0.05 2.5 6.1 2.1 0 6.1 2.1 2.5 6.15 -0.05 0 6.15 -0.05 2.5 6.15 2.1 0 6.15 2.1 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room1/walls" vertex="-0.05 2.05 0 -0.05 2.05 2.5 -0.05 2.1 0 -0.05 2.1 2.5 2.1 2.05 0 2.1 2.05 2.5 2.1 2.1 0 2.1 2.1 2.5 -0.05 8.15 0 -0.05 8.15 2.5 -0.05 8.2 0 -0.05 8.2 2.5 0.587 8.15 0 0.587 8.15 2.5 0.587 8.2 0 0.587 8.2 2.5 1.487 8.15 0 1.487 8.15 2.5 1.487 8.2 0 1.487 8.2 2.5 2.1 8.15 0 2.1 8.15 2.5 2.1 8.2 0 2.1 8.2 2.5 0.537 8.15 2.1 0.537 8.15 2.5 0.537 8.2 2.1 0.537 8.2 2.5 1.537 8.15 2.1 1.537 8.15 2.5 1.537 8.2 2.1 1.537 8.2 2.5 0 2 0 0 2 2.5 0 8.25 0 0 8.25 2.5 0.05 2 0 0.05 2 2.5 0.05 8.25 0 0.05 8.25 2.5 2 2 0 2 2 2.5 2 2.35 0 2 2.35 2.5 2.05 2 0 2.05 2 2.5 2.05 2.35 0 2.05 2.35 2.5 2 5.85 0 2 5.85 2.5 2 6.2 0 2 6.2 2.5 2.05 5.85 0 2.05 5.85 2.5 2.05 6.2 0 2.05 6.2 2.5 2 6.1 0 2 6.1 2.5 2 8.25 0 2 8.25 2.5 2.05 6.1 0 2.05 6.1 2.5 2.05 8.25 0 2.05 8.25 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room2/walls" vertex="2 2.05 0 2 2.05 2.5 2 2.1 0 2 2.1 2.5 3.371 2.05 0 3.371 2.05 2.5 3.371 2.1 0 3.371 2.1 2.5 4.271 2.05 0 4.271 2.05 2.5 4.271 2.1 0 4.271 2.1 2.5 6.2 2.05 0 6.2 2.05 2.5 6.2 2.1 0 6.2 2.1 2.5 3.321 2.05 2.1 3.321 2.05 2.5 3.321 2.1 2.1 3.321 2.1 2.5 4.321 2.05 2.1 4.321 2.05 2.5 4.321 2.1 2.1 4.321 2.1 2.5 2 6.1 0 2 6.1 2.5 2 6.15 0 2 6.15 2.5 6.2 6.1 0 6.2 6.1 2.5 6.2 6.15 0 6.2 6.15 2.5 2.05 2 0 2.05 2 2.5 2.05 2.35 0 2.05 2.35 2.5 2.1 2 0 2.1 2 2.5 2.1 2.35 0 2.1 2.35 2.5 2.05 5.85 0 2.05 5.85 2.5 2.05 6.2 0 2.05 6.2 2.5 2.1 5.85 0 2.1 5.85 2.5 2.1 6.2 0 2.1 6.2 2.5 6.1 2 0 6.1 2 2.5 6.1 6.2 0 6.1 6.2 2.5 6.15 2 0 6.15 2 2.5 6.15 6.2 0 6.15 6.2 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room3/walls" vertex="2 6.15 0 2 6.15 2.5 2 6.2 0 2 6.2 2.5 6.2 6.15 0 6.2 6.15 2.5 6.2 6.2 0 6.2 6.2 2.5 2 8.15 0 2 8.15 2.5 2 8.2 0 2 8.2 2.5 3.897 8.15 0 3.897 8.15 2.5 3.897 8.2 0 3.897 8.2 2.5 4.797 8.15 0 4.797 8.15 2.5 4.797 8.2 0 4.797 8.2 2.5 6.2 8.15 0 6.2 8.15 2.5 6.2 8.2 0 6.2 8.2 2.5 3.847 8.15 2.1 3.847 8.15 2.5 3.847 8.2 2.1 3.847 8.2 2.5 4.847 8.15 2.1 4.847 8.15 2.5 4.847 8.2 2.1 4.847 8.2 2.5 2.05 6.1 0 2.05 6.1 2.5 2.05 8.25 0 2.05 8.25 2.5 2.1 6.1 0 2.1 6.1 2.5 2.1 8.25 0 2.1 8.25 2.5 6.1 6.1 0 6.1 6.1 2.5 6.1 8.25 0 6.1 8.25 2.5 6.15 6.1 0 6.15 6.1 2.5 6.15 8.25 0 6.15 8.25 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room4/walls" vertex="-0.05 8.2 0 -0.05 8.2 2.5 -0.05 8.25 0 -0.05 8.25 2.5 0.587 8.2 0 0.587 8.2 2.5 0.587 8.25 0 0.587 8.25 2.5 1.487 8.2 0 1.487 8.2 2.5 1.487 8.25 0 1.487 8.25 2.5 2.1 8.2 0 2.1 8.2 2.5 2.1 8.25 0 2.1 8.25 2.5 0.537 8.2 2.1 0.537 8.2 2.5 0.537 8.25 2.1 0.537 8.25 2.5 1.537 8.2 2.1 1.537 8.2 2.5 1.537 8.25 2.1 1.537 8.25 2.5 2 8.2 0 2 8.2 2.5 2 8.25 0 2 8.25 2.5 3.897 8.2 0 3.897 8.2 2.5 3.897 8.25 0 3.897 8.25 2.5 4.797 8.2 0 4.797 8.2 2.5 4.797 8.25 0 4.797 8.25 2.5 6.2 8.2 0 6.2 8.2 2.5 6.2 8.25 0 6.2 8.25 2.5 3.847 8.2 2.1 3.847 8.2 2.5 3.847 8.25 2.1 3.847 8.25 2.5 4.847 8.2 2.1 4.847 8.2 2.5 4.847 8.25 2.1 4.847 8.25 2.5 -0.05 10.2 0 -0.05 10.2 2.5 -0.05 10.25 0 -0.05 10.25 2.5 6.2 10.2 0 6.2 10.2 2.5 6.2 10.25 0 6.2 10.25 2.5 0 8.15 0 0 8.15 2.5 0 10.3 0 0 10.3 2.5 0.05 8.15 0 0.05 8.15 2.5 0.05 10.3 0 0.05 10.3 2.5 6.1 8.15 0 6.1 8.15 2.5 6.1 10.3 0 6.1 10.3 2.5 6.15 8.15 0 6.15 8.15 2.5 6.15 10.3 0 6.15 10.3 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 6.2 -0.05 0 6.2 -0.05 2.5 6.2 0 0 6.2 0 2.5 -0.05 10.25 0 -0.05 10.25 2.5 -0.05 10.3 0 -0.05 10.3 2.5 6.2 10.25 0 6.2 10.25 2.5 6.2 10.3 0 6.2 10.3 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 2.1 0 -0.05 2.1 2.5 0 -0.05 0 0 -0.05 2.5 0 2.1 0 0 2.1 2.5 -0.05 2 0 -0.05 2 2.5 -0.05 8.25 0 -0.05 8.25 2.5 0 2 0 0 2 2.5 0 8.25 0 0 8.25 2.5 -0.05 8.15 0 -0.05 8.15 2.5 -0.05 10.3 0 -0.05 10.3 2.5 0 8.15 0 0 8.15 2.5 0 10.3 0 0 10.3 2.5 6.15 -0.05 0 6.15 -0.05 2.5 6.15 2.1 0 6.15 2.1 2.5 6.2 -0.05 0 6.2 -0.05 2.5 6.2 2.1 0 6.2 2.1 2.5 6.15 2 0 6.15 2 2.5 6.15 6.2 0 6.15 6.2 2.5 6.2 2 0 6.2 2 2.5 6.2 6.2 0 6.2 6.2 2.5 6.15 6.1 0 6.15 6.1 2.5 6.15 8.25 0 6.15 8.25 2.5 6.2 6.1 0 6.2 6.1 2.5 6.2 8.25 0 6.2 8.25 2.5 6.15 8.15 0 6.15 8.15 2.5 6.15 10.3 0 6.15 10.3 2.5 6.2 8.15 0 6.2 8.15 2.5 6.2 10.3 0 6.2 10.3 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/couch/1/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/1/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/1/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="obj/dining_table/0/visual0" content_type="model/obj" file="meshes/dining_table_1_visual0.obj"/>
    <mesh name="obj/dining_table/0/visual1" content_type="model/obj" file="meshes/dining_table_1_visual1.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/potted_plant/3/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/3/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/clock/0/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/0/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/1/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/1/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="4.075 6.125 0.1" pos="3.075 5.125 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="3.125 5.175 0.025" pos="3.075 5.125 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="3.125 0.05 1.25" pos="3.075 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.075 0.05 1.25" pos="1.025 2.05 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="0.6855 0.05 1.25" pos="2.6855 2.05 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="0.9645 0.05 1.25" pos="5.2355 2.05 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="2.1 0.05 1.25" pos="4.1 6.15 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.3185 0.05 1.25" pos="0.2685 8.2 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.3065 0.05 1.25" pos="1.7935 8.2 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.9485 0.05 1.25" pos="2.9485 8.2 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.7015 0.05 1.25" pos="5.4985 8.2 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="3.125 0.05 1.25" pos="3.075 10.25 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.05 1.075 1.25" pos="0 1.025 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.05 3.125 1.25" pos="0 5.125 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 1.075 1.25" pos="0 9.225 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 0.175 1.25" pos="2.05 2.175 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 0.175 1.25" pos="2.05 6.025 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 1.075 1.25" pos="2.05 7.175 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 1.075 1.25" pos="6.15 1.025 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 2.1 1.25" pos="6.15 4.1 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 1.075 1.25" pos="6.15 7.175 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 1.075 1.25" pos="6.15 9.225 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="3.075 1.025 0.005" pos="3.075 1.025 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.677 0.613 0.45 1"/>
    <geom name="struct/room0/walls" pos="-2.17604e-14 -7.10543e-15 -8.88178e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.9 0.84 0.84 1" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.025 3.075 0.005" pos="1.025 5.125 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.764 0.715 0.698 1"/>
    <geom name="struct/room1/walls" pos="-5.32907e-15 -2.93099e-14 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.8 0.84 0.86 1" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="2.05 2.05 0.005" pos="4.1 4.1 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.59 0.483 0.353 1"/>
    <geom name="struct/room2/walls" pos="-2.57572e-14 -2.39808e-14 -7.77156e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.9 0.82 1" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="2.05 1.025 0.005" pos="4.1 7.175 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.825 0.809 0.856 1"/>
    <geom name="struct/room3/walls" pos="-3.4639e-14 -6.03961e-14 -1.06581e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.95 0.93 0.88 1" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="3.075 1.025 0.005" pos="3.075 9.225 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.582 0.504 0.421 1"/>
    <geom name="struct/room4/walls" pos="-2.75335e-14 -8.17124e-14 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.88 0.78 1" mesh="struct/room4/walls"/>
    <geom name="struct/exterior/walls" pos="-1.90958e-14 -3.19744e-14 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="3.075 5.125 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="3.075 5.125 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="1.082 1.025 0">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.563 0.374 0.223 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.921 0.896 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.433 0.448 0.481 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.8582 1.4128 0" quat="0 0 0 1">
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
    <frame pos="0.4015 3.1783 0">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.881 0.897 0.879 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.214 0.234 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.38 4.1498 0">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.794 0.624 0.433 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.813 0.803 0.764 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.821 0.834 0.861 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.8262 6.235 0" quat="0 0 0 1">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.7287 5.6525 0" quat="0.707107 0 0 -0.707107">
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
    <frame pos="5.506 2.32 0" quat="0.707107 0 0 0.707107">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.224 0.225 0.243 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.101 0.111 0.151 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.6525 3.9902 0" quat="0 0 0 1">
      <body name="obj/couch/1/root">
        <geom name="obj/couch/1/visual0" pos="3.05311e-16 0 -2.16493e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.301 0.425 0.32 1" mesh="obj/couch/1/visual0"/>
        <geom name="obj/couch/1/visual1" pos="-1.94289e-16 0 -3.21965e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.468 0.486 0.524 1" mesh="obj/couch/1/visual1"/>
        <geom name="obj/couch/1/visual2" pos="4.26205e-18 0 -4.02456e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.062 0.063 0.073 1" mesh="obj/couch/1/visual2"/>
        <geom name="obj/couch/1/col0" size="0.4275 0.7364 0.265" pos="0 0 0.265" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col1" size="0.09 0.5764 0.1447" pos="-0.3375 0 0.6747" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col2" size="0.4275 0.08 0.055" pos="0 -0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col3" size="0.4275 0.08 0.055" pos="0 0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.9402 4.2156 0" quat="0.707107 0 0 0.707107">
      <body name="obj/dining_table/0/root">
        <geom name="obj/dining_table/0/visual0" pos="0 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.757 0.602 0.414 1" mesh="obj/dining_table/0/visual0"/>
        <geom name="obj/dining_table/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.059 0.058 0.069 1" mesh="obj/dining_table/0/visual1"/>
        <geom name="obj/dining_table/0/col0" size="0.4945 0.0325" pos="0 0 0.727" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col1" size="0.06 0.2722" pos="0 0 0.4222" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col2" size="0.28 0.075" pos="0 0 0.075" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.9402 3.4693 0" quat="0.707107 0 0 0.707107">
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
    <frame pos="3.2905 5.8524 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.726 0.402 0.253 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.227 0.462 0.187 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.7368 7.5683 0" quat="0 0 0 1">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="2.77556e-16 1.13659e-17 -1.16573e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.961 0.936 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" pos="-4.23273e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.973 0.971 0.958 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/col0" size="0.2483 0.1839 0.22" pos="0.09 0 0.22" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.0975 0.205 0.2041" pos="-0.2458 0 0.5841" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.43 7.3797 0">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.8224 8.5388 0" quat="0 0 0 1">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.726 0.402 0.253 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.227 0.462 0.187 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2538 9.9962 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/potted_plant/3/root">
        <geom name="obj/potted_plant/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/3/visual0"/>
        <geom name="obj/potted_plant/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/3/visual1"/>
        <geom name="obj/potted_plant/3/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/3/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.3815 4.5375 0.8879" quat="0.415504 0 0 0.909592">
      <body name="obj/clock/0/root">
        <geom name="obj/clock/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.67 0.142 0.115 1" mesh="obj/clock/0/visual0"/>
        <geom name="obj/clock/0/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.951 0.945 0.905 1" mesh="obj/clock/0/visual1"/>
        <geom name="obj/clock/0/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.063 0.063 0.074 1" mesh="obj/clock/0/visual2"/>
        <geom name="obj/clock/0/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.4929 4.1793 0.8879" quat="0.999602 0 0 -0.0281963">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.628 0.105 0.106 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.946 0.912 0.814 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.0588 4.5182 0.7595" quat="0.92449 0 0 -0.381206">
      <body name="obj/book/1/root">
        <geom name="obj/book/1/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.628 0.105 0.106 1" mesh="obj/book/1/visual0"/>
        <geom name="obj/book/1/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.946 0.912 0.814 1" mesh="obj/book/1/visual1"/>
        <geom name="obj/book/1/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
