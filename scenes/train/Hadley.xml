<mujoco model="Hadley">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.329 0.306 0.269" diffuse="0.284 0.284 0.284" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="clutter/coffee_table/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="clutter/bookshelf/0/main"/>
    <default class="obj/dining_table/0/main"/>
    <default class="obj/chair/2/main"/>
    <default class="obj/chair/3/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="clutter/wardrobe/0/main"/>
    <default class="obj/tv/1/main"/>
    <default class="clutter/floor_lamp/0/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/bottle/1/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/cup/0/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="wood_0" file="wood_0.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_0" file="tiles_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_1" file="tiles_1.png"/>
    <material name="struct/room0/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.928 0.812 0.638 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.703 0.773 0.848 1"/>
    <material name="struct/room1/floor" texture="tiles_0" texrepeat="0.833333 0.833333" texuniform="true" specular="0.1" shininess="0.2" rgba="0.695 0.739 0.745 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.921 0.895 0.775 1"/>
    <material name="struct/room2/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.814 0.768 0.718 1"/>
    <material name="struct/room2/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.826 0.87 0.91 1"/>
    <material name="struct/room3/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.983 0.968 0.936 1"/>
    <material name="struct/room3/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.866 0.86 0.94 1"/>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 4.8 0 0 4.8 0 2.5 4.8 0.05 0 4.8 0.05 2.5 -0.05 4.45 0 -0.05 4.45 2.5 -0.05 4.5 0 -0.05 4.5 2.5 1.47 4.45 0 1.47 4.45 2.5 1.47 4.5 0 1.47 4.5 2.5 2.37 4.45 0 2.37 4.45 2.5 2.37 4.5 0 2.37 4.5 2.5 3.2 4.45 0 3.2 4.45 2.5 3.2 4.5 0 3.2 4.5 2.5 1.42 4.45 2.1 1.42 4.45 2.5 1.42 4.5 2.1 1.42 4.5 2.5 2.42 4.45 2.1 2.42 4.45 2.5 2.42 4.5 2.1 2.42 4.5 2.5 3.1 4.45 0 3.1 4.45 2.5 3.1 4.5 0 3.1 4.5 2.5 3.5 4.45 0 3.5 4.45 2.5 3.5 4.5 0 3.5 4.5 2.5 4.4 4.45 0 4.4 4.45 2.5 4.4 4.5 0 4.4 4.5 2.5 4.8 4.45 0 4.8 4.45 2.5 4.8 4.5 0 4.8 4.5 2.5 3.45 4.45 2.1 3.45 4.45 2.5 3.45 4.5 2.1 3.45 4.5 2.5 4.45 4.45 2.1 4.45 4.45 2.5 4.45 4.5 2.1 4.45 4.5 2.5 0 -0.05 0 0 -0.05 2.5 0 4.55 0 0 4.55 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 4.55 0 0.05 4.55 2.5 4.7 -0.05 0 4.7 -0.05 2.5 4.7 0.3 0 4.7 0.3 2.5 4.75 -0.05 0 4.75 -0.05 2.5 4.75 0.3 0 4.75 0.3 2.5 4.7 4.2 0 4.7 4.2 2.5 4.7 4.55 0 4.7 4.55 2.5 4.75 4.2 0 4.75 4.2 2.5 4.75 4.55 0 4.75 4.55 2.5" texcoord="-0.025 0 -0.025 1.25 0 0 0 1.25 2.4 0 2.4 1.25 2.425 0 2.425 1.25 2.2 0 2.2 1.25 2.225 0 2.225 1.25 2.96 0 2.96 1.25 2.985 0 2.985 1.25 3.41 0 3.41 1.25 3.435 0 3.435 1.25 3.825 0 3.825 1.25 3.85 0 3.85 1.25 2.935 1.05 2.935 1.25 2.96 1.05 2.96 1.25 3.435 1.05 3.435 1.25 3.46 1.05 3.46 1.25 3.775 0 3.775 1.25 3.8 0 3.8 1.25 3.975 0 3.975 1.25 4 0 4 1.25 4.425 0 4.425 1.25 4.45 0 4.45 1.25 4.625 0 4.625 1.25 4.65 0 4.65 1.25 3.95 1.05 3.95 1.25 3.975 1.05 3.975 1.25 4.45 1.05 4.45 1.25 4.475 1.05 4.475 1.25 -0.025 0 -0.025 1.25 2.275 0 2.275 1.25 0 0 0 1.25 2.3 0 2.3 1.25 2.325 0 2.325 1.25 2.5 0 2.5 1.25 2.35 0 2.35 1.25 2.525 0 2.525 1.25 4.45 0 4.45 1.25 4.625 0 4.625 1.25 4.475 0 4.475 1.25 4.65 0 4.65 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78"/>
    <mesh name="struct/room1/walls" vertex="4.7 0 0 4.7 0 2.5 4.7 0.05 0 4.7 0.05 2.5 7.2 0 0 7.2 0 2.5 7.2 0.05 0 7.2 0.05 2.5 4.7 4.45 0 4.7 4.45 2.5 4.7 4.5 0 4.7 4.5 2.5 4.9 4.45 0 4.9 4.45 2.5 4.9 4.5 0 4.9 4.5 2.5 4.8 4.45 0 4.8 4.45 2.5 4.8 4.5 0 4.8 4.5 2.5 7.2 4.45 0 7.2 4.45 2.5 7.2 4.5 0 7.2 4.5 2.5 4.75 -0.05 0 4.75 -0.05 2.5 4.75 0.3 0 4.75 0.3 2.5 4.8 -0.05 0 4.8 -0.05 2.5 4.8 0.3 0 4.8 0.3 2.5 4.75 4.2 0 4.75 4.2 2.5 4.75 4.55 0 4.75 4.55 2.5 4.8 4.2 0 4.8 4.2 2.5 4.8 4.55 0 4.8 4.55 2.5 7.1 -0.05 0 7.1 -0.05 2.5 7.1 4.55 0 7.1 4.55 2.5 7.15 -0.05 0 7.15 -0.05 2.5 7.15 4.55 0 7.15 4.55 2.5" texcoord="2.35 0 2.35 1.25 2.375 0 2.375 1.25 3.6 0 3.6 1.25 3.625 0 3.625 1.25 4.575 0 4.575 1.25 4.6 0 4.6 1.25 4.675 0 4.675 1.25 4.7 0 4.7 1.25 4.625 0 4.625 1.25 4.65 0 4.65 1.25 5.825 0 5.825 1.25 5.85 0 5.85 1.25 2.35 0 2.35 1.25 2.525 0 2.525 1.25 2.375 0 2.375 1.25 2.55 0 2.55 1.25 4.475 0 4.475 1.25 4.65 0 4.65 1.25 4.5 0 4.5 1.25 4.675 0 4.675 1.25 3.525 0 3.525 1.25 5.825 0 5.825 1.25 3.55 0 3.55 1.25 5.85 0 5.85 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="-0.05 4.5 0 -0.05 4.5 2.5 -0.05 4.55 0 -0.05 4.55 2.5 1.47 4.5 0 1.47 4.5 2.5 1.47 4.55 0 1.47 4.55 2.5 2.37 4.5 0 2.37 4.5 2.5 2.37 4.55 0 2.37 4.55 2.5 3.2 4.5 0 3.2 4.5 2.5 3.2 4.55 0 3.2 4.55 2.5 1.42 4.5 2.1 1.42 4.5 2.5 1.42 4.55 2.1 1.42 4.55 2.5 2.42 4.5 2.1 2.42 4.5 2.5 2.42 4.55 2.1 2.42 4.55 2.5 -0.05 7.7 0 -0.05 7.7 2.5 -0.05 7.75 0 -0.05 7.75 2.5 3.2 7.7 0 3.2 7.7 2.5 3.2 7.75 0 3.2 7.75 2.5 0 4.45 0 0 4.45 2.5 0 7.8 0 0 7.8 2.5 0.05 4.45 0 0.05 4.45 2.5 0.05 7.8 0 0.05 7.8 2.5 3.1 4.45 0 3.1 4.45 2.5 3.1 7.8 0 3.1 7.8 2.5 3.15 4.45 0 3.15 4.45 2.5 3.15 7.8 0 3.15 7.8 2.5" texcoord="2.225 0 2.225 1.25 2.25 0 2.25 1.25 2.985 0 2.985 1.25 3.01 0 3.01 1.25 3.435 0 3.435 1.25 3.46 0 3.46 1.25 3.85 0 3.85 1.25 3.875 0 3.875 1.25 2.96 1.05 2.96 1.25 2.985 1.05 2.985 1.25 3.46 1.05 3.46 1.25 3.485 1.05 3.485 1.25 3.825 0 3.825 1.25 3.85 0 3.85 1.25 5.45 0 5.45 1.25 5.475 0 5.475 1.25 2.225 0 2.225 1.25 3.9 0 3.9 1.25 2.25 0 2.25 1.25 3.925 0 3.925 1.25 3.775 0 3.775 1.25 5.45 0 5.45 1.25 3.8 0 3.8 1.25 5.475 0 5.475 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="3.1 4.5 0 3.1 4.5 2.5 3.1 4.55 0 3.1 4.55 2.5 3.5 4.5 0 3.5 4.5 2.5 3.5 4.55 0 3.5 4.55 2.5 4.4 4.5 0 4.4 4.5 2.5 4.4 4.55 0 4.4 4.55 2.5 4.8 4.5 0 4.8 4.5 2.5 4.8 4.55 0 4.8 4.55 2.5 3.45 4.5 2.1 3.45 4.5 2.5 3.45 4.55 2.1 3.45 4.55 2.5 4.45 4.5 2.1 4.45 4.5 2.5 4.45 4.55 2.1 4.45 4.55 2.5 4.7 4.5 0 4.7 4.5 2.5 4.7 4.55 0 4.7 4.55 2.5 4.9 4.5 0 4.9 4.5 2.5 4.9 4.55 0 4.9 4.55 2.5 3.1 7.7 0 3.1 7.7 2.5 3.1 7.75 0 3.1 7.75 2.5 4.9 7.7 0 4.9 7.7 2.5 4.9 7.75 0 4.9 7.75 2.5 3.15 4.45 0 3.15 4.45 2.5 3.15 7.8 0 3.15 7.8 2.5 3.2 4.45 0 3.2 4.45 2.5 3.2 7.8 0 3.2 7.8 2.5 4.8 4.45 0 4.8 4.45 2.5 4.8 7.8 0 4.8 7.8 2.5 4.85 4.45 0 4.85 4.45 2.5 4.85 7.8 0 4.85 7.8 2.5" texcoord="3.8 0 3.8 1.25 3.825 0 3.825 1.25 4 0 4 1.25 4.025 0 4.025 1.25 4.45 0 4.45 1.25 4.475 0 4.475 1.25 4.65 0 4.65 1.25 4.675 0 4.675 1.25 3.975 1.05 3.975 1.25 4 1.05 4 1.25 4.475 1.05 4.475 1.25 4.5 1.05 4.5 1.25 4.6 0 4.6 1.25 4.625 0 4.625 1.25 4.7 0 4.7 1.25 4.725 0 4.725 1.25 5.4 0 5.4 1.25 5.425 0 5.425 1.25 6.3 0 6.3 1.25 6.325 0 6.325 1.25 3.8 0 3.8 1.25 5.475 0 5.475 1.25 3.825 0 3.825 1.25 5.5 0 5.5 1.25 4.625 0 4.625 1.25 6.3 0 6.3 1.25 4.65 0 4.65 1.25 6.325 0 6.325 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 4.8 -0.05 0 4.8 -0.05 2.5 4.8 0 0 4.8 0 2.5 4.7 -0.05 0 4.7 -0.05 2.5 4.7 0 0 4.7 0 2.5 7.2 -0.05 0 7.2 -0.05 2.5 7.2 0 0 7.2 0 2.5 4.8 4.5 0 4.8 4.5 2.5 4.8 4.55 0 4.8 4.55 2.5 7.2 4.5 0 7.2 4.5 2.5 7.2 4.55 0 7.2 4.55 2.5 -0.05 7.75 0 -0.05 7.75 2.5 -0.05 7.8 0 -0.05 7.8 2.5 3.2 7.75 0 3.2 7.75 2.5 3.2 7.8 0 3.2 7.8 2.5 3.1 7.75 0 3.1 7.75 2.5 3.1 7.8 0 3.1 7.8 2.5 4.9 7.75 0 4.9 7.75 2.5 4.9 7.8 0 4.9 7.8 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 4.55 0 -0.05 4.55 2.5 0 -0.05 0 0 -0.05 2.5 0 4.55 0 0 4.55 2.5 -0.05 4.45 0 -0.05 4.45 2.5 -0.05 7.8 0 -0.05 7.8 2.5 0 4.45 0 0 4.45 2.5 0 7.8 0 0 7.8 2.5 4.85 4.45 0 4.85 4.45 2.5 4.85 7.8 0 4.85 7.8 2.5 4.9 4.45 0 4.9 4.45 2.5 4.9 7.8 0 4.9 7.8 2.5 7.15 -0.05 0 7.15 -0.05 2.5 7.15 4.55 0 7.15 4.55 2.5 7.2 -0.05 0 7.2 -0.05 2.5 7.2 4.55 0 7.2 4.55 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="clutter/coffee_table/0/visual0" content_type="model/obj" file="meshes/coffee_table_0_visual0.obj"/>
    <mesh name="clutter/coffee_table/0/visual1" content_type="model/obj" file="meshes/coffee_table_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/1/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="clutter/bookshelf/0/visual0" content_type="model/obj" file="meshes/bookshelf_0_visual0.obj"/>
    <mesh name="clutter/bookshelf/0/visual1" content_type="model/obj" file="meshes/bookshelf_0_visual1.obj"/>
    <mesh name="obj/dining_table/0/visual0" content_type="model/obj" file="meshes/dining_table_1_visual0.obj"/>
    <mesh name="obj/dining_table/0/visual1" content_type="model/obj" file="meshes/dining_table_1_visual1.obj"/>
    <mesh name="obj/chair/2/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/2/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/3/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/3/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/wardrobe/0/visual0" content_type="model/obj" file="meshes/wardrobe_0_visual0.obj"/>
    <mesh name="clutter/wardrobe/0/visual1" content_type="model/obj" file="meshes/wardrobe_0_visual1.obj"/>
    <mesh name="obj/tv/1/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/1/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/1/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="clutter/floor_lamp/0/visual0" content_type="model/obj" file="meshes/floor_lamp_0_visual0.obj"/>
    <mesh name="clutter/floor_lamp/0/visual1" content_type="model/obj" file="meshes/floor_lamp_0_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/bottle/1/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/1/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/1/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/0/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/0/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="4.575 4.875 0.1" pos="3.575 3.875 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="3.625 3.925 0.025" pos="3.575 3.875 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="2.425 0.05 1.25" pos="2.375 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.25 0.05 1.25" pos="5.95 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="0.76 0.05 1.25" pos="0.71 4.5 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="0.415 0.05 1.25" pos="2.785 4.5 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.2 0.05 1.25" pos="3.3 4.5 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.2 0.05 1.25" pos="4.6 4.5 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.1 0.05 1.25" pos="4.8 4.5 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="1.2 0.05 1.25" pos="6 4.5 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="1.625 0.05 1.25" pos="1.575 7.75 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.9 0.05 1.25" pos="4 7.75 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.05 2.3 1.25" pos="0 2.25 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.05 1.675 1.25" pos="0 6.125 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 1.675 1.25" pos="3.15 6.125 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 0.175 1.25" pos="4.75 0.125 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 0.175 1.25" pos="4.75 4.375 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 1.675 1.25" pos="4.85 6.125 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 2.3 1.25" pos="7.15 2.25 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="2.375 2.25 0.005" pos="2.375 2.25 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-1.22125e-14 -1.42109e-14 -8.43769e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.703 0.773 0.848 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.2 2.25 0.005" pos="5.95 2.25 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-3.55271e-14 -1.33227e-14 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.921 0.895 0.775 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.575 1.625 0.005" pos="1.575 6.125 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-1.04361e-14 -4.08562e-14 -8.43769e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.826 0.87 0.91 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="0.85 1.625 0.005" pos="4 6.125 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-1.59872e-14 -2.4869e-14 -5.10703e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.866 0.86 0.94 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/exterior/walls" pos="-1.82077e-14 -2.04281e-14 -7.54952e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="3.575 3.875 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.362 0.337 0.297" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="3.575 3.875 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.362 0.337 0.297" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="1.6679 0.4975 0" quat="0.707107 0 0 0.707107">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="3.05311e-16 0 -2.16493e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.346 0.343 0.364 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="-1.94289e-16 0 -3.21965e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.589 0.492 0.251 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="4.26205e-18 0 -4.02456e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.667 0.517 0.287 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.4275 0.7364 0.265" pos="0 0 0.265" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.09 0.5764 0.1447" pos="-0.3375 0 0.6747" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.4275 0.08 0.055" pos="0 -0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.4275 0.08 0.055" pos="0 0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.6679 1.7333 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/coffee_table/0/root">
        <geom name="clutter/coffee_table/0/visual0" pos="0 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.465 0.287 0.173 1" mesh="clutter/coffee_table/0/visual0"/>
        <geom name="clutter/coffee_table/0/visual1" pos="0 0 -1.02696e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.683 0.539 0.292 1" mesh="clutter/coffee_table/0/visual1"/>
        <geom name="clutter/coffee_table/0/col0" size="0.3083 0.5578 0.015" pos="0 0 0.4006" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col1" size="0.2683 0.5178 0.01" pos="0 0 0.11" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col2" size="0.0225 0.0225 0.1928" pos="-0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col3" size="0.0225 0.0225 0.1928" pos="-0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col4" size="0.0225 0.0225 0.1928" pos="0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col5" size="0.0225 0.0225 0.1928" pos="0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2863 2.4768 0">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.842 0.717 0.563 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.218 0.214 0.234 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.095 0.103 0.144 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.516 4.0509 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.312 0.436 0.328 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.337 0.474 0.368 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.312 0.208 0.134 1" mesh="obj/chair/0/visual2"/>
        <geom name="obj/chair/0/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.6086 0.4491 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.452 0.481 0.508 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.51 0.523 0.568 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.791 0.674 0.532 1" mesh="obj/chair/1/visual2"/>
        <geom name="obj/chair/1/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.227 0.8947 0">
      <body name="clutter/bookshelf/0/root">
        <geom name="clutter/bookshelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.806 0.683 0.532 1" mesh="clutter/bookshelf/0/visual0"/>
        <geom name="clutter/bookshelf/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.299 0.334 0.363 1" mesh="clutter/bookshelf/0/visual1"/>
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
    <frame pos="2.8265 3.1647 0">
      <body name="obj/dining_table/0/root">
        <geom name="obj/dining_table/0/visual0" pos="0 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.623 0.452 0.288 1" mesh="obj/dining_table/0/visual0"/>
        <geom name="obj/dining_table/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.305 0.303 0.325 1" mesh="obj/dining_table/0/visual1"/>
        <geom name="obj/dining_table/0/col0" size="0.4945 0.0325" pos="0 0 0.727" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col1" size="0.06 0.2722" pos="0 0 0.4222" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col2" size="0.28 0.075" pos="0 0 0.075" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.0802 3.1647 0">
      <body name="obj/chair/2/root">
        <geom name="obj/chair/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.79 0.629 0.441 1" mesh="obj/chair/2/visual0"/>
        <geom name="obj/chair/2/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.315 0.441 0.328 1" mesh="obj/chair/2/visual1"/>
        <geom name="obj/chair/2/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.5728 3.1647 0" quat="0 0 0 -1">
      <body name="obj/chair/3/root">
        <geom name="obj/chair/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.781 0.623 0.431 1" mesh="obj/chair/3/visual0"/>
        <geom name="obj/chair/3/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.549 0.237 0.197 1" mesh="obj/chair/3/visual1"/>
        <geom name="obj/chair/3/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.7485 2.222 0" quat="0 0 0 1">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.874 0.862 0.801 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.227 0.227 0.246 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.77 3.1935 0" quat="0 0 0 1">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.874 0.856 0.846 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.21 0.206 0.22 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.807 0.819 0.835 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.0997 6.125 0" quat="0 0 0 1">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.529 0.355 0.212 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.797 0.808 0.831 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.427 0.448 0.482 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.8862 6.8731 0" quat="0 0 0 -1">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.48 0.293 0.182 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.687 0.677 0.714 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.6948 7.3813 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/wardrobe/0/root">
        <geom name="clutter/wardrobe/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.453 0.283 0.17 1" mesh="clutter/wardrobe/0/visual0"/>
        <geom name="clutter/wardrobe/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.078 0.078 0.089 1" mesh="clutter/wardrobe/0/visual1"/>
        <geom name="clutter/wardrobe/0/col0" size="0.2912 0.5148 1.0424" pos="-0.0075 0 1.0424" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.27 5.9371 0">
      <body name="obj/tv/1/root">
        <geom name="obj/tv/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.078 0.078 0.088 1" mesh="obj/tv/1/visual0"/>
        <geom name="obj/tv/1/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.881 0.871 0.861 1" mesh="obj/tv/1/visual1"/>
        <geom name="obj/tv/1/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.106 0.114 0.158 1" mesh="obj/tv/1/visual2"/>
        <geom name="obj/tv/1/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/1/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/1/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.875 4.775 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/floor_lamp/0/root">
        <geom name="clutter/floor_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.286 0.285 0.305 1" mesh="clutter/floor_lamp/0/visual0"/>
        <geom name="clutter/floor_lamp/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.912 0.912 0.877 1" mesh="clutter/floor_lamp/0/visual1"/>
        <geom name="clutter/floor_lamp/0/col0" size="0.14 0.015" pos="0 0 0.015" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/floor_lamp/0/col1" size="0.015 0.6224" pos="0 0 0.6524" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.4368 7.1873 0" quat="0 0 0 1">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="2.77556e-16 1.13659e-17 -1.16573e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.92 0.92 0.939 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" pos="-4.23273e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.918 0.928 0.949 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/col0" size="0.2483 0.1839 0.22" pos="0.09 0 0.22" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.0975 0.205 0.2041" pos="-0.2458 0 0.5841" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.47 5.9907 0" quat="0 0 0 1">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.288 0.313 0.34 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.675 0.635 0.568 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.67 0.527 0.29 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.8515 1.6348 0.4156" quat="0.75601 0 0 -0.65456">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.144 0.235 0.424 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.942 0.906 0.803 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.294 0.297 0.315 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.234 0.9541 1.8874" quat="0.998834 0 0 0.0482812">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.575 0.239 0.192 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.284 0.472 0.207 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2269 0.6627 1.4181" quat="-3.67321e-06 0 0 -1">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.925 0.924 0.909 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.176 0.368 0.165 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2437 0.9655 0.07" quat="-3.67321e-06 0 0 -1">
      <body name="obj/bottle/1/root">
        <geom name="obj/bottle/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.377 0.212 0.076 1" mesh="obj/bottle/1/visual0"/>
        <geom name="obj/bottle/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="1 0.996 0.974 1" mesh="obj/bottle/1/visual1"/>
        <geom name="obj/bottle/1/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.288 0.286 0.308 1" mesh="obj/bottle/1/visual2"/>
        <geom name="obj/bottle/1/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.256 0.6301 0.5194" quat="-3.67321e-06 0 0 -1">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.185 0.186 0.21 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.17 0.355 0.16 1" mesh="obj/vase/0/visual1"/>
        <geom name="obj/vase/0/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.9657 2.9702 0.7595" quat="0.927753 0 0 -0.373195">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.157 0.208 0.336 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.697 0.568 0.411 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.938 0.924 0.88 1" mesh="obj/book/0/visual2"/>
        <geom name="obj/book/0/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.5637 3.3562 0.8879" quat="0.985244 0 0 -0.171153">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.692 0.379 0.235 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.177 0.1 0.049 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
