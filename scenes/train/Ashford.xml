<mujoco model="Ashford">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.341 0.356 0.371" diffuse="0.295 0.295 0.295" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="clutter/coffee_table/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="clutter/bookshelf/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/dining_table/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="obj/chair/2/main"/>
    <default class="clutter/floor_lamp/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/oven/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/counter/1/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/1/main"/>
    <default class="clutter/side_table/2/main"/>
    <default class="clutter/wardrobe/0/main"/>
    <default class="obj/tv/1/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/1/main"/>
    <default class="obj/bed/1/main"/>
    <default class="clutter/side_table/3/main"/>
    <default class="clutter/rug/0/main"/>
    <default class="clutter/dresser/0/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="obj/bed/2/main"/>
    <default class="clutter/side_table/4/main"/>
    <default class="clutter/wardrobe/1/main"/>
    <default class="obj/potted_plant/3/main"/>
    <default class="clutter/shelf/0/main"/>
    <default class="obj/chair/3/main"/>
    <default class="obj/potted_plant/4/main"/>
    <default class="obj/potted_plant/5/main"/>
    <default class="clutter/table_lamp/0/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/clock/0/main"/>
    <default class="obj/potted_plant/6/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="obj/potted_plant/7/main"/>
    <default class="obj/potted_plant/8/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/cup/1/main"/>
    <default class="obj/cup/2/main"/>
    <default class="obj/cup/3/main"/>
    <default class="clutter/table_lamp/1/main"/>
    <default class="clutter/table_lamp/2/main"/>
    <default class="obj/book/1/main"/>
    <default class="obj/book/2/main"/>
    <default class="obj/book/3/main"/>
    <default class="obj/vase/1/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="wood_0" file="wood_0.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="wood_1" file="wood_1.png"/>
    <texture type="2d" colorspace="linear" name="tiles_0" file="tiles_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_1" file="tiles_1.png"/>
    <material name="struct/room0/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.508 0.371 0.269 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.697 0.76 0.831 1"/>
    <material name="struct/room1/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.747 0.521 0.365 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.806 0.848 0.858 1"/>
    <material name="struct/room2/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.497 0.354 0.259 1"/>
    <material name="struct/room2/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.751 0.807 0.735 1"/>
    <material name="struct/room3/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.512 0.372 0.257 1"/>
    <material name="struct/room3/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.882 0.84 0.926 1"/>
    <material name="struct/room4/floor" texture="tiles_0" texrepeat="0.833333 0.833333" texuniform="true" specular="0.1" shininess="0.2" rgba="0.971 0.954 0.94 1"/>
    <material name="struct/room4/walls" texture="tiles_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.936 0.952 0.919 1"/>
    <material name="struct/room5/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.498 0.358 0.251 1"/>
    <material name="struct/room5/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.958 0.962 0.955 1"/>
    <material name="struct/room6/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.599 0.425 0.301 1"/>
    <material name="struct/room6/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.895 0.846 0.846 1"/>
    <material name="struct/room7/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.507 0.367 0.262 1"/>
    <material name="struct/room7/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.85 0.913 0.846 1"/>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 3.3 0 0 3.3 0 2.5 3.3 0.05 0 3.3 0.05 2.5 -0.05 5.95 0 -0.05 5.95 2.5 -0.05 6 0 -0.05 6 2.5 1.687 5.95 0 1.687 5.95 2.5 1.687 6 0 1.687 6 2.5 2.587 5.95 0 2.587 5.95 2.5 2.587 6 0 2.587 6 2.5 3.25 5.95 0 3.25 5.95 2.5 3.25 6 0 3.25 6 2.5 1.637 5.95 2.1 1.637 5.95 2.5 1.637 6 2.1 1.637 6 2.5 2.637 5.95 2.1 2.637 5.95 2.5 2.637 6 2.1 2.637 6 2.5 3.15 5.95 0 3.15 5.95 2.5 3.15 6 0 3.15 6 2.5 3.3 5.95 0 3.3 5.95 2.5 3.3 6 0 3.3 6 2.5 0 -0.05 0 0 -0.05 2.5 0 6.05 0 0 6.05 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 6.05 0 0.05 6.05 2.5 3.2 -0.05 0 3.2 -0.05 2.5 3.2 0.985 0 3.2 0.985 2.5 3.25 -0.05 0 3.25 -0.05 2.5 3.25 0.985 0 3.25 0.985 2.5 3.2 1.885 0 3.2 1.885 2.5 3.2 4.7 0 3.2 4.7 2.5 3.25 1.885 0 3.25 1.885 2.5 3.25 4.7 0 3.25 4.7 2.5 3.2 0.935 2.1 3.2 0.935 2.5 3.2 1.935 2.1 3.2 1.935 2.5 3.25 0.935 2.1 3.25 0.935 2.5 3.25 1.935 2.1 3.25 1.935 2.5 3.2 4.6 0 3.2 4.6 2.5 3.2 4.75 0 3.2 4.75 2.5 3.25 4.6 0 3.25 4.6 2.5 3.25 4.75 0 3.25 4.75 2.5 3.2 5.9 0 3.2 5.9 2.5 3.2 6.05 0 3.2 6.05 2.5 3.25 5.9 0 3.25 5.9 2.5 3.25 6.05 0 3.25 6.05 2.5" texcoord="-0.025 0 -0.025 1.25 0 0 0 1.25 1.65 0 1.65 1.25 1.675 0 1.675 1.25 2.95 0 2.95 1.25 2.975 0 2.975 1.25 3.8185 0 3.8185 1.25 3.8435 0 3.8435 1.25 4.2685 0 4.2685 1.25 4.2935 0 4.2935 1.25 4.6 0 4.6 1.25 4.625 0 4.625 1.25 3.7935 1.05 3.7935 1.25 3.8185 1.05 3.8185 1.25 4.2935 1.05 4.2935 1.25 4.3185 1.05 4.3185 1.25 4.55 0 4.55 1.25 4.575 0 4.575 1.25 4.625 0 4.625 1.25 4.65 0 4.65 1.25 -0.025 0 -0.025 1.25 3.025 0 3.025 1.25 0 0 0 1.25 3.05 0 3.05 1.25 1.575 0 1.575 1.25 2.0925 0 2.0925 1.25 1.6 0 1.6 1.25 2.1175 0 2.1175 1.25 2.5425 0 2.5425 1.25 3.95 0 3.95 1.25 2.5675 0 2.5675 1.25 3.975 0 3.975 1.25 2.0675 1.05 2.0675 1.25 2.5675 1.05 2.5675 1.25 2.0925 1.05 2.0925 1.25 2.5925 1.05 2.5925 1.25 3.9 0 3.9 1.25 3.975 0 3.975 1.25 3.925 0 3.925 1.25 4 0 4 1.25 4.55 0 4.55 1.25 4.625 0 4.625 1.25 4.575 0 4.575 1.25 4.65 0 4.65 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86"/>
    <mesh name="struct/room1/walls" vertex="3.2 0 0 3.2 0 2.5 3.2 0.05 0 3.2 0.05 2.5 6.1 0 0 6.1 0 2.5 6.1 0.05 0 6.1 0.05 2.5 3.2 4.6 0 3.2 4.6 2.5 3.2 4.65 0 3.2 4.65 2.5 6.1 4.6 0 6.1 4.6 2.5 6.1 4.65 0 6.1 4.65 2.5 3.25 -0.05 0 3.25 -0.05 2.5 3.25 0.985 0 3.25 0.985 2.5 3.3 -0.05 0 3.3 -0.05 2.5 3.3 0.985 0 3.3 0.985 2.5 3.25 1.885 0 3.25 1.885 2.5 3.25 4.7 0 3.25 4.7 2.5 3.3 1.885 0 3.3 1.885 2.5 3.3 4.7 0 3.3 4.7 2.5 3.25 0.935 2.1 3.25 0.935 2.5 3.25 1.935 2.1 3.25 1.935 2.5 3.3 0.935 2.1 3.3 0.935 2.5 3.3 1.935 2.1 3.3 1.935 2.5 6 -0.05 0 6 -0.05 2.5 6 4.7 0 6 4.7 2.5 6.05 -0.05 0 6.05 -0.05 2.5 6.05 4.7 0 6.05 4.7 2.5" texcoord="1.6 0 1.6 1.25 1.625 0 1.625 1.25 3.05 0 3.05 1.25 3.075 0 3.075 1.25 3.9 0 3.9 1.25 3.925 0 3.925 1.25 5.35 0 5.35 1.25 5.375 0 5.375 1.25 1.6 0 1.6 1.25 2.1175 0 2.1175 1.25 1.625 0 1.625 1.25 2.1425 0 2.1425 1.25 2.5675 0 2.5675 1.25 3.975 0 3.975 1.25 2.5925 0 2.5925 1.25 4 0 4 1.25 2.0925 1.05 2.0925 1.25 2.5925 1.05 2.5925 1.25 2.1175 1.05 2.1175 1.25 2.6175 1.05 2.6175 1.25 2.975 0 2.975 1.25 5.35 0 5.35 1.25 3 0 3 1.25 5.375 0 5.375 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="6 0 0 6 0 2.5 6 0.05 0 6 0.05 2.5 8.9 0 0 8.9 0 2.5 8.9 0.05 0 8.9 0.05 2.5 6 4.6 0 6 4.6 2.5 6 4.65 0 6 4.65 2.5 6.621 4.6 0 6.621 4.6 2.5 6.621 4.65 0 6.621 4.65 2.5 7.521 4.6 0 7.521 4.6 2.5 7.521 4.65 0 7.521 4.65 2.5 8.9 4.6 0 8.9 4.6 2.5 8.9 4.65 0 8.9 4.65 2.5 6.571 4.6 2.1 6.571 4.6 2.5 6.571 4.65 2.1 6.571 4.65 2.5 7.571 4.6 2.1 7.571 4.6 2.5 7.571 4.65 2.1 7.571 4.65 2.5 6.05 -0.05 0 6.05 -0.05 2.5 6.05 4.7 0 6.05 4.7 2.5 6.1 -0.05 0 6.1 -0.05 2.5 6.1 4.7 0 6.1 4.7 2.5 8.8 -0.05 0 8.8 -0.05 2.5 8.8 4.7 0 8.8 4.7 2.5 8.85 -0.05 0 8.85 -0.05 2.5 8.85 4.7 0 8.85 4.7 2.5" texcoord="3 0 3 1.25 3.025 0 3.025 1.25 4.45 0 4.45 1.25 4.475 0 4.475 1.25 5.3 0 5.3 1.25 5.325 0 5.325 1.25 5.6105 0 5.6105 1.25 5.6355 0 5.6355 1.25 6.0605 0 6.0605 1.25 6.0855 0 6.0855 1.25 6.75 0 6.75 1.25 6.775 0 6.775 1.25 5.5855 1.05 5.5855 1.25 5.6105 1.05 5.6105 1.25 6.0855 1.05 6.0855 1.25 6.1105 1.05 6.1105 1.25 3 0 3 1.25 5.375 0 5.375 1.25 3.025 0 3.025 1.25 5.4 0 5.4 1.25 4.375 0 4.375 1.25 6.75 0 6.75 1.25 4.4 0 4.4 1.25 6.775 0 6.775 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="-0.05 6 0 -0.05 6 2.5 -0.05 6.05 0 -0.05 6.05 2.5 1.687 6 0 1.687 6 2.5 1.687 6.05 0 1.687 6.05 2.5 2.587 6 0 2.587 6 2.5 2.587 6.05 0 2.587 6.05 2.5 3.25 6 0 3.25 6 2.5 3.25 6.05 0 3.25 6.05 2.5 1.637 6 2.1 1.637 6 2.5 1.637 6.05 2.1 1.637 6.05 2.5 2.637 6 2.1 2.637 6 2.5 2.637 6.05 2.1 2.637 6.05 2.5 -0.05 10 0 -0.05 10 2.5 -0.05 10.05 0 -0.05 10.05 2.5 3.25 10 0 3.25 10 2.5 3.25 10.05 0 3.25 10.05 2.5 0 5.95 0 0 5.95 2.5 0 10.1 0 0 10.1 2.5 0.05 5.95 0 0.05 5.95 2.5 0.05 10.1 0 0.05 10.1 2.5 3.15 5.95 0 3.15 5.95 2.5 3.15 10.1 0 3.15 10.1 2.5 3.2 5.95 0 3.2 5.95 2.5 3.2 10.1 0 3.2 10.1 2.5" texcoord="2.975 0 2.975 1.25 3 0 3 1.25 3.8435 0 3.8435 1.25 3.8685 0 3.8685 1.25 4.2935 0 4.2935 1.25 4.3185 0 4.3185 1.25 4.625 0 4.625 1.25 4.65 0 4.65 1.25 3.8185 1.05 3.8185 1.25 3.8435 1.05 3.8435 1.25 4.3185 1.05 4.3185 1.25 4.3435 1.05 4.3435 1.25 4.975 0 4.975 1.25 5 0 5 1.25 6.625 0 6.625 1.25 6.65 0 6.65 1.25 2.975 0 2.975 1.25 5.05 0 5.05 1.25 3 0 3 1.25 5.075 0 5.075 1.25 4.55 0 4.55 1.25 6.625 0 6.625 1.25 4.575 0 4.575 1.25 6.65 0 6.65 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room4/walls" vertex="3.15 6 0 3.15 6 2.5 3.15 6.05 0 3.15 6.05 2.5 3.3 6 0 3.3 6 2.5 3.3 6.05 0 3.3 6.05 2.5 3.2 6 0 3.2 6 2.5 3.2 6.05 0 3.2 6.05 2.5 3.649 6 0 3.649 6 2.5 3.649 6.05 0 3.649 6.05 2.5 4.549 6 0 4.549 6 2.5 4.549 6.05 0 4.549 6.05 2.5 4.95 6 0 4.95 6 2.5 4.95 6.05 0 4.95 6.05 2.5 3.599 6 2.1 3.599 6 2.5 3.599 6.05 2.1 3.599 6.05 2.5 4.599 6 2.1 4.599 6 2.5 4.599 6.05 2.1 4.599 6.05 2.5 3.15 10 0 3.15 10 2.5 3.15 10.05 0 3.15 10.05 2.5 4.95 10 0 4.95 10 2.5 4.95 10.05 0 4.95 10.05 2.5 3.2 5.95 0 3.2 5.95 2.5 3.2 10.1 0 3.2 10.1 2.5 3.25 5.95 0 3.25 5.95 2.5 3.25 10.1 0 3.25 10.1 2.5 4.85 5.95 0 4.85 5.95 2.5 4.85 10.1 0 4.85 10.1 2.5 4.9 5.95 0 4.9 5.95 2.5 4.9 10.1 0 4.9 10.1 2.5" texcoord="15.25 0 15.25 4.1667 15.3333 0 15.3333 4.1667 15.5 0 15.5 4.1667 15.5833 0 15.5833 4.1667 15.3333 0 15.3333 4.1667 15.4167 0 15.4167 4.1667 16.0817 0 16.0817 4.1667 16.165 0 16.165 4.1667 17.5817 0 17.5817 4.1667 17.665 0 17.665 4.1667 18.25 0 18.25 4.1667 18.3333 0 18.3333 4.1667 15.9983 3.5 15.9983 4.1667 16.0817 3.5 16.0817 4.1667 17.665 3.5 17.665 4.1667 17.7483 3.5 17.7483 4.1667 21.9167 0 21.9167 4.1667 22 0 22 4.1667 24.9167 0 24.9167 4.1667 25 0 25 4.1667 15.25 0 15.25 4.1667 22.1667 0 22.1667 4.1667 15.3333 0 15.3333 4.1667 22.25 0 22.25 4.1667 18 0 18 4.1667 24.9167 0 24.9167 4.1667 18.0833 0 18.0833 4.1667 25 0 25 4.1667" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room5/walls" vertex="4.85 6 0 4.85 6 2.5 4.85 6.05 0 4.85 6.05 2.5 6.04 6 0 6.04 6 2.5 6.04 6.05 0 6.04 6.05 2.5 6.94 6 0 6.94 6 2.5 6.94 6.05 0 6.94 6.05 2.5 7.75 6 0 7.75 6 2.5 7.75 6.05 0 7.75 6.05 2.5 5.99 6 2.1 5.99 6 2.5 5.99 6.05 2.1 5.99 6.05 2.5 6.99 6 2.1 6.99 6 2.5 6.99 6.05 2.1 6.99 6.05 2.5 4.85 10 0 4.85 10 2.5 4.85 10.05 0 4.85 10.05 2.5 7.75 10 0 7.75 10 2.5 7.75 10.05 0 7.75 10.05 2.5 4.9 5.95 0 4.9 5.95 2.5 4.9 10.1 0 4.9 10.1 2.5 4.95 5.95 0 4.95 5.95 2.5 4.95 10.1 0 4.95 10.1 2.5 7.65 5.95 0 7.65 5.95 2.5 7.65 10.1 0 7.65 10.1 2.5 7.7 5.95 0 7.7 5.95 2.5 7.7 10.1 0 7.7 10.1 2.5" texcoord="5.425 0 5.425 1.25 5.45 0 5.45 1.25 6.02 0 6.02 1.25 6.045 0 6.045 1.25 6.47 0 6.47 1.25 6.495 0 6.495 1.25 6.875 0 6.875 1.25 6.9 0 6.9 1.25 5.995 1.05 5.995 1.25 6.02 1.05 6.02 1.25 6.495 1.05 6.495 1.25 6.52 1.05 6.52 1.25 7.425 0 7.425 1.25 7.45 0 7.45 1.25 8.875 0 8.875 1.25 8.9 0 8.9 1.25 5.425 0 5.425 1.25 7.5 0 7.5 1.25 5.45 0 5.45 1.25 7.525 0 7.525 1.25 6.8 0 6.8 1.25 8.875 0 8.875 1.25 6.825 0 6.825 1.25 8.9 0 8.9 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room6/walls" vertex="7.65 6 0 7.65 6 2.5 7.65 6.05 0 7.65 6.05 2.5 9.327 6 0 9.327 6 2.5 9.327 6.05 0 9.327 6.05 2.5 10.227 6 0 10.227 6 2.5 10.227 6.05 0 10.227 6.05 2.5 10.9 6 0 10.9 6 2.5 10.9 6.05 0 10.9 6.05 2.5 9.277 6 2.1 9.277 6 2.5 9.277 6.05 2.1 9.277 6.05 2.5 10.277 6 2.1 10.277 6 2.5 10.277 6.05 2.1 10.277 6.05 2.5 7.65 10 0 7.65 10 2.5 7.65 10.05 0 7.65 10.05 2.5 10.9 10 0 10.9 10 2.5 10.9 10.05 0 10.9 10.05 2.5 7.7 5.95 0 7.7 5.95 2.5 7.7 10.1 0 7.7 10.1 2.5 7.75 5.95 0 7.75 5.95 2.5 7.75 10.1 0 7.75 10.1 2.5 10.8 5.95 0 10.8 5.95 2.5 10.8 10.1 0 10.8 10.1 2.5 10.85 5.95 0 10.85 5.95 2.5 10.85 10.1 0 10.85 10.1 2.5" texcoord="6.825 0 6.825 1.25 6.85 0 6.85 1.25 7.6635 0 7.6635 1.25 7.6885 0 7.6885 1.25 8.1135 0 8.1135 1.25 8.1385 0 8.1385 1.25 8.45 0 8.45 1.25 8.475 0 8.475 1.25 7.6385 1.05 7.6385 1.25 7.6635 1.05 7.6635 1.25 8.1385 1.05 8.1385 1.25 8.1635 1.05 8.1635 1.25 8.825 0 8.825 1.25 8.85 0 8.85 1.25 10.45 0 10.45 1.25 10.475 0 10.475 1.25 6.825 0 6.825 1.25 8.9 0 8.9 1.25 6.85 0 6.85 1.25 8.925 0 8.925 1.25 8.375 0 8.375 1.25 10.45 0 10.45 1.25 8.4 0 8.4 1.25 10.475 0 10.475 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room7/walls" vertex="3.2 4.65 0 3.2 4.65 2.5 3.2 4.7 0 3.2 4.7 2.5 6.1 4.65 0 6.1 4.65 2.5 6.1 4.7 0 6.1 4.7 2.5 6 4.65 0 6 4.65 2.5 6 4.7 0 6 4.7 2.5 6.621 4.65 0 6.621 4.65 2.5 6.621 4.7 0 6.621 4.7 2.5 7.521 4.65 0 7.521 4.65 2.5 7.521 4.7 0 7.521 4.7 2.5 8.9 4.65 0 8.9 4.65 2.5 8.9 4.7 0 8.9 4.7 2.5 6.571 4.65 2.1 6.571 4.65 2.5 6.571 4.7 2.1 6.571 4.7 2.5 7.571 4.65 2.1 7.571 4.65 2.5 7.571 4.7 2.1 7.571 4.7 2.5 8.8 4.65 0 8.8 4.65 2.5 8.8 4.7 0 8.8 4.7 2.5 10.9 4.65 0 10.9 4.65 2.5 10.9 4.7 0 10.9 4.7 2.5 3.2 5.95 0 3.2 5.95 2.5 3.2 6 0 3.2 6 2.5 3.649 5.95 0 3.649 5.95 2.5 3.649 6 0 3.649 6 2.5 4.549 5.95 0 4.549 5.95 2.5 4.549 6 0 4.549 6 2.5 4.95 5.95 0 4.95 5.95 2.5 4.95 6 0 4.95 6 2.5 3.599 5.95 2.1 3.599 5.95 2.5 3.599 6 2.1 3.599 6 2.5 4.599 5.95 2.1 4.599 5.95 2.5 4.599 6 2.1 4.599 6 2.5 4.85 5.95 0 4.85 5.95 2.5 4.85 6 0 4.85 6 2.5 6.04 5.95 0 6.04 5.95 2.5 6.04 6 0 6.04 6 2.5 6.94 5.95 0 6.94 5.95 2.5 6.94 6 0 6.94 6 2.5 7.75 5.95 0 7.75 5.95 2.5 7.75 6 0 7.75 6 2.5 5.99 5.95 2.1 5.99 5.95 2.5 5.99 6 2.1 5.99 6 2.5 6.99 5.95 2.1 6.99 5.95 2.5 6.99 6 2.1 6.99 6 2.5 7.65 5.95 0 7.65 5.95 2.5 7.65 6 0 7.65 6 2.5 9.327 5.95 0 9.327 5.95 2.5 9.327 6 0 9.327 6 2.5 10.227 5.95 0 10.227 5.95 2.5 10.227 6 0 10.227 6 2.5 10.9 5.95 0 10.9 5.95 2.5 10.9 6 0 10.9 6 2.5 9.277 5.95 2.1 9.277 5.95 2.5 9.277 6 2.1 9.277 6 2.5 10.277 5.95 2.1 10.277 5.95 2.5 10.277 6 2.1 10.277 6 2.5 3.25 4.6 0 3.25 4.6 2.5 3.25 4.75 0 3.25 4.75 2.5 3.3 4.6 0 3.3 4.6 2.5 3.3 4.75 0 3.3 4.75 2.5 3.25 5.9 0 3.25 5.9 2.5 3.25 6.05 0 3.25 6.05 2.5 3.3 5.9 0 3.3 5.9 2.5 3.3 6.05 0 3.3 6.05 2.5 10.8 4.6 0 10.8 4.6 2.5 10.8 6.05 0 10.8 6.05 2.5 10.85 4.6 0 10.85 4.6 2.5 10.85 6.05 0 10.85 6.05 2.5" texcoord="3.925 0 3.925 1.25 3.95 0 3.95 1.25 5.375 0 5.375 1.25 5.4 0 5.4 1.25 5.325 0 5.325 1.25 5.35 0 5.35 1.25 5.6355 0 5.6355 1.25 5.6605 0 5.6605 1.25 6.0855 0 6.0855 1.25 6.1105 0 6.1105 1.25 6.775 0 6.775 1.25 6.8 0 6.8 1.25 5.6105 1.05 5.6105 1.25 5.6355 1.05 5.6355 1.25 6.1105 1.05 6.1105 1.25 6.1355 1.05 6.1355 1.25 6.725 0 6.725 1.25 6.75 0 6.75 1.25 7.775 0 7.775 1.25 7.8 0 7.8 1.25 4.575 0 4.575 1.25 4.6 0 4.6 1.25 4.7995 0 4.7995 1.25 4.8245 0 4.8245 1.25 5.2495 0 5.2495 1.25 5.2745 0 5.2745 1.25 5.45 0 5.45 1.25 5.475 0 5.475 1.25 4.7745 1.05 4.7745 1.25 4.7995 1.05 4.7995 1.25 5.2745 1.05 5.2745 1.25 5.2995 1.05 5.2995 1.25 5.4 0 5.4 1.25 5.425 0 5.425 1.25 5.995 0 5.995 1.25 6.02 0 6.02 1.25 6.445 0 6.445 1.25 6.47 0 6.47 1.25 6.85 0 6.85 1.25 6.875 0 6.875 1.25 5.97 1.05 5.97 1.25 5.995 1.05 5.995 1.25 6.47 1.05 6.47 1.25 6.495 1.05 6.495 1.25 6.8 0 6.8 1.25 6.825 0 6.825 1.25 7.6385 0 7.6385 1.25 7.6635 0 7.6635 1.25 8.0885 0 8.0885 1.25 8.1135 0 8.1135 1.25 8.425 0 8.425 1.25 8.45 0 8.45 1.25 7.6135 1.05 7.6135 1.25 7.6385 1.05 7.6385 1.25 8.1135 1.05 8.1135 1.25 8.1385 1.05 8.1385 1.25 3.925 0 3.925 1.25 4 0 4 1.25 3.95 0 3.95 1.25 4.025 0 4.025 1.25 4.575 0 4.575 1.25 4.65 0 4.65 1.25 4.6 0 4.6 1.25 4.675 0 4.675 1.25 7.7 0 7.7 1.25 8.425 0 8.425 1.25 7.725 0 7.725 1.25 8.45 0 8.45 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102 105 107 104 108 105 104 104 107 106 106 108 104 105 111 107 109 105 108 109 111 105 107 111 106 110 108 106 106 111 110 110 109 108 111 109 110 113 115 112 116 113 112 112 115 114 114 116 112 113 119 115 117 113 116 117 119 113 115 119 114 118 116 114 114 119 118 118 117 116 119 117 118 121 123 120 124 121 120 120 123 122 122 124 120 121 127 123 125 121 124 125 127 121 123 127 122 126 124 122 122 127 126 126 125 124 127 125 126 129 131 128 132 129 128 128 131 130 130 132 128 129 135 131 133 129 132 133 135 129 131 135 130 134 132 130 130 135 134 134 133 132 135 133 134"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 3.3 -0.05 0 3.3 -0.05 2.5 3.3 0 0 3.3 0 2.5 3.2 -0.05 0 3.2 -0.05 2.5 3.2 0 0 3.2 0 2.5 6.1 -0.05 0 6.1 -0.05 2.5 6.1 0 0 6.1 0 2.5 6 -0.05 0 6 -0.05 2.5 6 0 0 6 0 2.5 8.9 -0.05 0 8.9 -0.05 2.5 8.9 0 0 8.9 0 2.5 8.8 4.6 0 8.8 4.6 2.5 8.8 4.65 0 8.8 4.65 2.5 10.9 4.6 0 10.9 4.6 2.5 10.9 4.65 0 10.9 4.65 2.5 -0.05 10.05 0 -0.05 10.05 2.5 -0.05 10.1 0 -0.05 10.1 2.5 3.25 10.05 0 3.25 10.05 2.5 3.25 10.1 0 3.25 10.1 2.5 3.15 10.05 0 3.15 10.05 2.5 3.15 10.1 0 3.15 10.1 2.5 4.95 10.05 0 4.95 10.05 2.5 4.95 10.1 0 4.95 10.1 2.5 4.85 10.05 0 4.85 10.05 2.5 4.85 10.1 0 4.85 10.1 2.5 7.75 10.05 0 7.75 10.05 2.5 7.75 10.1 0 7.75 10.1 2.5 7.65 10.05 0 7.65 10.05 2.5 7.65 10.1 0 7.65 10.1 2.5 10.9 10.05 0 10.9 10.05 2.5 10.9 10.1 0 10.9 10.1 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 6.05 0 -0.05 6.05 2.5 0 -0.05 0 0 -0.05 2.5 0 6.05 0 0 6.05 2.5 -0.05 5.95 0 -0.05 5.95 2.5 -0.05 10.1 0 -0.05 10.1 2.5 0 5.95 0 0 5.95 2.5 0 10.1 0 0 10.1 2.5 8.85 -0.05 0 8.85 -0.05 2.5 8.85 4.7 0 8.85 4.7 2.5 8.9 -0.05 0 8.9 -0.05 2.5 8.9 4.7 0 8.9 4.7 2.5 10.85 4.6 0 10.85 4.6 2.5 10.85 6.05 0 10.85 6.05 2.5 10.9 4.6 0 10.9 4.6 2.5 10.9 6.05 0 10.9 6.05 2.5 10.85 5.95 0 10.85 5.95 2.5 10.85 10.1 0 10.85 10.1 2.5 10.9 5.95 0 10.9 5.95 2.5 10.9 10.1 0 10.9 10.1 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="clutter/coffee_table/0/visual0" content_type="model/obj" file="meshes/coffee_table_0_visual0.obj"/>
    <mesh name="clutter/coffee_table/0/visual1" content_type="model/obj" file="meshes/coffee_table_0_visual1.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_1_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="clutter/bookshelf/0/visual0" content_type="model/obj" file="meshes/bookshelf_0_visual0.obj"/>
    <mesh name="clutter/bookshelf/0/visual1" content_type="model/obj" file="meshes/bookshelf_0_visual1.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/dining_table/0/visual0" content_type="model/obj" file="meshes/dining_table_1_visual0.obj"/>
    <mesh name="obj/dining_table/0/visual1" content_type="model/obj" file="meshes/dining_table_1_visual1.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/2/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/2/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="clutter/floor_lamp/0/visual0" content_type="model/obj" file="meshes/floor_lamp_0_visual0.obj"/>
    <mesh name="clutter/floor_lamp/0/visual1" content_type="model/obj" file="meshes/floor_lamp_0_visual1.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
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
    <mesh name="obj/counter/1/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/1/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/1/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/side_table/1/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/1/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/side_table/2/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/2/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/wardrobe/0/visual0" content_type="model/obj" file="meshes/wardrobe_0_visual0.obj"/>
    <mesh name="clutter/wardrobe/0/visual1" content_type="model/obj" file="meshes/wardrobe_0_visual1.obj"/>
    <mesh name="obj/tv/1/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/1/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/1/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/1/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/1/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/side_table/3/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/3/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/rug/0/visual0" content_type="model/obj" file="meshes/rug_1_visual0.obj"/>
    <mesh name="clutter/rug/0/visual1" content_type="model/obj" file="meshes/rug_1_visual1.obj"/>
    <mesh name="clutter/dresser/0/visual0" content_type="model/obj" file="meshes/dresser_0_visual0.obj"/>
    <mesh name="clutter/dresser/0/visual1" content_type="model/obj" file="meshes/dresser_0_visual1.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/bed/2/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/2/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/2/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="clutter/side_table/4/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/4/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/wardrobe/1/visual0" content_type="model/obj" file="meshes/wardrobe_1_visual0.obj"/>
    <mesh name="clutter/wardrobe/1/visual1" content_type="model/obj" file="meshes/wardrobe_1_visual1.obj"/>
    <mesh name="clutter/wardrobe/1/visual2" content_type="model/obj" file="meshes/wardrobe_1_visual2.obj"/>
    <mesh name="obj/potted_plant/3/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/3/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="clutter/shelf/0/visual0" content_type="model/obj" file="meshes/shelf_0_visual0.obj"/>
    <mesh name="clutter/shelf/0/visual1" content_type="model/obj" file="meshes/shelf_0_visual1.obj"/>
    <mesh name="obj/chair/3/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/3/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/potted_plant/4/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/4/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/potted_plant/5/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/5/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/0/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/0/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/potted_plant/6/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/6/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/potted_plant/7/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/7/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/potted_plant/8/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/8/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/cup/1/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/1/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/cup/2/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/2/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/cup/3/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/3/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/1/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/1/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/1/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="clutter/table_lamp/2/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/2/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/2/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/book/1/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/1/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/2/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/2/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/3/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/3/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/vase/1/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="6.425 6.025 0.1" pos="5.425 5.025 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="5.475 5.075 0.025" pos="5.425 5.025 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.675 0.05 1.25" pos="1.625 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.45 0.05 1.25" pos="4.65 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="1.45 0.05 1.25" pos="7.45 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="1.45 0.05 1.25" pos="4.65 4.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.3105 0.05 1.25" pos="6.3105 4.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.6895 0.05 1.25" pos="8.2105 4.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="1.05 0.05 1.25" pos="9.85 4.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.8685 0.05 1.25" pos="0.8185 6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.3315 0.05 1.25" pos="2.9185 6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.075 0.05 1.25" pos="3.225 6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.2245 0.05 1.25" pos="3.4245 6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.2005 0.05 1.25" pos="4.7495 6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.595 0.05 1.25" pos="5.445 6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.405 0.05 1.25" pos="7.345 6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.8385 0.05 1.25" pos="8.4885 6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.3365 0.05 1.25" pos="10.5635 6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="1.65 0.05 1.25" pos="1.6 10.05 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.9 0.05 1.25" pos="4.05 10.05 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="1.45 0.05 1.25" pos="6.3 10.05 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="1.625 0.05 1.25" pos="9.275 10.05 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 3.05 1.25" pos="0 3 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="0.05 2.075 1.25" pos="0 8.025 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 2.075 1.25" pos="3.2 8.025 1.25" type="box" group="3"/>
    <geom name="struct/wall/col23" size="0.05 0.5175 1.25" pos="3.25 0.4675 1.25" type="box" group="3"/>
    <geom name="struct/wall/col24" size="0.05 1.4075 1.25" pos="3.25 3.2925 1.25" type="box" group="3"/>
    <geom name="struct/wall/col25" size="0.05 0.075 1.25" pos="3.25 4.675 1.25" type="box" group="3"/>
    <geom name="struct/wall/col26" size="0.05 0.075 1.25" pos="3.25 5.975 1.25" type="box" group="3"/>
    <geom name="struct/wall/col27" size="0.05 2.075 1.25" pos="4.9 8.025 1.25" type="box" group="3"/>
    <geom name="struct/wall/col28" size="0.05 2.375 1.25" pos="6.05 2.325 1.25" type="box" group="3"/>
    <geom name="struct/wall/col29" size="0.05 2.075 1.25" pos="7.7 8.025 1.25" type="box" group="3"/>
    <geom name="struct/wall/col30" size="0.05 2.375 1.25" pos="8.85 2.325 1.25" type="box" group="3"/>
    <geom name="struct/wall/col31" size="0.05 0.725 1.25" pos="10.85 5.325 1.25" type="box" group="3"/>
    <geom name="struct/wall/col32" size="0.05 2.075 1.25" pos="10.85 8.025 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="1.625 3 0.005" pos="1.625 3 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-7.54952e-15 -1.42109e-14 -6.21725e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.697 0.76 0.831 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.4 2.325 0.005" pos="4.65 2.325 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-2.93099e-14 -1.46549e-14 -7.77156e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.806 0.848 0.858 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.4 2.325 0.005" pos="7.45 2.325 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-4.35207e-14 -1.28786e-14 -7.77156e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.751 0.807 0.735 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="1.6 2.025 0.005" pos="1.6 8.025 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-9.10383e-15 -4.61853e-14 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.882 0.84 0.926 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="0.85 2.025 0.005" pos="4.05 8.025 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room4/floor"/>
    <geom name="struct/room4/walls" pos="-1.59872e-14 -3.19744e-14 -5.10703e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.936 0.952 0.919 1" material="struct/room4/walls" mesh="struct/room4/walls"/>
    <geom name="struct/room5/floor" size="1.4 2.025 0.005" pos="6.3 8.025 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room5/floor"/>
    <geom name="struct/room5/walls" pos="-3.37508e-14 -4.26326e-14 -7.10543e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.958 0.962 0.955 1" material="struct/room5/walls" mesh="struct/room5/walls"/>
    <geom name="struct/room6/floor" size="1.575 2.025 0.005" pos="9.275 8.025 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room6/floor"/>
    <geom name="struct/room6/walls" pos="-5.68434e-14 -4.9738e-14 -8.21565e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.895 0.846 0.846 1" material="struct/room6/walls" mesh="struct/room6/walls"/>
    <geom name="struct/room7/floor" size="3.8 0.675 0.005" pos="7.05 5.325 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room7/floor"/>
    <geom name="struct/room7/walls" pos="-3.81917e-14 -2.57572e-14 -6.21725e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.85 0.913 0.846 1" material="struct/room7/walls" mesh="struct/room7/walls"/>
    <geom name="struct/exterior/walls" pos="-4.44089e-14 -4.70735e-14 -1.04361e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="5.425 5.025 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.404 0.422 0.439" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="5.425 5.025 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.404 0.422 0.439" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="2.7525 3.3855 0" quat="0 0 0 1">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="3.05311e-16 0 -2.16493e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.304 0.424 0.318 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="-1.94289e-16 0 -3.21965e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.242 0.328 0.472 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="4.26205e-18 0 -4.02456e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.661 0.515 0.283 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.4275 0.7364 0.265" pos="0 0 0.265" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.09 0.5764 0.1447" pos="-0.3375 0 0.6747" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.4275 0.08 0.055" pos="0 -0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.4275 0.08 0.055" pos="0 0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.5167 3.3855 0" quat="0 0 0 -1">
      <body name="clutter/coffee_table/0/root">
        <geom name="clutter/coffee_table/0/visual0" pos="0 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.745 0.58 0.41 1" mesh="clutter/coffee_table/0/visual0"/>
        <geom name="clutter/coffee_table/0/visual1" pos="0 0 -1.02696e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.316 0.316 0.333 1" mesh="clutter/coffee_table/0/visual1"/>
        <geom name="clutter/coffee_table/0/col0" size="0.3083 0.5578 0.015" pos="0 0 0.4006" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col1" size="0.2683 0.5178 0.01" pos="0 0 0.11" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col2" size="0.0225 0.0225 0.1928" pos="-0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col3" size="0.0225 0.0225 0.1928" pos="-0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col4" size="0.0225 0.0225 0.1928" pos="0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col5" size="0.0225 0.0225 0.1928" pos="0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.9241 2.3432 0" quat="0 0 0 -1">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" pos="0 0 -2.77556e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.632 0.463 0.299 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.743 0.746 0.762 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.2559 0.0125" pos="0 0 0.5208" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.02 0.2441" pos="0 0 0.2641" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.18 0.01" pos="0 0 0.01" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.27 3 0">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.08 0.089 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.827 0.829 0.816 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.099 0.11 0.149 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.8214 5.773 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/bookshelf/0/root">
        <geom name="clutter/bookshelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.616 0.454 0.292 1" mesh="clutter/bookshelf/0/visual0"/>
        <geom name="clutter/bookshelf/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.622 0.645 0.656 1" mesh="clutter/bookshelf/0/visual1"/>
        <geom name="clutter/bookshelf/0/col0" size="0.157 0.01 0.9437" pos="0 -0.4227 0.9437" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col1" size="0.157 0.01 0.9437" pos="0 0.4227 0.9437" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col2" size="0.006 0.4327 0.9437" pos="-0.151 0 0.9437" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col3" size="0.157 0.4327 0.035" pos="0 0 0.035" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col4" size="0.157 0.4327 0.01" pos="0 0 1.8774" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col5" size="0.1485 0.4327 0.01" pos="0.0035 0 0.5094" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col6" size="0.1485 0.4327 0.01" pos="0.0035 0 0.9587" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col7" size="0.1485 0.4327 0.01" pos="0.0035 0 1.4081" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2538 0.2538 0" quat="0 0 0 1">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.293 0.439 0.363 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.165 0.353 0.156 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.408 2.9197 0" quat="0.707107 0 0 0.707107">
      <body name="obj/dining_table/0/root">
        <geom name="obj/dining_table/0/visual0" pos="0 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.575 0.388 0.232 1" mesh="obj/dining_table/0/visual0"/>
        <geom name="obj/dining_table/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.313 0.319 0.337 1" mesh="obj/dining_table/0/visual1"/>
        <geom name="obj/dining_table/0/col0" size="0.4945 0.0325" pos="0 0 0.727" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col1" size="0.06 0.2722" pos="0 0 0.4222" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col2" size="0.28 0.075" pos="0 0 0.075" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.408 2.1734 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.654 0.47 0.303 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.591 0.49 0.245 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.408 3.666 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.473 0.294 0.177 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.295 0.413 0.317 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.1543 2.9197 0" quat="0 0 0 -1">
      <body name="obj/chair/2/root">
        <geom name="obj/chair/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.777 0.669 0.534 1" mesh="obj/chair/2/visual0"/>
        <geom name="obj/chair/2/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.51 0.228 0.19 1" mesh="obj/chair/2/visual1"/>
        <geom name="obj/chair/2/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.775 0.275 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/floor_lamp/0/root">
        <geom name="clutter/floor_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.078 0.078 0.088 1" mesh="clutter/floor_lamp/0/visual0"/>
        <geom name="clutter/floor_lamp/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.875 0.84 0.749 1" mesh="clutter/floor_lamp/0/visual1"/>
        <geom name="clutter/floor_lamp/0/col0" size="0.14 0.015" pos="0 0 0.015" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/floor_lamp/0/col1" size="0.015 0.6224" pos="0 0 0.6524" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.7962 4.3962 0" quat="0 0 0 1">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.199 0.351 0.604 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.17 0.354 0.161 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.4485 0.4395 0" quat="0 0 0 1">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.925 0.92 0.895 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.859 0.88 0.862 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.47 1.411 0" quat="0 0 0 1">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.194 0.265 0.388 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.198 0.202 0.211 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.302 0.299 0.326 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.459 2.3058 0" quat="0 0 0 1">
      <body name="obj/oven/0/root">
        <geom name="obj/oven/0/visual0" pos="-3.98986e-17 8.47033e-21 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.118 0.117 0.126 1" mesh="obj/oven/0/visual0"/>
        <geom name="obj/oven/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.058 0.058 0.068 1" mesh="obj/oven/0/visual1"/>
        <geom name="obj/oven/0/col0" size="0.31 0.2962 0.4583" pos="-0.011 0 0.4583" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.47 3.0101 0" quat="0 0 0 1">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.193 0.264 0.389 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.599 0.596 0.574 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.294 0.29 0.312 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.47 4.0068 0" quat="0 0 0 1">
      <body name="obj/counter/1/root">
        <geom name="obj/counter/1/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.622 0.644 0.648 1" mesh="obj/counter/1/visual0"/>
        <geom name="obj/counter/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.789 0.791 0.756 1" mesh="obj/counter/1/visual1"/>
        <geom name="obj/counter/1/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.078 0.079 0.089 1" mesh="obj/counter/1/visual2"/>
        <geom name="obj/counter/1/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.082 8.025 0">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.574 0.381 0.226 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.899 0.902 0.873 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.748 0.679 0.581 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2638 6.9571 0">
      <body name="clutter/side_table/1/root">
        <geom name="clutter/side_table/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.523 0.353 0.207 1" mesh="clutter/side_table/1/visual0"/>
        <geom name="clutter/side_table/1/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.818 0.839 0.852 1" mesh="clutter/side_table/1/visual1"/>
        <geom name="clutter/side_table/1/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2638 9.0929 0">
      <body name="clutter/side_table/2/root">
        <geom name="clutter/side_table/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.563 0.375 0.227 1" mesh="clutter/side_table/2/visual0"/>
        <geom name="clutter/side_table/2/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.313 0.317 0.339 1" mesh="clutter/side_table/2/visual1"/>
        <geom name="clutter/side_table/2/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.843 9.6813 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/wardrobe/0/root">
        <geom name="clutter/wardrobe/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.321 0.217 0.136 1" mesh="clutter/wardrobe/0/visual0"/>
        <geom name="clutter/wardrobe/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.846 0.85 0.878 1" mesh="clutter/wardrobe/0/visual1"/>
        <geom name="clutter/wardrobe/0/col0" size="0.2912 0.5148 1.0424" pos="-0.0075 0 1.0424" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.93 8.2606 0" quat="0 0 0 1">
      <body name="obj/tv/1/root">
        <geom name="obj/tv/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.73 0.746 0.753 1" mesh="obj/tv/1/visual0"/>
        <geom name="obj/tv/1/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.064 0.063 0.073 1" mesh="obj/tv/1/visual1"/>
        <geom name="obj/tv/1/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.073 0.084 0.103 1" mesh="obj/tv/1/visual2"/>
        <geom name="obj/tv/1/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/1/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/1/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.6411 9.6762 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.974 0.954 0.962 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.304 0.33 0.361 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.705 0.712 0.732 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.52 7.2161 0" quat="0 0 0 1">
      <body name="obj/sink/1/root">
        <geom name="obj/sink/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.924 0.913 0.907 1" mesh="obj/sink/1/visual0"/>
        <geom name="obj/sink/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.818 0.814 0.766 1" mesh="obj/sink/1/visual1"/>
        <geom name="obj/sink/1/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.674 0.525 0.286 1" mesh="obj/sink/1/visual2"/>
        <geom name="obj/sink/1/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/1/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.618 7.8543 0" quat="0 0 0 1">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.773 0.611 0.423 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.911 0.886 0.876 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.516 0.226 0.191 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.4362 8.9222 0" quat="0 0 0 -1">
      <body name="clutter/side_table/3/root">
        <geom name="clutter/side_table/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.747 0.594 0.413 1" mesh="clutter/side_table/3/visual0"/>
        <geom name="clutter/side_table/3/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.292 0.294 0.316 1" mesh="clutter/side_table/3/visual1"/>
        <geom name="clutter/side_table/3/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/3/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/3/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/3/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/3/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.618 7.8543 0" quat="0 0 0 1">
      <body name="clutter/rug/0/root">
        <geom name="clutter/rug/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.429 0.45 0.481 1" mesh="clutter/rug/0/visual0"/>
        <geom name="clutter/rug/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.304 0.429 0.328 1" mesh="clutter/rug/0/visual1"/>
      </body>
    </frame>
    <frame pos="6.1951 9.7538 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/dresser/0/root">
        <geom name="clutter/dresser/0/visual0" pos="-2.77556e-17 -1.15805e-23 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.443 0.287 1" mesh="clutter/dresser/0/visual0"/>
        <geom name="clutter/dresser/0/visual1" pos="-5.82867e-16 0 -1.27676e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.686 0.704 0.707 1" mesh="clutter/dresser/0/visual1"/>
        <geom name="clutter/dresser/0/col0" size="0.2137 0.5157 0.4409" pos="-0.0125 0 0.4409" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.3724 6.3388 0">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.193 0.338 0.577 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.309 0.509 0.226 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.7997 8.3755 0" quat="0 0 0 1">
      <body name="obj/bed/2/root">
        <geom name="obj/bed/2/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.558 0.38 0.223 1" mesh="obj/bed/2/visual0"/>
        <geom name="obj/bed/2/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.914 0.904 0.888 1" mesh="obj/bed/2/visual1"/>
        <geom name="obj/bed/2/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.296 0.411 0.313 1" mesh="obj/bed/2/visual2"/>
        <geom name="obj/bed/2/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/2/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.5862 7.6274 0" quat="0 0 0 -1">
      <body name="clutter/side_table/4/root">
        <geom name="clutter/side_table/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.326 0.22 0.138 1" mesh="clutter/side_table/4/visual0"/>
        <geom name="clutter/side_table/4/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.077 0.078 0.087 1" mesh="clutter/side_table/4/visual1"/>
        <geom name="clutter/side_table/4/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/4/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/4/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/4/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/4/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.8549 9.6831 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/wardrobe/1/root">
        <geom name="clutter/wardrobe/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.674 0.485 0.312 1" mesh="clutter/wardrobe/1/visual0"/>
        <geom name="clutter/wardrobe/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.531 0.602 0.495 1" mesh="clutter/wardrobe/1/visual1"/>
        <geom name="clutter/wardrobe/1/visual2" pos="-7.77156e-16 -4.16334e-17 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.309 0.305 0.33 1" mesh="clutter/wardrobe/1/visual2"/>
        <geom name="clutter/wardrobe/1/col0" size="0.2894 0.8257 1.0787" pos="-0.0075 0 1.0787" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.9538 9.7962 0">
      <body name="obj/potted_plant/3/root">
        <geom name="obj/potted_plant/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.316 0.476 0.398 1" mesh="obj/potted_plant/3/visual0"/>
        <geom name="obj/potted_plant/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.18 0.376 0.168 1" mesh="obj/potted_plant/3/visual1"/>
        <geom name="obj/potted_plant/3/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/3/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.6262 5.3409 0" quat="0 0 0 1">
      <body name="clutter/shelf/0/root">
        <geom name="clutter/shelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.598 0.631 0.639 1" mesh="clutter/shelf/0/visual0"/>
        <geom name="clutter/shelf/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.432 0.264 0.162 1" mesh="clutter/shelf/0/visual1"/>
        <geom name="clutter/shelf/0/col0" size="0.1538 0.0125 0.6658" pos="0 -0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col1" size="0.1538 0.0125 0.6658" pos="0 0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col2" size="0.1538 0.4876 0.05" pos="0 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col3" size="0.1538 0.4626 0.0125" pos="0 0 0.4897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col4" size="0.1538 0.4626 0.0125" pos="0 0 0.8918" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col5" size="0.1538 0.4626 0.0125" pos="0 0 1.319" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.9643 4.9418 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/3/root">
        <geom name="obj/chair/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.322 0.213 0.135 1" mesh="obj/chair/3/visual0"/>
        <geom name="obj/chair/3/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.576 0.485 0.243 1" mesh="obj/chair/3/visual1"/>
        <geom name="obj/chair/3/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.4807 4.8738 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/4/root">
        <geom name="obj/potted_plant/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.921 0.934 0.916 1" mesh="obj/potted_plant/4/visual0"/>
        <geom name="obj/potted_plant/4/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.208 0.409 0.287 1" mesh="obj/potted_plant/4/visual1"/>
        <geom name="obj/potted_plant/4/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/4/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.6016 2.9982 0.4156" quat="0.815618 0 0 0.578591">
      <body name="obj/potted_plant/5/root">
        <geom name="obj/potted_plant/5/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.283 0.429 0.367 1" mesh="obj/potted_plant/5/visual0"/>
        <geom name="obj/potted_plant/5/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.167 0.344 0.155 1" mesh="obj/potted_plant/5/visual1"/>
        <geom name="obj/potted_plant/5/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/5/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.9494 2.3566 0.5333" quat="0.890911 0 0 -0.454179">
      <body name="clutter/table_lamp/0/root">
        <geom name="clutter/table_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.317 0.475 0.401 1" mesh="clutter/table_lamp/0/visual0"/>
        <geom name="clutter/table_lamp/0/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.955 0.958 0.914 1" mesh="clutter/table_lamp/0/visual1"/>
        <geom name="clutter/table_lamp/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.689 0.533 0.291 1" mesh="clutter/table_lamp/0/visual2"/>
        <geom name="clutter/table_lamp/0/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/0/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.6604 5.7603 1.4181" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.155 0.37 0.211 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.865 0.824 0.738 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.636 5.7279 0.5194" quat="0.707105 0 0 0.707108">
      <body name="obj/clock/0/root">
        <geom name="obj/clock/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.542 0.368 0.217 1" mesh="obj/clock/0/visual0"/>
        <geom name="obj/clock/0/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.846 0.827 0.715 1" mesh="obj/clock/0/visual1"/>
        <geom name="obj/clock/0/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.295 0.297 0.312 1" mesh="obj/clock/0/visual2"/>
        <geom name="obj/clock/0/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.0701 5.7557 0.5194" quat="0.707105 0 0 -0.707108">
      <body name="obj/potted_plant/6/root">
        <geom name="obj/potted_plant/6/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.815 0.791 0.717 1" mesh="obj/potted_plant/6/visual0"/>
        <geom name="obj/potted_plant/6/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.218 0.453 0.182 1" mesh="obj/potted_plant/6/visual1"/>
        <geom name="obj/potted_plant/6/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/6/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.9597 5.7165 1.4181" quat="0.707105 0 0 0.707108">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.399 0.221 0.081 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="1 0.962 0.867 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.313 0.307 0.331 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.8608 5.7937 0.9687" quat="0.707105 0 0 -0.707108">
      <body name="obj/potted_plant/7/root">
        <geom name="obj/potted_plant/7/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.667 0.36 0.227 1" mesh="obj/potted_plant/7/visual0"/>
        <geom name="obj/potted_plant/7/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.195 0.383 0.271 1" mesh="obj/potted_plant/7/visual1"/>
        <geom name="obj/potted_plant/7/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/7/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.3241 2.7104 0.7595" quat="0.912353 0 0 -0.409403">
      <body name="obj/potted_plant/8/root">
        <geom name="obj/potted_plant/8/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.837 0.816 0.736 1" mesh="obj/potted_plant/8/visual0"/>
        <geom name="obj/potted_plant/8/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.168 0.358 0.157 1" mesh="obj/potted_plant/8/visual1"/>
        <geom name="obj/potted_plant/8/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/8/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.4761 3.0355 0.7595" quat="0.999415 0 0 0.0341933">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.819 0.798 0.723 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.7596 2.7504 0.7595" quat="0.53148 0 0 -0.847071">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.847 0.811 0.756 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.24 0.133 0.066 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.5957 3.8986 0.8879" quat="0.791033 0 0 0.611773">
      <body name="obj/cup/1/root">
        <geom name="obj/cup/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.864 0.818 0.746 1" mesh="obj/cup/1/visual0"/>
        <geom name="obj/cup/1/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.341 0.198 0.099 1" mesh="obj/cup/1/visual1"/>
        <geom name="obj/cup/1/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.2863 4.0868 0.8879" quat="0.229483 0 0 -0.973313">
      <body name="obj/cup/2/root">
        <geom name="obj/cup/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.593 0.245 0.198 1" mesh="obj/cup/2/visual0"/>
        <geom name="obj/cup/2/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.253 0.144 0.071 1" mesh="obj/cup/2/visual1"/>
        <geom name="obj/cup/2/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.3221 4.4014 0.8879" quat="0.176812 0 0 -0.984245">
      <body name="obj/cup/3/root">
        <geom name="obj/cup/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.631 0.265 0.213 1" mesh="obj/cup/3/visual0"/>
        <geom name="obj/cup/3/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.363 0.205 0.103 1" mesh="obj/cup/3/visual1"/>
        <geom name="obj/cup/3/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2642 9.0963 0.5462" quat="0.615205 0 0 0.788367">
      <body name="clutter/table_lamp/1/root">
        <geom name="clutter/table_lamp/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.581 0.245 0.193 1" mesh="clutter/table_lamp/1/visual0"/>
        <geom name="clutter/table_lamp/1/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.907 0.904 0.861 1" mesh="clutter/table_lamp/1/visual1"/>
        <geom name="clutter/table_lamp/1/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.077 0.078 0.088 1" mesh="clutter/table_lamp/1/visual2"/>
        <geom name="clutter/table_lamp/1/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/1/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.4551 8.9101 0.5462" quat="0.734783 0 0 0.678303">
      <body name="clutter/table_lamp/2/root">
        <geom name="clutter/table_lamp/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.619 0.252 0.202 1" mesh="clutter/table_lamp/2/visual0"/>
        <geom name="clutter/table_lamp/2/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.806 0.839 0.862 1" mesh="clutter/table_lamp/2/visual1"/>
        <geom name="clutter/table_lamp/2/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.736 0.752 0.768 1" mesh="clutter/table_lamp/2/visual2"/>
        <geom name="clutter/table_lamp/2/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/2/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.6573 5.2247 0.1" quat="-3.67321e-06 0 0 -1">
      <body name="obj/book/1/root">
        <geom name="obj/book/1/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.081 0.072 0.071 1" mesh="obj/book/1/visual0"/>
        <geom name="obj/book/1/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.919 0.884 0.778 1" mesh="obj/book/1/visual1"/>
        <geom name="obj/book/1/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.6382 5.4725 0.5022">
      <body name="obj/book/2/root">
        <geom name="obj/book/2/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.417 0.125 0.105 1" mesh="obj/book/2/visual0"/>
        <geom name="obj/book/2/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.894 0.87 0.768 1" mesh="obj/book/2/visual1"/>
        <geom name="obj/book/2/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.629 5.0169 0.5022" quat="-3.67321e-06 0 0 -1">
      <body name="obj/book/3/root">
        <geom name="obj/book/3/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.613 0.104 0.101 1" mesh="obj/book/3/visual0"/>
        <geom name="obj/book/3/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="1 0.994 0.967 1" mesh="obj/book/3/visual1"/>
        <geom name="obj/book/3/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.5978 5.5208 0.1">
      <body name="obj/vase/1/root">
        <geom name="obj/vase/1/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.601 0.25 0.2 1" mesh="obj/vase/1/visual0"/>
        <geom name="obj/vase/1/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
