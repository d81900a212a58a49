<mujoco model="Ashford">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.4 0.372 0.328" diffuse="0.389 0.389 0.389" specular="0 0 0"/>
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
    <default class="obj/chair/3/main"/>
    <default class="clutter/bookshelf/1/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/oven/0/main"/>
    <default class="obj/counter/1/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/1/main"/>
    <default class="clutter/wardrobe/0/main"/>
    <default class="clutter/dresser/0/main"/>
    <default class="clutter/floor_lamp/0/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/bed/1/main"/>
    <default class="clutter/side_table/2/main"/>
    <default class="clutter/side_table/3/main"/>
    <default class="clutter/bookshelf/2/main"/>
    <default class="obj/bed/2/main"/>
    <default class="clutter/side_table/4/main"/>
    <default class="clutter/side_table/5/main"/>
    <default class="clutter/rug/0/main"/>
    <default class="clutter/wardrobe/1/main"/>
    <default class="obj/potted_plant/3/main"/>
    <default class="clutter/shelf/0/main"/>
    <default class="obj/potted_plant/4/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/cup/0/main"/>
    <default class="clutter/table_lamp/0/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="obj/vase/1/main"/>
    <default class="obj/book/1/main"/>
    <default class="obj/book/2/main"/>
    <default class="obj/vase/2/main"/>
    <default class="obj/book/3/main"/>
    <default class="obj/potted_plant/5/main"/>
    <default class="obj/vase/3/main"/>
    <default class="obj/book/4/main"/>
    <default class="obj/clock/0/main"/>
    <default class="obj/cup/1/main"/>
    <default class="obj/cup/2/main"/>
    <default class="obj/bottle/1/main"/>
    <default class="obj/vase/4/main"/>
    <default class="obj/clock/1/main"/>
    <default class="obj/bottle/2/main"/>
    <default class="obj/bottle/3/main"/>
    <default class="obj/bottle/4/main"/>
    <default class="obj/book/5/main"/>
    <default class="clutter/table_lamp/1/main"/>
    <default class="obj/cup/3/main"/>
    <default class="obj/vase/5/main"/>
    <default class="obj/book/6/main"/>
    <default class="obj/book/7/main"/>
    <default class="obj/clock/2/main"/>
    <default class="obj/vase/6/main"/>
    <default class="obj/vase/7/main"/>
    <default class="clutter/table_lamp/2/main"/>
    <default class="obj/book/8/main"/>
    <default class="obj/book/9/main"/>
    <default class="obj/potted_plant/6/main"/>
    <default class="obj/bottle/5/main"/>
    <default class="obj/cup/4/main"/>
    <default class="obj/cup/5/main"/>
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
    <mesh name="obj/chair/3/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/3/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="clutter/bookshelf/1/visual0" content_type="model/obj" file="meshes/bookshelf_0_visual0.obj"/>
    <mesh name="clutter/bookshelf/1/visual1" content_type="model/obj" file="meshes/bookshelf_0_visual1.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/oven/0/visual0" content_type="model/obj" file="meshes/oven_0_visual0.obj"/>
    <mesh name="obj/oven/0/visual1" content_type="model/obj" file="meshes/oven_0_visual1.obj"/>
    <mesh name="obj/counter/1/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/1/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/1/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="clutter/side_table/1/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/1/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/wardrobe/0/visual0" content_type="model/obj" file="meshes/wardrobe_1_visual0.obj"/>
    <mesh name="clutter/wardrobe/0/visual1" content_type="model/obj" file="meshes/wardrobe_1_visual1.obj"/>
    <mesh name="clutter/wardrobe/0/visual2" content_type="model/obj" file="meshes/wardrobe_1_visual2.obj"/>
    <mesh name="clutter/dresser/0/visual0" content_type="model/obj" file="meshes/dresser_0_visual0.obj"/>
    <mesh name="clutter/dresser/0/visual1" content_type="model/obj" file="meshes/dresser_0_visual1.obj"/>
    <mesh name="clutter/floor_lamp/0/visual0" content_type="model/obj" file="meshes/floor_lamp_0_visual0.obj"/>
    <mesh name="clutter/floor_lamp/0/visual1" content_type="model/obj" file="meshes/floor_lamp_0_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="clutter/side_table/2/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/2/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/side_table/3/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/3/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/bookshelf/2/visual0" content_type="model/obj" file="meshes/bookshelf_0_visual0.obj"/>
    <mesh name="clutter/bookshelf/2/visual1" content_type="model/obj" file="meshes/bookshelf_0_visual1.obj"/>
    <mesh name="obj/bed/2/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/2/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/2/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/side_table/4/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/4/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/side_table/5/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/5/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/rug/0/visual0" content_type="model/obj" file="meshes/rug_0_visual0.obj"/>
    <mesh name="clutter/rug/0/visual1" content_type="model/obj" file="meshes/rug_0_visual1.obj"/>
    <mesh name="clutter/wardrobe/1/visual0" content_type="model/obj" file="meshes/wardrobe_0_visual0.obj"/>
    <mesh name="clutter/wardrobe/1/visual1" content_type="model/obj" file="meshes/wardrobe_0_visual1.obj"/>
    <mesh name="obj/potted_plant/3/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/3/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="clutter/shelf/0/visual0" content_type="model/obj" file="meshes/shelf_0_visual0.obj"/>
    <mesh name="clutter/shelf/0/visual1" content_type="model/obj" file="meshes/shelf_0_visual1.obj"/>
    <mesh name="obj/potted_plant/4/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/4/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/0/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/0/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/0/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/vase/1/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/1/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/book/1/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/1/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/1/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/2/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/2/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/2/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/vase/2/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/book/3/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/3/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/3/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/potted_plant/5/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/5/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/vase/3/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/book/4/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/4/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/4/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/clock/0/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/0/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/cup/1/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/1/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/cup/2/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/2/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/bottle/1/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/1/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/1/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/vase/4/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/4/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/clock/1/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/1/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/1/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/bottle/2/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/2/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/2/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/bottle/3/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/3/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/3/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/bottle/4/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/4/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/4/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/book/5/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/5/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/1/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/1/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/1/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/cup/3/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/3/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/vase/5/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/book/6/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/6/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/7/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/7/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/clock/2/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/2/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/2/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/vase/6/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/6/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/vase/7/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/2/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/2/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/2/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/book/8/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/8/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/8/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/9/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/9/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/9/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/potted_plant/6/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/6/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/bottle/5/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/5/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/5/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/cup/4/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/4/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/cup/5/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/5/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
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
    <light name="struct/light0" castshadow="false" pos="5.425 5.025 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.376 0.35 0.308" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="5.425 5.025 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.376 0.35 0.308" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="2.7525 3.3855 0" quat="0 0 0 1">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="3.05311e-16 0 -2.16493e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.468 0.484 0.519 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="-1.94289e-16 0 -3.21965e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.571 0.477 0.242 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="4.26205e-18 0 -4.02456e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.084 0.085 0.096 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.4275 0.7364 0.265" pos="0 0 0.265" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.09 0.5764 0.1447" pos="-0.3375 0 0.6747" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.4275 0.08 0.055" pos="0 -0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.4275 0.08 0.055" pos="0 0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.5167 3.3855 0" quat="0 0 0 -1">
      <body name="clutter/coffee_table/0/root">
        <geom name="clutter/coffee_table/0/visual0" pos="0 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.651 0.483 0.308 1" mesh="clutter/coffee_table/0/visual0"/>
        <geom name="clutter/coffee_table/0/visual1" pos="0 0 -1.02696e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.814 0.82 0.831 1" mesh="clutter/coffee_table/0/visual1"/>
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
        <geom name="clutter/side_table/0/visual0" pos="0 0 -2.77556e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.323 0.216 0.139 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.694 0.549 0.299 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.2559 0.0125" pos="0 0 0.5208" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.02 0.2441" pos="0 0 0.2641" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.18 0.01" pos="0 0 0.01" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.27 3 0">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.292 0.294 0.311 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.858 0.856 0.855 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.07 0.08 0.101 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.8214 5.773 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/bookshelf/0/root">
        <geom name="clutter/bookshelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.329 0.22 0.137 1" mesh="clutter/bookshelf/0/visual0"/>
        <geom name="clutter/bookshelf/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.209 0.284 0.423 1" mesh="clutter/bookshelf/0/visual1"/>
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
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.666 0.359 0.223 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.22 0.441 0.177 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.65 2.843 0" quat="0.707107 0 0 0.707107">
      <body name="obj/dining_table/0/root">
        <geom name="obj/dining_table/0/visual0" pos="0 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.62 0.457 0.288 1" mesh="obj/dining_table/0/visual0"/>
        <geom name="obj/dining_table/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.741 0.748 0.784 1" mesh="obj/dining_table/0/visual1"/>
        <geom name="obj/dining_table/0/col0" size="0.4945 0.0325" pos="0 0 0.727" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col1" size="0.06 0.2722" pos="0 0 0.4222" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col2" size="0.28 0.075" pos="0 0 0.075" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.65 2.0967 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.456 0.29 0.173 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.26 0.347 0.501 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.65 3.5893 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.617 0.456 0.294 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.261 0.338 0.499 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.3963 2.843 0" quat="0 0 0 -1">
      <body name="obj/chair/2/root">
        <geom name="obj/chair/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.457 0.284 0.169 1" mesh="obj/chair/2/visual0"/>
        <geom name="obj/chair/2/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.339 0.338 0.36 1" mesh="obj/chair/2/visual1"/>
        <geom name="obj/chair/2/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.9037 2.843 0">
      <body name="obj/chair/3/root">
        <geom name="obj/chair/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.336 0.229 0.142 1" mesh="obj/chair/3/visual0"/>
        <geom name="obj/chair/3/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.672 0.606 0.52 1" mesh="obj/chair/3/visual1"/>
        <geom name="obj/chair/3/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.0822 0.227 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/bookshelf/1/root">
        <geom name="clutter/bookshelf/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.452 0.275 0.17 1" mesh="clutter/bookshelf/1/visual0"/>
        <geom name="clutter/bookshelf/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.577 0.663 0.548 1" mesh="clutter/bookshelf/1/visual1"/>
        <geom name="clutter/bookshelf/1/col0" size="0.157 0.01 0.9437" pos="0 -0.4227 0.9437" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/1/col1" size="0.157 0.01 0.9437" pos="0 0.4227 0.9437" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/1/col2" size="0.006 0.4327 0.9437" pos="-0.151 0 0.9437" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/1/col3" size="0.157 0.4327 0.035" pos="0 0 0.035" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/1/col4" size="0.157 0.4327 0.01" pos="0 0 1.8774" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/1/col5" size="0.1485 0.4327 0.01" pos="0.0035 0 0.5094" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/1/col6" size="0.1485 0.4327 0.01" pos="0.0035 0 0.9587" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/1/col7" size="0.1485 0.4327 0.01" pos="0.0035 0 1.4081" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.7224 0.3388 0">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.2 0.341 0.598 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.28 0.473 0.208 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.4485 0.4435 0" quat="0 0 0 1">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.892 0.869 0.822 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.063 0.063 0.075 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.47 1.415 0" quat="0 0 0 1">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.599 0.618 0.634 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.662 0.622 0.569 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.684 0.685 0.714 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.459 2.3098 0" quat="0 0 0 1">
      <body name="obj/oven/0/root">
        <geom name="obj/oven/0/visual0" pos="-3.98986e-17 8.47033e-21 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.82 0.788 0.745 1" mesh="obj/oven/0/visual0"/>
        <geom name="obj/oven/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.551 0.558 0.574 1" mesh="obj/oven/0/visual1"/>
        <geom name="obj/oven/0/col0" size="0.31 0.2962 0.4583" pos="-0.011 0 0.4583" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.43 3.3147 0">
      <body name="obj/counter/1/root">
        <geom name="obj/counter/1/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.782 0.725 0.611 1" mesh="obj/counter/1/visual0"/>
        <geom name="obj/counter/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.854 0.861 0.816 1" mesh="obj/counter/1/visual1"/>
        <geom name="obj/counter/1/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.288 0.292 0.305 1" mesh="obj/counter/1/visual2"/>
        <geom name="obj/counter/1/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.5962 4.3962 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.691 0.378 0.241 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.433 0.174 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.0503 8.025 0">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.602 0.438 0.282 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.91 0.899 0.873 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.463 0.489 0.517 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2638 8.7731 0">
      <body name="clutter/side_table/1/root">
        <geom name="clutter/side_table/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.761 0.608 0.417 1" mesh="clutter/side_table/1/visual0"/>
        <geom name="clutter/side_table/1/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.785 0.791 0.823 1" mesh="clutter/side_table/1/visual1"/>
        <geom name="clutter/side_table/1/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.3136 9.6831 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/wardrobe/0/root">
        <geom name="clutter/wardrobe/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.777 0.676 0.527 1" mesh="clutter/wardrobe/0/visual0"/>
        <geom name="clutter/wardrobe/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.581 0.651 0.553 1" mesh="clutter/wardrobe/0/visual1"/>
        <geom name="clutter/wardrobe/0/visual2" pos="-7.77156e-16 -4.16334e-17 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.079 0.089 1" mesh="clutter/wardrobe/0/visual2"/>
        <geom name="clutter/wardrobe/0/col0" size="0.2894 0.8257 1.0787" pos="-0.0075 0 1.0787" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.9038 7.8053 0" quat="0 0 0 1">
      <body name="clutter/dresser/0/root">
        <geom name="clutter/dresser/0/visual0" pos="-2.77556e-17 -1.15805e-23 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.346 0.23 0.145 1" mesh="clutter/dresser/0/visual0"/>
        <geom name="clutter/dresser/0/visual1" pos="-5.82867e-16 0 -1.27676e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.774 0.789 0.817 1" mesh="clutter/dresser/0/visual1"/>
        <geom name="clutter/dresser/0/col0" size="0.2137 0.5157 0.4409" pos="-0.0125 0 0.4409" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.275 9.775 0">
      <body name="clutter/floor_lamp/0/root">
        <geom name="clutter/floor_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.681 0.534 0.294 1" mesh="clutter/floor_lamp/0/visual0"/>
        <geom name="clutter/floor_lamp/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.91 0.904 0.886 1" mesh="clutter/floor_lamp/0/visual1"/>
        <geom name="clutter/floor_lamp/0/col0" size="0.14 0.015" pos="0 0 0.015" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/floor_lamp/0/col1" size="0.015 0.6224" pos="0 0 0.6524" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.4868 8.241 0" quat="0 0 0 1">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="2.77556e-16 1.13659e-17 -1.16573e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.995 1 0.966 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" pos="-4.23273e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.911 0.92 0.906 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/col0" size="0.2483 0.1839 0.22" pos="0.09 0 0.22" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.0975 0.205 0.2041" pos="-0.2458 0 0.5841" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.9913 9.67 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.922 0.905 0.892 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.389 0.367 0.348 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.744 0.749 0.774 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.3 8.9997 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.83 0.712 0.546 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.883 0.832 0.767 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.256 0.339 0.488 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.5519 9.7862 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/2/root">
        <geom name="clutter/side_table/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.434 0.268 0.163 1" mesh="clutter/side_table/2/visual0"/>
        <geom name="clutter/side_table/2/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.313 0.309 0.326 1" mesh="clutter/side_table/2/visual1"/>
        <geom name="clutter/side_table/2/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.0481 9.7862 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/3/root">
        <geom name="clutter/side_table/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.781 0.67 0.518 1" mesh="clutter/side_table/3/visual0"/>
        <geom name="clutter/side_table/3/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.797 0.808 0.819 1" mesh="clutter/side_table/3/visual1"/>
        <geom name="clutter/side_table/3/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/3/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/3/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/3/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/3/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.473 6.5044 0" quat="0 0 0 1">
      <body name="clutter/bookshelf/2/root">
        <geom name="clutter/bookshelf/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.618 0.453 0.285 1" mesh="clutter/bookshelf/2/visual0"/>
        <geom name="clutter/bookshelf/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.848 0.853 0.829 1" mesh="clutter/bookshelf/2/visual1"/>
        <geom name="clutter/bookshelf/2/col0" size="0.157 0.01 0.9437" pos="0 -0.4227 0.9437" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/2/col1" size="0.157 0.01 0.9437" pos="0 0.4227 0.9437" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/2/col2" size="0.006 0.4327 0.9437" pos="-0.151 0 0.9437" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/2/col3" size="0.157 0.4327 0.035" pos="0 0 0.035" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/2/col4" size="0.157 0.4327 0.01" pos="0 0 1.8774" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/2/col5" size="0.1485 0.4327 0.01" pos="0.0035 0 0.5094" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/2/col6" size="0.1485 0.4327 0.01" pos="0.0035 0 0.9587" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/2/col7" size="0.1485 0.4327 0.01" pos="0.0035 0 1.4081" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.768 8.025 0" quat="0 0 0 1">
      <body name="obj/bed/2/root">
        <geom name="obj/bed/2/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.682 0.499 0.317 1" mesh="obj/bed/2/visual0"/>
        <geom name="obj/bed/2/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.96 0.939 0.899 1" mesh="obj/bed/2/visual1"/>
        <geom name="obj/bed/2/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.53 0.226 0.187 1" mesh="obj/bed/2/visual2"/>
        <geom name="obj/bed/2/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/2/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.5862 9.0929 0" quat="0 0 0 -1">
      <body name="clutter/side_table/4/root">
        <geom name="clutter/side_table/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.633 0.458 0.296 1" mesh="clutter/side_table/4/visual0"/>
        <geom name="clutter/side_table/4/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.084 0.083 0.094 1" mesh="clutter/side_table/4/visual1"/>
        <geom name="clutter/side_table/4/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/4/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/4/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/4/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/4/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.5862 6.9571 0" quat="0 0 0 -1">
      <body name="clutter/side_table/5/root">
        <geom name="clutter/side_table/5/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.561 0.374 0.222 1" mesh="clutter/side_table/5/visual0"/>
        <geom name="clutter/side_table/5/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.293 0.3 0.317 1" mesh="clutter/side_table/5/visual1"/>
        <geom name="clutter/side_table/5/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/5/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/5/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/5/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/5/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.768 8.025 0" quat="0 0 0 1">
      <body name="clutter/rug/0/root">
        <geom name="clutter/rug/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.5 0.252 1" mesh="clutter/rug/0/visual0"/>
        <geom name="clutter/rug/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.58 0.253 0.212 1" mesh="clutter/rug/0/visual1"/>
      </body>
    </frame>
    <frame pos="8.3837 9.6813 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/wardrobe/1/root">
        <geom name="clutter/wardrobe/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.721 0.579 0.402 1" mesh="clutter/wardrobe/1/visual0"/>
        <geom name="clutter/wardrobe/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.721 0.567 0.309 1" mesh="clutter/wardrobe/1/visual1"/>
        <geom name="clutter/wardrobe/1/col0" size="0.2912 0.5148 1.0424" pos="-0.0075 0 1.0424" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.9238 7.7984 0">
      <body name="obj/potted_plant/3/root">
        <geom name="obj/potted_plant/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.199 0.344 0.598 1" mesh="obj/potted_plant/3/visual0"/>
        <geom name="obj/potted_plant/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.216 0.449 0.178 1" mesh="obj/potted_plant/3/visual1"/>
        <geom name="obj/potted_plant/3/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/3/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.6262 5.2774 0" quat="0 0 0 1">
      <body name="clutter/shelf/0/root">
        <geom name="clutter/shelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.318 0.345 0.371 1" mesh="clutter/shelf/0/visual0"/>
        <geom name="clutter/shelf/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.716 0.561 0.404 1" mesh="clutter/shelf/0/visual1"/>
        <geom name="clutter/shelf/0/col0" size="0.1538 0.0125 0.6658" pos="0 -0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col1" size="0.1538 0.0125 0.6658" pos="0 0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col2" size="0.1538 0.4876 0.05" pos="0 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col3" size="0.1538 0.4626 0.0125" pos="0 0 0.4897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col4" size="0.1538 0.4626 0.0125" pos="0 0 0.8918" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col5" size="0.1538 0.4626 0.0125" pos="0 0 1.319" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.0654 5.7024 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/potted_plant/4/root">
        <geom name="obj/potted_plant/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.193 0.329 0.571 1" mesh="obj/potted_plant/4/visual0"/>
        <geom name="obj/potted_plant/4/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.199 0.4 0.282 1" mesh="obj/potted_plant/4/visual1"/>
        <geom name="obj/potted_plant/4/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/4/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.5376 3.5025 0.4156" quat="0.75355 0 0 -0.65739">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.7 0.385 0.239 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.191 0.379 0.272 1" mesh="obj/vase/0/visual1"/>
        <geom name="obj/vase/0/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.6102 3.1364 0.4156" quat="0.365757 0 0 0.93071">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.321 0.179 0.106 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.149 0.197 0.319 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.882 0.837 0.745 1" mesh="obj/book/0/visual2"/>
        <geom name="obj/book/0/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.6773 3.7513 0.4156" quat="0.986138 0 0 -0.165929">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.746 0.405 0.256 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.362 0.204 0.102 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.8971 2.3968 0.5333" quat="0.997719 0 0 -0.0674986">
      <body name="clutter/table_lamp/0/root">
        <geom name="clutter/table_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.846 0.825 0.749 1" mesh="clutter/table_lamp/0/visual0"/>
        <geom name="clutter/table_lamp/0/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.832 0.8 0.753 1" mesh="clutter/table_lamp/0/visual1"/>
        <geom name="clutter/table_lamp/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.726 0.74 0.771 1" mesh="clutter/table_lamp/0/visual2"/>
        <geom name="clutter/table_lamp/0/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/0/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.9725 5.7863 0.07" quat="0.707105 0 0 -0.707108">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.704 0.75 0.774 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.954 0.934 0.839 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.835 0.856 0.884 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.5534 5.8159 0.5194" quat="0.707105 0 0 -0.707108">
      <body name="obj/vase/1/root">
        <geom name="obj/vase/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.561 0.24 0.189 1" mesh="obj/vase/1/visual0"/>
        <geom name="obj/vase/1/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.169 0.355 0.155 1" mesh="obj/vase/1/visual1"/>
        <geom name="obj/vase/1/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.6478 5.78 1.8874" quat="0.583958 0 0 0.811784">
      <body name="obj/book/1/root">
        <geom name="obj/book/1/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.156 0.209 0.332 1" mesh="obj/book/1/visual0"/>
        <geom name="obj/book/1/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.079 0.069 0.07 1" mesh="obj/book/1/visual1"/>
        <geom name="obj/book/1/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.938 0.915 0.813 1" mesh="obj/book/1/visual2"/>
        <geom name="obj/book/1/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.858 5.7833 0.9687" quat="0.707105 0 0 0.707108">
      <body name="obj/book/2/root">
        <geom name="obj/book/2/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.385 0.114 0.096 1" mesh="obj/book/2/visual0"/>
        <geom name="obj/book/2/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.633 0.105 0.105 1" mesh="obj/book/2/visual1"/>
        <geom name="obj/book/2/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.972 0.962 0.928 1" mesh="obj/book/2/visual2"/>
        <geom name="obj/book/2/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.94 2.5921 0.7595" quat="0.0308914 0 0 -0.999523">
      <body name="obj/vase/2/root">
        <geom name="obj/vase/2/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.186 0.184 0.208 1" mesh="obj/vase/2/visual0"/>
        <geom name="obj/vase/2/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.1806 0.2283 0.9687" quat="0.707105 0 0 0.707108">
      <body name="obj/book/3/root">
        <geom name="obj/book/3/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.577 0.344 0.191 1" mesh="obj/book/3/visual0"/>
        <geom name="obj/book/3/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.56 0.338 0.185 1" mesh="obj/book/3/visual1"/>
        <geom name="obj/book/3/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.895 0.899 0.873 1" mesh="obj/book/3/visual2"/>
        <geom name="obj/book/3/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.2165 0.2441 0.07" quat="0.707105 0 0 -0.707108">
      <body name="obj/potted_plant/5/root">
        <geom name="obj/potted_plant/5/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.184 0.184 0.208 1" mesh="obj/potted_plant/5/visual0"/>
        <geom name="obj/potted_plant/5/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.161 0.342 0.152 1" mesh="obj/potted_plant/5/visual1"/>
        <geom name="obj/potted_plant/5/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/5/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.9453 0.1845 0.5194" quat="0.707105 0 0 0.707108">
      <body name="obj/vase/3/root">
        <geom name="obj/vase/3/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.696 0.378 0.239 1" mesh="obj/vase/3/visual0"/>
        <geom name="obj/vase/3/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.9777 0.1994 0.9687" quat="0.707105 0 0 0.707108">
      <body name="obj/book/4/root">
        <geom name="obj/book/4/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.077 0.066 0.066 1" mesh="obj/book/4/visual0"/>
        <geom name="obj/book/4/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.581 0.349 0.189 1" mesh="obj/book/4/visual1"/>
        <geom name="obj/book/4/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.926 0.875 0.792 1" mesh="obj/book/4/visual2"/>
        <geom name="obj/book/4/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.8477 0.2602 1.4181" quat="0.707105 0 0 -0.707108">
      <body name="obj/clock/0/root">
        <geom name="obj/clock/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.752 0.59 0.412 1" mesh="obj/clock/0/visual0"/>
        <geom name="obj/clock/0/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.995 0.959 0.942 1" mesh="obj/clock/0/visual1"/>
        <geom name="obj/clock/0/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.799 0.811 1" mesh="obj/clock/0/visual2"/>
        <geom name="obj/clock/0/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.9678 0.162 0.07" quat="0.707105 0 0 0.707108">
      <body name="obj/cup/1/root">
        <geom name="obj/cup/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.658 0.363 0.23 1" mesh="obj/cup/1/visual0"/>
        <geom name="obj/cup/1/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.182 0.101 0.05 1" mesh="obj/cup/1/visual1"/>
        <geom name="obj/cup/1/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.2118 0.202 0.5194" quat="0.707105 0 0 -0.707108">
      <body name="obj/cup/2/root">
        <geom name="obj/cup/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.977 0.967 0.934 1" mesh="obj/cup/2/visual0"/>
        <geom name="obj/cup/2/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.242 0.136 0.068 1" mesh="obj/cup/2/visual1"/>
        <geom name="obj/cup/2/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.7404 0.2207 0.9687" quat="0.707105 0 0 0.707108">
      <body name="obj/bottle/1/root">
        <geom name="obj/bottle/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.715 0.772 0.795 1" mesh="obj/bottle/1/visual0"/>
        <geom name="obj/bottle/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.86 0.813 0.725 1" mesh="obj/bottle/1/visual1"/>
        <geom name="obj/bottle/1/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.079 0.09 1" mesh="obj/bottle/1/visual2"/>
        <geom name="obj/bottle/1/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.1308 0.1864 1.8874" quat="0.741529 0 0 0.670921">
      <body name="obj/vase/4/root">
        <geom name="obj/vase/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.305 0.457 0.377 1" mesh="obj/vase/4/visual0"/>
        <geom name="obj/vase/4/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.208 0.426 0.291 1" mesh="obj/vase/4/visual1"/>
        <geom name="obj/vase/4/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.19 0.2091 1.4181" quat="0.707105 0 0 -0.707108">
      <body name="obj/clock/1/root">
        <geom name="obj/clock/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.846 0.717 0.573 1" mesh="obj/clock/1/visual0"/>
        <geom name="obj/clock/1/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.929 0.827 1" mesh="obj/clock/1/visual1"/>
        <geom name="obj/clock/1/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.285 0.284 0.302 1" mesh="obj/clock/1/visual2"/>
        <geom name="obj/clock/1/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.2974 1.1922 0.8879" quat="0.186105 0 0 -0.98253">
      <body name="obj/bottle/2/root">
        <geom name="obj/bottle/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.758 0.811 0.828 1" mesh="obj/bottle/2/visual0"/>
        <geom name="obj/bottle/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.917 0.889 0.806 1" mesh="obj/bottle/2/visual1"/>
        <geom name="obj/bottle/2/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.308 0.307 0.324 1" mesh="obj/bottle/2/visual2"/>
        <geom name="obj/bottle/2/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.5307 3.4905 0.8879" quat="0.569787 0 0 0.821793">
      <body name="obj/bottle/3/root">
        <geom name="obj/bottle/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.153 0.402 0.203 1" mesh="obj/bottle/3/visual0"/>
        <geom name="obj/bottle/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.99 0.942 0.871 1" mesh="obj/bottle/3/visual1"/>
        <geom name="obj/bottle/3/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.285 0.287 0.306 1" mesh="obj/bottle/3/visual2"/>
        <geom name="obj/bottle/3/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.4459 3.1286 0.8879" quat="0.442869 0 0 0.896586">
      <body name="obj/bottle/4/root">
        <geom name="obj/bottle/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.148 0.252 0.446 1" mesh="obj/bottle/4/visual0"/>
        <geom name="obj/bottle/4/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.918 0.893 0.863 1" mesh="obj/bottle/4/visual1"/>
        <geom name="obj/bottle/4/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.079 0.079 0.09 1" mesh="obj/bottle/4/visual2"/>
        <geom name="obj/bottle/4/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2473 8.7648 0.5462" quat="0.129531 0 0 -0.991575">
      <body name="obj/book/5/root">
        <geom name="obj/book/5/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.149 0.351 0.196 1" mesh="obj/book/5/visual0"/>
        <geom name="obj/book/5/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.899 0.86 0.778 1" mesh="obj/book/5/visual1"/>
        <geom name="obj/book/5/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.9066 7.9192 0.8817" quat="0.520807 0 0 0.853674">
      <body name="clutter/table_lamp/1/root">
        <geom name="clutter/table_lamp/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.865 0.84 0.762 1" mesh="clutter/table_lamp/1/visual0"/>
        <geom name="clutter/table_lamp/1/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.815 0.854 0.874 1" mesh="clutter/table_lamp/1/visual1"/>
        <geom name="clutter/table_lamp/1/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.72 0.57 0.308 1" mesh="clutter/table_lamp/1/visual2"/>
        <geom name="clutter/table_lamp/1/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/1/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.9394 7.6485 0.8817" quat="0.601595 0 0 0.798801">
      <body name="obj/cup/3/root">
        <geom name="obj/cup/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.581 0.238 0.19 1" mesh="obj/cup/3/visual0"/>
        <geom name="obj/cup/3/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.347 0.201 0.099 1" mesh="obj/cup/3/visual1"/>
        <geom name="obj/cup/3/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.491 9.7539 0.5462" quat="0.895986 0 0 -0.444083">
      <body name="obj/vase/5/root">
        <geom name="obj/vase/5/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.951 0.942 0.94 1" mesh="obj/vase/5/visual0"/>
        <geom name="obj/vase/5/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.0345 9.7819 0.5462" quat="0.99294 0 0 -0.11862">
      <body name="obj/book/6/root">
        <geom name="obj/book/6/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.152 0.205 0.32 1" mesh="obj/book/6/visual0"/>
        <geom name="obj/book/6/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.929 0.88 0.779 1" mesh="obj/book/6/visual1"/>
        <geom name="obj/book/6/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.4433 6.4545 0.9687">
      <body name="obj/book/7/root">
        <geom name="obj/book/7/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.076 0.067 0.065 1" mesh="obj/book/7/visual0"/>
        <geom name="obj/book/7/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.957 0.948 0.93 1" mesh="obj/book/7/visual1"/>
        <geom name="obj/book/7/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.4753 6.7083 1.8874" quat="0.19847 0 0 -0.980107">
      <body name="obj/clock/2/root">
        <geom name="obj/clock/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.758 0.592 0.411 1" mesh="obj/clock/2/visual0"/>
        <geom name="obj/clock/2/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.922 0.899 0.811 1" mesh="obj/clock/2/visual1"/>
        <geom name="obj/clock/2/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.84 0.843 0.859 1" mesh="obj/clock/2/visual2"/>
        <geom name="obj/clock/2/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.493 6.4024 0.5194">
      <body name="obj/vase/6/root">
        <geom name="obj/vase/6/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.811 0.793 0.73 1" mesh="obj/vase/6/visual0"/>
        <geom name="obj/vase/6/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.201 0.409 0.282 1" mesh="obj/vase/6/visual1"/>
        <geom name="obj/vase/6/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.4729 6.1906 0.5194" quat="-3.67321e-06 0 0 -1">
      <body name="obj/vase/7/root">
        <geom name="obj/vase/7/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.904 0.917 0.886 1" mesh="obj/vase/7/visual0"/>
        <geom name="obj/vase/7/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.5867 6.9533 0.5462" quat="0.0832997 0 0 -0.996525">
      <body name="clutter/table_lamp/2/root">
        <geom name="clutter/table_lamp/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.901 0.887 0.872 1" mesh="clutter/table_lamp/2/visual0"/>
        <geom name="clutter/table_lamp/2/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.852 0.821 0.731 1" mesh="clutter/table_lamp/2/visual1"/>
        <geom name="clutter/table_lamp/2/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.081 0.081 0.093 1" mesh="clutter/table_lamp/2/visual2"/>
        <geom name="clutter/table_lamp/2/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/2/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.5727 6.917 0.1" quat="-3.67321e-06 0 0 -1">
      <body name="obj/book/8/root">
        <geom name="obj/book/8/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.573 0.345 0.187 1" mesh="obj/book/8/visual0"/>
        <geom name="obj/book/8/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.15 0.197 0.32 1" mesh="obj/book/8/visual1"/>
        <geom name="obj/book/8/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.869 0.836 0.733 1" mesh="obj/book/8/visual2"/>
        <geom name="obj/book/8/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.6105 5.3101 0.5022">
      <body name="obj/book/9/root">
        <geom name="obj/book/9/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.593 0.098 0.098 1" mesh="obj/book/9/visual0"/>
        <geom name="obj/book/9/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.155 0.21 0.333 1" mesh="obj/book/9/visual1"/>
        <geom name="obj/book/9/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.967 0.945 0.852 1" mesh="obj/book/9/visual2"/>
        <geom name="obj/book/9/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.6429 5.0873 1.3315" quat="0.00184633 0 0 -0.999998">
      <body name="obj/potted_plant/6/root">
        <geom name="obj/potted_plant/6/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.817 0.796 0.733 1" mesh="obj/potted_plant/6/visual0"/>
        <geom name="obj/potted_plant/6/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.197 0.398 0.277 1" mesh="obj/potted_plant/6/visual1"/>
        <geom name="obj/potted_plant/6/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/6/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.6159 5.6846 0.9043" quat="-3.67321e-06 0 0 -1">
      <body name="obj/bottle/5/root">
        <geom name="obj/bottle/5/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.142 0.238 0.421 1" mesh="obj/bottle/5/visual0"/>
        <geom name="obj/bottle/5/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.895 0.875 0.764 1" mesh="obj/bottle/5/visual1"/>
        <geom name="obj/bottle/5/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.741 0.584 0.314 1" mesh="obj/bottle/5/visual2"/>
        <geom name="obj/bottle/5/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.6498 5.488 0.5022">
      <body name="obj/cup/4/root">
        <geom name="obj/cup/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.19 0.334 0.574 1" mesh="obj/cup/4/visual0"/>
        <geom name="obj/cup/4/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.182 0.101 0.05 1" mesh="obj/cup/4/visual1"/>
        <geom name="obj/cup/4/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.6263 5.1634 0.9043" quat="-3.67321e-06 0 0 -1">
      <body name="obj/cup/5/root">
        <geom name="obj/cup/5/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.697 0.377 0.235 1" mesh="obj/cup/5/visual0"/>
        <geom name="obj/cup/5/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.175 0.099 0.049 1" mesh="obj/cup/5/visual1"/>
        <geom name="obj/cup/5/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
