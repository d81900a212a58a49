<mujoco model="Dunmore">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.318 0.296 0.261" diffuse="0.353 0.353 0.353" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="clutter/coffee_table/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="clutter/bookshelf/0/main"/>
    <default class="clutter/shelf/0/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/oven/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/dining_table/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="obj/chair/2/main"/>
    <default class="obj/chair/3/main"/>
    <default class="clutter/rug/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/1/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="clutter/side_table/1/main"/>
    <default class="obj/bed/1/main"/>
    <default class="clutter/side_table/2/main"/>
    <default class="clutter/rug/1/main"/>
    <default class="clutter/wardrobe/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/toilet/1/main"/>
    <default class="obj/sink/2/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/potted_plant/3/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/book/1/main"/>
    <default class="obj/vase/1/main"/>
    <default class="obj/book/2/main"/>
    <default class="obj/cup/1/main"/>
    <default class="obj/vase/2/main"/>
    <default class="obj/vase/3/main"/>
    <default class="obj/cup/2/main"/>
    <default class="obj/vase/4/main"/>
    <default class="obj/book/3/main"/>
    <default class="obj/vase/5/main"/>
    <default class="obj/book/4/main"/>
    <default class="obj/potted_plant/4/main"/>
    <default class="clutter/table_lamp/0/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="carpet_0" file="carpet_0.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_0" file="tiles_0.png"/>
    <texture type="2d" colorspace="linear" name="wood_1" file="wood_1.png"/>
    <texture type="2d" colorspace="linear" name="tiles_1" file="tiles_1.png"/>
    <material name="struct/room0/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.563 0.566 0.641 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.924 0.885 0.827 1"/>
    <material name="struct/room1/floor" texture="tiles_0" texrepeat="0.833333 0.833333" texuniform="true" specular="0.1" shininess="0.2" rgba="0.424 0.442 0.467 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.749 0.811 0.743 1"/>
    <material name="struct/room2/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.786 0.76 0.694 1"/>
    <material name="struct/room2/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.914 0.867 0.768 1"/>
    <material name="struct/room3/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.884 0.816 0.774 1"/>
    <material name="struct/room3/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.839 0.902 0.847 1"/>
    <material name="struct/room4/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.39 0.36 0.414 1"/>
    <material name="struct/room4/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.806 0.845 0.847 1"/>
    <material name="struct/room5/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.793 0.748 0.693 1"/>
    <material name="struct/room5/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.87 0.862 0.946 1"/>
    <material name="struct/room6/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.428 0.456 0.474 1"/>
    <material name="struct/room6/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.694 0.774 0.824 1"/>
    <material name="struct/room7/floor" texture="tiles_0" texrepeat="0.833333 0.833333" texuniform="true" specular="0.1" shininess="0.2" rgba="0.807 0.543 0.423 1"/>
    <material name="struct/room7/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.957 0.976 0.946 1"/>
    <mesh name="struct/room0/walls" vertex="-0.05 7.8 0 -0.05 7.8 2.5 -0.05 7.85 0 -0.05 7.85 2.5 1.407 7.8 0 1.407 7.8 2.5 1.407 7.85 0 1.407 7.85 2.5 2.307 7.8 0 2.307 7.8 2.5 2.307 7.85 0 2.307 7.85 2.5 4.05 7.8 0 4.05 7.8 2.5 4.05 7.85 0 4.05 7.85 2.5 1.357 7.8 2.1 1.357 7.8 2.5 1.357 7.85 2.1 1.357 7.85 2.5 2.357 7.8 2.1 2.357 7.8 2.5 2.357 7.85 2.1 2.357 7.85 2.5 3.95 7.8 0 3.95 7.8 2.5 3.95 7.85 0 3.95 7.85 2.5 4.1 7.8 0 4.1 7.8 2.5 4.1 7.85 0 4.1 7.85 2.5 5.1 7.8 0 5.1 7.8 2.5 5.1 7.85 0 5.1 7.85 2.5 5.25 7.8 0 5.25 7.8 2.5 5.25 7.85 0 5.25 7.85 2.5 -0.05 11.5 0 -0.05 11.5 2.5 -0.05 11.55 0 -0.05 11.55 2.5 5.25 11.5 0 5.25 11.5 2.5 5.25 11.55 0 5.25 11.55 2.5 0 7.75 0 0 7.75 2.5 0 11.6 0 0 11.6 2.5 0.05 7.75 0 0.05 7.75 2.5 0.05 11.6 0 0.05 11.6 2.5 5.15 7.75 0 5.15 7.75 2.5 5.15 8.539 0 5.15 8.539 2.5 5.2 7.75 0 5.2 7.75 2.5 5.2 8.539 0 5.2 8.539 2.5 5.15 9.439 0 5.15 9.439 2.5 5.15 9.9 0 5.15 9.9 2.5 5.2 9.439 0 5.2 9.439 2.5 5.2 9.9 0 5.2 9.9 2.5 5.15 8.489 2.1 5.15 8.489 2.5 5.15 9.489 2.1 5.15 9.489 2.5 5.2 8.489 2.1 5.2 8.489 2.5 5.2 9.489 2.1 5.2 9.489 2.5 5.15 9.8 0 5.15 9.8 2.5 5.15 10.238 0 5.15 10.238 2.5 5.2 9.8 0 5.2 9.8 2.5 5.2 10.238 0 5.2 10.238 2.5 5.15 11.138 0 5.15 11.138 2.5 5.15 11.6 0 5.15 11.6 2.5 5.2 11.138 0 5.2 11.138 2.5 5.2 11.6 0 5.2 11.6 2.5 5.15 10.188 2.1 5.15 10.188 2.5 5.15 11.188 2.1 5.15 11.188 2.5 5.2 10.188 2.1 5.2 10.188 2.5 5.2 11.188 2.1 5.2 11.188 2.5" texcoord="3.875 0 3.875 1.25 3.9 0 3.9 1.25 4.6035 0 4.6035 1.25 4.6285 0 4.6285 1.25 5.0535 0 5.0535 1.25 5.0785 0 5.0785 1.25 5.925 0 5.925 1.25 5.95 0 5.95 1.25 4.5785 1.05 4.5785 1.25 4.6035 1.05 4.6035 1.25 5.0785 1.05 5.0785 1.25 5.1035 1.05 5.1035 1.25 5.875 0 5.875 1.25 5.9 0 5.9 1.25 5.95 0 5.95 1.25 5.975 0 5.975 1.25 6.45 0 6.45 1.25 6.475 0 6.475 1.25 6.525 0 6.525 1.25 6.55 0 6.55 1.25 5.725 0 5.725 1.25 5.75 0 5.75 1.25 8.375 0 8.375 1.25 8.4 0 8.4 1.25 3.875 0 3.875 1.25 5.8 0 5.8 1.25 3.9 0 3.9 1.25 5.825 0 5.825 1.25 6.45 0 6.45 1.25 6.8445 0 6.8445 1.25 6.475 0 6.475 1.25 6.8695 0 6.8695 1.25 7.2945 0 7.2945 1.25 7.525 0 7.525 1.25 7.3195 0 7.3195 1.25 7.55 0 7.55 1.25 6.8195 1.05 6.8195 1.25 7.3195 1.05 7.3195 1.25 6.8445 1.05 6.8445 1.25 7.3445 1.05 7.3445 1.25 7.475 0 7.475 1.25 7.694 0 7.694 1.25 7.5 0 7.5 1.25 7.719 0 7.719 1.25 8.144 0 8.144 1.25 8.375 0 8.375 1.25 8.169 0 8.169 1.25 8.4 0 8.4 1.25 7.669 1.05 7.669 1.25 8.169 1.05 8.169 1.25 7.694 1.05 7.694 1.25 8.194 1.05 8.194 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102"/>
    <mesh name="struct/room1/walls" vertex="-0.05 5.4 0 -0.05 5.4 2.5 -0.05 5.45 0 -0.05 5.45 2.5 4.05 5.4 0 4.05 5.4 2.5 4.05 5.45 0 4.05 5.45 2.5 -0.05 7.75 0 -0.05 7.75 2.5 -0.05 7.8 0 -0.05 7.8 2.5 1.407 7.75 0 1.407 7.75 2.5 1.407 7.8 0 1.407 7.8 2.5 2.307 7.75 0 2.307 7.75 2.5 2.307 7.8 0 2.307 7.8 2.5 4.05 7.75 0 4.05 7.75 2.5 4.05 7.8 0 4.05 7.8 2.5 1.357 7.75 2.1 1.357 7.75 2.5 1.357 7.8 2.1 1.357 7.8 2.5 2.357 7.75 2.1 2.357 7.75 2.5 2.357 7.8 2.1 2.357 7.8 2.5 0 5.35 0 0 5.35 2.5 0 7.85 0 0 7.85 2.5 0.05 5.35 0 0.05 5.35 2.5 0.05 7.85 0 0.05 7.85 2.5 3.95 5.35 0 3.95 5.35 2.5 3.95 7.85 0 3.95 7.85 2.5 4 5.35 0 4 5.35 2.5 4 7.85 0 4 7.85 2.5" texcoord="2.675 0 2.675 1.25 2.7 0 2.7 1.25 4.725 0 4.725 1.25 4.75 0 4.75 1.25 3.85 0 3.85 1.25 3.875 0 3.875 1.25 4.5785 0 4.5785 1.25 4.6035 0 4.6035 1.25 5.0285 0 5.0285 1.25 5.0535 0 5.0535 1.25 5.9 0 5.9 1.25 5.925 0 5.925 1.25 4.5535 1.05 4.5535 1.25 4.5785 1.05 4.5785 1.25 5.0535 1.05 5.0535 1.25 5.0785 1.05 5.0785 1.25 2.675 0 2.675 1.25 3.925 0 3.925 1.25 2.7 0 2.7 1.25 3.95 0 3.95 1.25 4.65 0 4.65 1.25 5.9 0 5.9 1.25 4.675 0 4.675 1.25 5.925 0 5.925 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 4.05 0 0 4.05 0 2.5 4.05 0.05 0 4.05 0.05 2.5 -0.05 2.75 0 -0.05 2.75 2.5 -0.05 2.8 0 -0.05 2.8 2.5 4.05 2.75 0 4.05 2.75 2.5 4.05 2.8 0 4.05 2.8 2.5 0 -0.05 0 0 -0.05 2.5 0 2.85 0 0 2.85 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 2.85 0 0.05 2.85 2.5 3.95 -0.05 0 3.95 -0.05 2.5 3.95 1.222 0 3.95 1.222 2.5 4 -0.05 0 4 -0.05 2.5 4 1.222 0 4 1.222 2.5 3.95 2.122 0 3.95 2.122 2.5 3.95 2.85 0 3.95 2.85 2.5 4 2.122 0 4 2.122 2.5 4 2.85 0 4 2.85 2.5 3.95 1.172 2.1 3.95 1.172 2.5 3.95 2.172 2.1 3.95 2.172 2.5 4 1.172 2.1 4 1.172 2.5 4 2.172 2.1 4 2.172 2.5" texcoord="-0.025 0 -0.025 1.25 0 0 0 1.25 2.025 0 2.025 1.25 2.05 0 2.05 1.25 1.35 0 1.35 1.25 1.375 0 1.375 1.25 3.4 0 3.4 1.25 3.425 0 3.425 1.25 -0.025 0 -0.025 1.25 1.425 0 1.425 1.25 0 0 0 1.25 1.45 0 1.45 1.25 1.95 0 1.95 1.25 2.586 0 2.586 1.25 1.975 0 1.975 1.25 2.611 0 2.611 1.25 3.036 0 3.036 1.25 3.4 0 3.4 1.25 3.061 0 3.061 1.25 3.425 0 3.425 1.25 2.561 1.05 2.561 1.25 3.061 1.05 3.061 1.25 2.586 1.05 2.586 1.25 3.086 1.05 3.086 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="5.15 9.85 0 5.15 9.85 2.5 5.15 9.9 0 5.15 9.9 2.5 9.3 9.85 0 9.3 9.85 2.5 9.3 9.9 0 9.3 9.9 2.5 5.15 11.5 0 5.15 11.5 2.5 5.15 11.55 0 5.15 11.55 2.5 9.3 11.5 0 9.3 11.5 2.5 9.3 11.55 0 9.3 11.55 2.5 5.2 9.8 0 5.2 9.8 2.5 5.2 10.238 0 5.2 10.238 2.5 5.25 9.8 0 5.25 9.8 2.5 5.25 10.238 0 5.25 10.238 2.5 5.2 11.138 0 5.2 11.138 2.5 5.2 11.6 0 5.2 11.6 2.5 5.25 11.138 0 5.25 11.138 2.5 5.25 11.6 0 5.25 11.6 2.5 5.2 10.188 2.1 5.2 10.188 2.5 5.2 11.188 2.1 5.2 11.188 2.5 5.25 10.188 2.1 5.25 10.188 2.5 5.25 11.188 2.1 5.25 11.188 2.5 9.2 9.8 0 9.2 9.8 2.5 9.2 11.6 0 9.2 11.6 2.5 9.25 9.8 0 9.25 9.8 2.5 9.25 11.6 0 9.25 11.6 2.5" texcoord="7.5 0 7.5 1.25 7.525 0 7.525 1.25 9.575 0 9.575 1.25 9.6 0 9.6 1.25 8.325 0 8.325 1.25 8.35 0 8.35 1.25 10.4 0 10.4 1.25 10.425 0 10.425 1.25 7.5 0 7.5 1.25 7.719 0 7.719 1.25 7.525 0 7.525 1.25 7.744 0 7.744 1.25 8.169 0 8.169 1.25 8.4 0 8.4 1.25 8.194 0 8.194 1.25 8.425 0 8.425 1.25 7.694 1.05 7.694 1.25 8.194 1.05 8.194 1.25 7.719 1.05 7.719 1.25 8.219 1.05 8.219 1.25 9.5 0 9.5 1.25 10.4 0 10.4 1.25 9.525 0 9.525 1.25 10.425 0 10.425 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room4/walls" vertex="5.15 7.05 0 5.15 7.05 2.5 5.15 7.1 0 5.15 7.1 2.5 9.3 7.05 0 9.3 7.05 2.5 9.3 7.1 0 9.3 7.1 2.5 5.15 9.8 0 5.15 9.8 2.5 5.15 9.85 0 5.15 9.85 2.5 9.3 9.8 0 9.3 9.8 2.5 9.3 9.85 0 9.3 9.85 2.5 5.2 7 0 5.2 7 2.5 5.2 7.85 0 5.2 7.85 2.5 5.25 7 0 5.25 7 2.5 5.25 7.85 0 5.25 7.85 2.5 5.2 7.75 0 5.2 7.75 2.5 5.2 8.539 0 5.2 8.539 2.5 5.25 7.75 0 5.25 7.75 2.5 5.25 8.539 0 5.25 8.539 2.5 5.2 9.439 0 5.2 9.439 2.5 5.2 9.9 0 5.2 9.9 2.5 5.25 9.439 0 5.25 9.439 2.5 5.25 9.9 0 5.25 9.9 2.5 5.2 8.489 2.1 5.2 8.489 2.5 5.2 9.489 2.1 5.2 9.489 2.5 5.25 8.489 2.1 5.25 8.489 2.5 5.25 9.489 2.1 5.25 9.489 2.5 9.2 7 0 9.2 7 2.5 9.2 9.9 0 9.2 9.9 2.5 9.25 7 0 9.25 7 2.5 9.25 9.9 0 9.25 9.9 2.5" texcoord="6.1 0 6.1 1.25 6.125 0 6.125 1.25 8.175 0 8.175 1.25 8.2 0 8.2 1.25 7.475 0 7.475 1.25 7.5 0 7.5 1.25 9.55 0 9.55 1.25 9.575 0 9.575 1.25 6.1 0 6.1 1.25 6.525 0 6.525 1.25 6.125 0 6.125 1.25 6.55 0 6.55 1.25 6.475 0 6.475 1.25 6.8695 0 6.8695 1.25 6.5 0 6.5 1.25 6.8945 0 6.8945 1.25 7.3195 0 7.3195 1.25 7.55 0 7.55 1.25 7.3445 0 7.3445 1.25 7.575 0 7.575 1.25 6.8445 1.05 6.8445 1.25 7.3445 1.05 7.3445 1.25 6.8695 1.05 6.8695 1.25 7.3695 1.05 7.3695 1.25 8.1 0 8.1 1.25 9.55 0 9.55 1.25 8.125 0 8.125 1.25 9.575 0 9.575 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room5/walls" vertex="5.15 3.75 0 5.15 3.75 2.5 5.15 3.8 0 5.15 3.8 2.5 9.3 3.75 0 9.3 3.75 2.5 9.3 3.8 0 9.3 3.8 2.5 5.15 7 0 5.15 7 2.5 5.15 7.05 0 5.15 7.05 2.5 9.3 7 0 9.3 7 2.5 9.3 7.05 0 9.3 7.05 2.5 5.2 3.7 0 5.2 3.7 2.5 5.2 5.231 0 5.2 5.231 2.5 5.25 3.7 0 5.25 3.7 2.5 5.25 5.231 0 5.25 5.231 2.5 5.2 6.131 0 5.2 6.131 2.5 5.2 7.1 0 5.2 7.1 2.5 5.25 6.131 0 5.25 6.131 2.5 5.25 7.1 0 5.25 7.1 2.5 5.2 5.181 2.1 5.2 5.181 2.5 5.2 6.181 2.1 5.2 6.181 2.5 5.25 5.181 2.1 5.25 5.181 2.5 5.25 6.181 2.1 5.25 6.181 2.5 9.2 3.7 0 9.2 3.7 2.5 9.2 7.1 0 9.2 7.1 2.5 9.25 3.7 0 9.25 3.7 2.5 9.25 7.1 0 9.25 7.1 2.5" texcoord="4.45 0 4.45 1.25 4.475 0 4.475 1.25 6.525 0 6.525 1.25 6.55 0 6.55 1.25 6.075 0 6.075 1.25 6.1 0 6.1 1.25 8.15 0 8.15 1.25 8.175 0 8.175 1.25 4.45 0 4.45 1.25 5.2155 0 5.2155 1.25 4.475 0 4.475 1.25 5.2405 0 5.2405 1.25 5.6655 0 5.6655 1.25 6.15 0 6.15 1.25 5.6905 0 5.6905 1.25 6.175 0 6.175 1.25 5.1905 1.05 5.1905 1.25 5.6905 1.05 5.6905 1.25 5.2155 1.05 5.2155 1.25 5.7155 1.05 5.7155 1.25 6.45 0 6.45 1.25 8.15 0 8.15 1.25 6.475 0 6.475 1.25 8.175 0 8.175 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room6/walls" vertex="5.15 2.05 0 5.15 2.05 2.5 5.15 2.1 0 5.15 2.1 2.5 9.3 2.05 0 9.3 2.05 2.5 9.3 2.1 0 9.3 2.1 2.5 5.15 3.7 0 5.15 3.7 2.5 5.15 3.75 0 5.15 3.75 2.5 9.3 3.7 0 9.3 3.7 2.5 9.3 3.75 0 9.3 3.75 2.5 5.2 2 0 5.2 2 2.5 5.2 2.439 0 5.2 2.439 2.5 5.25 2 0 5.25 2 2.5 5.25 2.439 0 5.25 2.439 2.5 5.2 3.339 0 5.2 3.339 2.5 5.2 3.8 0 5.2 3.8 2.5 5.25 3.339 0 5.25 3.339 2.5 5.25 3.8 0 5.25 3.8 2.5 5.2 2.389 2.1 5.2 2.389 2.5 5.2 3.389 2.1 5.2 3.389 2.5 5.25 2.389 2.1 5.25 2.389 2.5 5.25 3.389 2.1 5.25 3.389 2.5 9.2 2 0 9.2 2 2.5 9.2 3.8 0 9.2 3.8 2.5 9.25 2 0 9.25 2 2.5 9.25 3.8 0 9.25 3.8 2.5" texcoord="3.6 0 3.6 1.25 3.625 0 3.625 1.25 5.675 0 5.675 1.25 5.7 0 5.7 1.25 4.425 0 4.425 1.25 4.45 0 4.45 1.25 6.5 0 6.5 1.25 6.525 0 6.525 1.25 3.6 0 3.6 1.25 3.8195 0 3.8195 1.25 3.625 0 3.625 1.25 3.8445 0 3.8445 1.25 4.2695 0 4.2695 1.25 4.5 0 4.5 1.25 4.2945 0 4.2945 1.25 4.525 0 4.525 1.25 3.7945 1.05 3.7945 1.25 4.2945 1.05 4.2945 1.25 3.8195 1.05 3.8195 1.25 4.3195 1.05 4.3195 1.25 5.6 0 5.6 1.25 6.5 0 6.5 1.25 5.625 0 5.625 1.25 6.525 0 6.525 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room7/walls" vertex="3.95 0 0 3.95 0 2.5 3.95 0.05 0 3.95 0.05 2.5 5.25 0 0 5.25 0 2.5 5.25 0.05 0 5.25 0.05 2.5 3.95 7.75 0 3.95 7.75 2.5 3.95 7.8 0 3.95 7.8 2.5 4.1 7.75 0 4.1 7.75 2.5 4.1 7.8 0 4.1 7.8 2.5 5.1 7.75 0 5.1 7.75 2.5 5.1 7.8 0 5.1 7.8 2.5 5.25 7.75 0 5.25 7.75 2.5 5.25 7.8 0 5.25 7.8 2.5 4 -0.05 0 4 -0.05 2.5 4 1.222 0 4 1.222 2.5 4.05 -0.05 0 4.05 -0.05 2.5 4.05 1.222 0 4.05 1.222 2.5 4 2.122 0 4 2.122 2.5 4 2.85 0 4 2.85 2.5 4.05 2.122 0 4.05 2.122 2.5 4.05 2.85 0 4.05 2.85 2.5 4 1.172 2.1 4 1.172 2.5 4 2.172 2.1 4 2.172 2.5 4.05 1.172 2.1 4.05 1.172 2.5 4.05 2.172 2.1 4.05 2.172 2.5 4 2.75 0 4 2.75 2.5 4 5.45 0 4 5.45 2.5 4.05 2.75 0 4.05 2.75 2.5 4.05 5.45 0 4.05 5.45 2.5 4 5.35 0 4 5.35 2.5 4 7.85 0 4 7.85 2.5 4.05 5.35 0 4.05 5.35 2.5 4.05 7.85 0 4.05 7.85 2.5 5.15 -0.05 0 5.15 -0.05 2.5 5.15 2.1 0 5.15 2.1 2.5 5.2 -0.05 0 5.2 -0.05 2.5 5.2 2.1 0 5.2 2.1 2.5 5.15 2 0 5.15 2 2.5 5.15 2.439 0 5.15 2.439 2.5 5.2 2 0 5.2 2 2.5 5.2 2.439 0 5.2 2.439 2.5 5.15 3.339 0 5.15 3.339 2.5 5.15 3.8 0 5.15 3.8 2.5 5.2 3.339 0 5.2 3.339 2.5 5.2 3.8 0 5.2 3.8 2.5 5.15 2.389 2.1 5.15 2.389 2.5 5.15 3.389 2.1 5.15 3.389 2.5 5.2 2.389 2.1 5.2 2.389 2.5 5.2 3.389 2.1 5.2 3.389 2.5 5.15 3.7 0 5.15 3.7 2.5 5.15 5.231 0 5.15 5.231 2.5 5.2 3.7 0 5.2 3.7 2.5 5.2 5.231 0 5.2 5.231 2.5 5.15 6.131 0 5.15 6.131 2.5 5.15 7.1 0 5.15 7.1 2.5 5.2 6.131 0 5.2 6.131 2.5 5.2 7.1 0 5.2 7.1 2.5 5.15 5.181 2.1 5.15 5.181 2.5 5.15 6.181 2.1 5.15 6.181 2.5 5.2 5.181 2.1 5.2 5.181 2.5 5.2 6.181 2.1 5.2 6.181 2.5 5.15 7 0 5.15 7 2.5 5.15 7.85 0 5.15 7.85 2.5 5.2 7 0 5.2 7 2.5 5.2 7.85 0 5.2 7.85 2.5" texcoord="1.975 0 1.975 1.25 2 0 2 1.25 2.625 0 2.625 1.25 2.65 0 2.65 1.25 5.85 0 5.85 1.25 5.875 0 5.875 1.25 5.925 0 5.925 1.25 5.95 0 5.95 1.25 6.425 0 6.425 1.25 6.45 0 6.45 1.25 6.5 0 6.5 1.25 6.525 0 6.525 1.25 1.975 0 1.975 1.25 2.611 0 2.611 1.25 2 0 2 1.25 2.636 0 2.636 1.25 3.061 0 3.061 1.25 3.425 0 3.425 1.25 3.086 0 3.086 1.25 3.45 0 3.45 1.25 2.586 1.05 2.586 1.25 3.086 1.05 3.086 1.25 2.611 1.05 2.611 1.25 3.111 1.05 3.111 1.25 3.375 0 3.375 1.25 4.725 0 4.725 1.25 3.4 0 3.4 1.25 4.75 0 4.75 1.25 4.675 0 4.675 1.25 5.925 0 5.925 1.25 4.7 0 4.7 1.25 5.95 0 5.95 1.25 2.55 0 2.55 1.25 3.625 0 3.625 1.25 2.575 0 2.575 1.25 3.65 0 3.65 1.25 3.575 0 3.575 1.25 3.7945 0 3.7945 1.25 3.6 0 3.6 1.25 3.8195 0 3.8195 1.25 4.2445 0 4.2445 1.25 4.475 0 4.475 1.25 4.2695 0 4.2695 1.25 4.5 0 4.5 1.25 3.7695 1.05 3.7695 1.25 4.2695 1.05 4.2695 1.25 3.7945 1.05 3.7945 1.25 4.2945 1.05 4.2945 1.25 4.425 0 4.425 1.25 5.1905 0 5.1905 1.25 4.45 0 4.45 1.25 5.2155 0 5.2155 1.25 5.6405 0 5.6405 1.25 6.125 0 6.125 1.25 5.6655 0 5.6655 1.25 6.15 0 6.15 1.25 5.1655 1.05 5.1655 1.25 5.6655 1.05 5.6655 1.25 5.1905 1.05 5.1905 1.25 5.6905 1.05 5.6905 1.25 6.075 0 6.075 1.25 6.5 0 6.5 1.25 6.1 0 6.1 1.25 6.525 0 6.525 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102 105 107 104 108 105 104 104 107 106 106 108 104 105 111 107 109 105 108 109 111 105 107 111 106 110 108 106 106 111 110 110 109 108 111 109 110 113 115 112 116 113 112 112 115 114 114 116 112 113 119 115 117 113 116 117 119 113 115 119 114 118 116 114 114 119 118 118 117 116 119 117 118 121 123 120 124 121 120 120 123 122 122 124 120 121 127 123 125 121 124 125 127 121 123 127 122 126 124 122 122 127 126 126 125 124 127 125 126"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 4.05 -0.05 0 4.05 -0.05 2.5 4.05 0 0 4.05 0 2.5 3.95 -0.05 0 3.95 -0.05 2.5 3.95 0 0 3.95 0 2.5 5.25 -0.05 0 5.25 -0.05 2.5 5.25 0 0 5.25 0 2.5 5.15 2 0 5.15 2 2.5 5.15 2.05 0 5.15 2.05 2.5 9.3 2 0 9.3 2 2.5 9.3 2.05 0 9.3 2.05 2.5 -0.05 2.8 0 -0.05 2.8 2.5 -0.05 2.85 0 -0.05 2.85 2.5 4.05 2.8 0 4.05 2.8 2.5 4.05 2.85 0 4.05 2.85 2.5 -0.05 5.35 0 -0.05 5.35 2.5 -0.05 5.4 0 -0.05 5.4 2.5 4.05 5.35 0 4.05 5.35 2.5 4.05 5.4 0 4.05 5.4 2.5 -0.05 11.55 0 -0.05 11.55 2.5 -0.05 11.6 0 -0.05 11.6 2.5 5.25 11.55 0 5.25 11.55 2.5 5.25 11.6 0 5.25 11.6 2.5 5.15 11.55 0 5.15 11.55 2.5 5.15 11.6 0 5.15 11.6 2.5 9.3 11.55 0 9.3 11.55 2.5 9.3 11.6 0 9.3 11.6 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 2.85 0 -0.05 2.85 2.5 0 -0.05 0 0 -0.05 2.5 0 2.85 0 0 2.85 2.5 -0.05 5.35 0 -0.05 5.35 2.5 -0.05 7.85 0 -0.05 7.85 2.5 0 5.35 0 0 5.35 2.5 0 7.85 0 0 7.85 2.5 -0.05 7.75 0 -0.05 7.75 2.5 -0.05 11.6 0 -0.05 11.6 2.5 0 7.75 0 0 7.75 2.5 0 11.6 0 0 11.6 2.5 3.95 2.75 0 3.95 2.75 2.5 3.95 5.45 0 3.95 5.45 2.5 4 2.75 0 4 2.75 2.5 4 5.45 0 4 5.45 2.5 5.2 -0.05 0 5.2 -0.05 2.5 5.2 2.1 0 5.2 2.1 2.5 5.25 -0.05 0 5.25 -0.05 2.5 5.25 2.1 0 5.25 2.1 2.5 9.25 2 0 9.25 2 2.5 9.25 3.8 0 9.25 3.8 2.5 9.3 2 0 9.3 2 2.5 9.3 3.8 0 9.3 3.8 2.5 9.25 3.7 0 9.25 3.7 2.5 9.25 7.1 0 9.25 7.1 2.5 9.3 3.7 0 9.3 3.7 2.5 9.3 7.1 0 9.3 7.1 2.5 9.25 7 0 9.25 7 2.5 9.25 9.9 0 9.25 9.9 2.5 9.3 7 0 9.3 7 2.5 9.3 9.9 0 9.3 9.9 2.5 9.25 9.8 0 9.25 9.8 2.5 9.25 11.6 0 9.25 11.6 2.5 9.3 9.8 0 9.3 9.8 2.5 9.3 11.6 0 9.3 11.6 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102 105 107 104 108 105 104 104 107 106 106 108 104 105 111 107 109 105 108 109 111 105 107 111 106 110 108 106 106 111 110 110 109 108 111 109 110 113 115 112 116 113 112 112 115 114 114 116 112 113 119 115 117 113 116 117 119 113 115 119 114 118 116 114 114 119 118 118 117 116 119 117 118 121 123 120 124 121 120 120 123 122 122 124 120 121 127 123 125 121 124 125 127 121 123 127 122 126 124 122 122 127 126 126 125 124 127 125 126"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="clutter/coffee_table/0/visual0" content_type="model/obj" file="meshes/coffee_table_0_visual0.obj"/>
    <mesh name="clutter/coffee_table/0/visual1" content_type="model/obj" file="meshes/coffee_table_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="clutter/bookshelf/0/visual0" content_type="model/obj" file="meshes/bookshelf_1_visual0.obj"/>
    <mesh name="clutter/bookshelf/0/visual1" content_type="model/obj" file="meshes/bookshelf_1_visual1.obj"/>
    <mesh name="clutter/shelf/0/visual0" content_type="model/obj" file="meshes/shelf_0_visual0.obj"/>
    <mesh name="clutter/shelf/0/visual1" content_type="model/obj" file="meshes/shelf_0_visual1.obj"/>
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
    <mesh name="obj/dining_table/0/visual0" content_type="model/obj" file="meshes/dining_table_0_visual0.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/2/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/2/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/3/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/3/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="clutter/rug/0/visual0" content_type="model/obj" file="meshes/rug_0_visual0.obj"/>
    <mesh name="clutter/rug/0/visual1" content_type="model/obj" file="meshes/rug_0_visual1.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/1/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/side_table/1/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/1/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/side_table/2/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/2/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/rug/1/visual0" content_type="model/obj" file="meshes/rug_0_visual0.obj"/>
    <mesh name="clutter/rug/1/visual1" content_type="model/obj" file="meshes/rug_0_visual1.obj"/>
    <mesh name="clutter/wardrobe/0/visual0" content_type="model/obj" file="meshes/wardrobe_0_visual0.obj"/>
    <mesh name="clutter/wardrobe/0/visual1" content_type="model/obj" file="meshes/wardrobe_0_visual1.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/toilet/1/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/1/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/1/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/2/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/2/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/2/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/potted_plant/3/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/3/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/0/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/0/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/book/1/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/1/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/1/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/vase/1/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/book/2/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/2/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/cup/1/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/1/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/vase/2/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/vase/3/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/cup/2/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/2/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/vase/4/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/4/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/book/3/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/3/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/3/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/vase/5/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/5/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/book/4/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/4/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/4/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/potted_plant/4/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/4/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/0/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="5.625 6.775 0.1" pos="4.625 5.775 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="4.675 5.825 0.025" pos="4.625 5.775 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="2.05 0.05 1.25" pos="2 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="0.65 0.05 1.25" pos="4.6 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="2.075 0.05 1.25" pos="7.225 2.05 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="2.05 0.05 1.25" pos="2 2.8 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="2.075 0.05 1.25" pos="7.225 3.75 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="2.05 0.05 1.25" pos="2 5.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="2.075 0.05 1.25" pos="7.225 7.05 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.7285 0.05 1.25" pos="0.6785 7.8 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.8715 0.05 1.25" pos="3.1785 7.8 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.075 0.05 1.25" pos="4.025 7.8 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.075 0.05 1.25" pos="5.175 7.8 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="2.075 0.05 1.25" pos="7.225 9.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="2.65 0.05 1.25" pos="2.6 11.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="2.075 0.05 1.25" pos="7.225 11.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 1.45 1.25" pos="0 1.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 1.25 1.25" pos="0 6.6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 1.925 1.25" pos="0 9.675 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 0.636 1.25" pos="4 0.586 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 0.364 1.25" pos="4 2.486 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 1.35 1.25" pos="4 4.1 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 1.25 1.25" pos="4 6.6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="0.05 1.075 1.25" pos="5.2 1.025 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 0.2195 1.25" pos="5.2 2.2195 1.25" type="box" group="3"/>
    <geom name="struct/wall/col23" size="0.05 0.2305 1.25" pos="5.2 3.5695 1.25" type="box" group="3"/>
    <geom name="struct/wall/col24" size="0.05 0.7655 1.25" pos="5.2 4.4655 1.25" type="box" group="3"/>
    <geom name="struct/wall/col25" size="0.05 0.4845 1.25" pos="5.2 6.6155 1.25" type="box" group="3"/>
    <geom name="struct/wall/col26" size="0.05 0.425 1.25" pos="5.2 7.425 1.25" type="box" group="3"/>
    <geom name="struct/wall/col27" size="0.05 0.3945 1.25" pos="5.2 8.1445 1.25" type="box" group="3"/>
    <geom name="struct/wall/col28" size="0.05 0.2305 1.25" pos="5.2 9.6695 1.25" type="box" group="3"/>
    <geom name="struct/wall/col29" size="0.05 0.219 1.25" pos="5.2 10.019 1.25" type="box" group="3"/>
    <geom name="struct/wall/col30" size="0.05 0.231 1.25" pos="5.2 11.369 1.25" type="box" group="3"/>
    <geom name="struct/wall/col31" size="0.05 0.9 1.25" pos="9.25 2.9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col32" size="0.05 1.7 1.25" pos="9.25 5.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col33" size="0.05 1.45 1.25" pos="9.25 8.45 1.25" type="box" group="3"/>
    <geom name="struct/wall/col34" size="0.05 0.9 1.25" pos="9.25 10.7 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="2.6 1.875 0.005" pos="2.6 9.675 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-1.68754e-14 -6.92779e-14 -9.10383e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.924 0.885 0.827 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="2 1.2 0.005" pos="2 6.6 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-1.59872e-14 -5.24025e-14 -9.99201e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.749 0.811 0.743 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="2 1.4 0.005" pos="2 1.4 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-1.86517e-14 -1.35447e-14 -1.24345e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.914 0.867 0.768 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="2.025 0.85 0.005" pos="7.225 10.7 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-4.61853e-14 -6.57252e-14 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.839 0.902 0.847 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="2.025 1.4 0.005" pos="7.225 8.45 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room4/floor"/>
    <geom name="struct/room4/walls" pos="-5.86198e-14 -6.75016e-14 -1.02141e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.806 0.845 0.847 1" material="struct/room4/walls" mesh="struct/room4/walls"/>
    <geom name="struct/room5/floor" size="2.025 1.65 0.005" pos="7.225 5.4 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room5/floor"/>
    <geom name="struct/room5/walls" pos="-5.86198e-14 -4.35207e-14 -1.02141e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.87 0.862 0.946 1" material="struct/room5/walls" mesh="struct/room5/walls"/>
    <geom name="struct/room6/floor" size="2.025 0.85 0.005" pos="7.225 2.9 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room6/floor"/>
    <geom name="struct/room6/walls" pos="-4.61853e-14 -1.77636e-14 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.694 0.774 0.824 1" material="struct/room6/walls" mesh="struct/room6/walls"/>
    <geom name="struct/room7/floor" size="0.6 3.9 0.005" pos="4.6 3.9 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room7/floor"/>
    <geom name="struct/room7/walls" pos="-1.59872e-14 -1.15463e-14 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.957 0.976 0.946 1" material="struct/room7/walls" mesh="struct/room7/walls"/>
    <geom name="struct/exterior/walls" pos="-2.39808e-14 -3.28626e-14 -6.43929e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="4.625 5.775 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.425 0.395 0.348" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="4.625 5.775 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.425 0.395 0.348" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="0.4975 10.4649 0">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="3.05311e-16 0 -2.16493e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.467 0.492 0.523 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="-1.94289e-16 0 -3.21965e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.719 0.655 0.552 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="4.26205e-18 0 -4.02456e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.692 0.542 0.296 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.4275 0.7364 0.265" pos="0 0 0.265" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.09 0.5764 0.1447" pos="-0.3375 0 0.6747" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.4275 0.08 0.055" pos="0 -0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.4275 0.08 0.055" pos="0 0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.7333 10.4649 0">
      <body name="clutter/coffee_table/0/root">
        <geom name="clutter/coffee_table/0/visual0" pos="0 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.792 0.619 0.434 1" mesh="clutter/coffee_table/0/visual0"/>
        <geom name="clutter/coffee_table/0/visual1" pos="0 0 -1.02696e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.302 0.307 0.325 1" mesh="clutter/coffee_table/0/visual1"/>
        <geom name="clutter/coffee_table/0/col0" size="0.3083 0.5578 0.015" pos="0 0 0.4006" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col1" size="0.2683 0.5178 0.01" pos="0 0 0.11" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col2" size="0.0225 0.0225 0.1928" pos="-0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col3" size="0.0225 0.0225 0.1928" pos="-0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col4" size="0.0225 0.0225 0.1928" pos="0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col5" size="0.0225 0.0225 0.1928" pos="0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.27 8.6598 0">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.075 0.076 0.086 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.058 0.058 0.067 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.067 0.075 0.094 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.5086 11.312 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/bookshelf/0/root">
        <geom name="clutter/bookshelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.674 0.487 0.315 1" mesh="clutter/bookshelf/0/visual0"/>
        <geom name="clutter/bookshelf/0/visual1" pos="2.60209e-18 0 -4.44089e-16" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.855 0.881 0.9 1" mesh="clutter/bookshelf/0/visual1"/>
        <geom name="clutter/bookshelf/0/col0" size="0.168 0.0125 0.9269" pos="0 -0.4791 0.9269" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col1" size="0.168 0.0125 0.9269" pos="0 0.4791 0.9269" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col2" size="0.168 0.4866 0.0125" pos="0 0 0.1075" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col3" size="0.168 0.4866 0.0125" pos="0 0 0.5347" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col4" size="0.168 0.4866 0.0125" pos="0 0 0.9619" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col5" size="0.168 0.4866 0.0125" pos="0 0 1.3891" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col6" size="0.168 0.4866 0.0125" pos="0 0 1.8413" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.2473 8.0238 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/shelf/0/root">
        <geom name="clutter/shelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.297 0.324 0.358 1" mesh="clutter/shelf/0/visual0"/>
        <geom name="clutter/shelf/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.831 0.714 0.565 1" mesh="clutter/shelf/0/visual1"/>
        <geom name="clutter/shelf/0/col0" size="0.1538 0.0125 0.6658" pos="0 -0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col1" size="0.1538 0.0125 0.6658" pos="0 0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col2" size="0.1538 0.4876 0.05" pos="0 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col3" size="0.1538 0.4626 0.0125" pos="0 0 0.4897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col4" size="0.1538 0.4626 0.0125" pos="0 0 0.8918" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col5" size="0.1538 0.4626 0.0125" pos="0 0 1.319" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.8617 5.8015 0" quat="0.707107 0 0 0.707107">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.12 0.122 0.13 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.227 0.226 0.246 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.8332 5.78 0" quat="0.707107 0 0 0.707107">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.195 0.267 0.394 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.418 0.401 0.377 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.719 0.56 0.301 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.728 5.791 0" quat="0.707107 0 0 0.707107">
      <body name="obj/oven/0/root">
        <geom name="obj/oven/0/visual0" pos="-3.98986e-17 8.47033e-21 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.859 0.842 0.775 1" mesh="obj/oven/0/visual0"/>
        <geom name="obj/oven/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.057 0.057 0.067 1" mesh="obj/oven/0/visual1"/>
        <geom name="obj/oven/0/col0" size="0.31 0.2962 0.4583" pos="-0.011 0 0.4583" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.4323 5.78 0" quat="0.707107 0 0 0.707107">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.907 0.913 0.878 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.2 0.202 0.214 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.309 0.308 0.334 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.8493 1.3954 0">
      <body name="obj/dining_table/0/root">
        <geom name="obj/dining_table/0/visual0" pos="0 0 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.336 0.227 0.145 1" mesh="obj/dining_table/0/visual0"/>
        <geom name="obj/dining_table/0/col0" size="0.4399 0.6821 0.0575" pos="0 0 0.6732" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col1" size="0.03 0.03 0.3078" pos="-0.3699 -0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col2" size="0.03 0.03 0.3078" pos="-0.3699 0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col3" size="0.03 0.03 0.3078" pos="0.3699 -0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col4" size="0.03 0.03 0.3078" pos="0.3699 0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.1576 1.0544 0">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.318 0.209 0.133 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.618 0.561 0.459 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.541 1.7364 0" quat="0 0 0 -1">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.767 0.595 0.416 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.59 0.529 0.426 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.1576 1.7364 0">
      <body name="obj/chair/2/root">
        <geom name="obj/chair/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.607 0.453 0.287 1" mesh="obj/chair/2/visual0"/>
        <geom name="obj/chair/2/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.469 0.49 0.524 1" mesh="obj/chair/2/visual1"/>
        <geom name="obj/chair/2/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.541 1.0544 0" quat="0 0 0 -1">
      <body name="obj/chair/3/root">
        <geom name="obj/chair/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.519 0.346 0.209 1" mesh="obj/chair/3/visual0"/>
        <geom name="obj/chair/3/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.679 0.62 0.527 1" mesh="obj/chair/3/visual1"/>
        <geom name="obj/chair/3/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.8493 1.3954 0">
      <body name="clutter/rug/0/root">
        <geom name="clutter/rug/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.529 0.432 1" mesh="clutter/rug/0/visual0"/>
        <geom name="clutter/rug/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.264 0.341 0.499 1" mesh="clutter/rug/0/visual1"/>
      </body>
    </frame>
    <frame pos="3.7462 0.2538 0" quat="0 0 0 1">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.186 0.186 0.207 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.16 0.346 0.15 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.8368 10.7416 0" quat="0 0 0 1">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="2.77556e-16 1.13659e-17 -1.16573e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.915 0.942 0.944 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" pos="-4.23273e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.925 0.928 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/col0" size="0.2483 0.1839 0.22" pos="0.09 0 0.22" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.0975 0.205 0.2041" pos="-0.2458 0 0.5841" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.9898 10.23 0" quat="0.707107 0 0 0.707107">
      <body name="obj/sink/1/root">
        <geom name="obj/sink/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.885 0.859 0.823 1" mesh="obj/sink/1/visual0"/>
        <geom name="obj/sink/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.666 0.641 0.585 1" mesh="obj/sink/1/visual1"/>
        <geom name="obj/sink/1/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.698 0.717 0.738 1" mesh="obj/sink/1/visual2"/>
        <geom name="obj/sink/1/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/1/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.225 8.132 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.468 0.289 0.176 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.754 0.787 0.825 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.543 0.237 0.199 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.2929 7.3138 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.425 0.272 0.162 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.833 0.852 0.859 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.1571 7.3138 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/side_table/1/root">
        <geom name="clutter/side_table/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.429 0.267 0.164 1" mesh="clutter/side_table/1/visual0"/>
        <geom name="clutter/side_table/1/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.084 0.084 0.095 1" mesh="clutter/side_table/1/visual1"/>
        <geom name="clutter/side_table/1/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.225 4.832 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.801 0.688 0.545 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.865 0.853 0.81 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.575 0.254 0.21 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.1571 4.0138 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/side_table/2/root">
        <geom name="clutter/side_table/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.569 0.384 0.228 1" mesh="clutter/side_table/2/visual0"/>
        <geom name="clutter/side_table/2/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.084 0.083 0.094 1" mesh="clutter/side_table/2/visual1"/>
        <geom name="clutter/side_table/2/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.225 4.832 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/rug/1/root">
        <geom name="clutter/rug/1/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.292 0.407 0.305 1" mesh="clutter/rug/1/visual0"/>
        <geom name="clutter/rug/1/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.362 0.36 0.381 1" mesh="clutter/rug/1/visual1"/>
      </body>
    </frame>
    <frame pos="8.8813 4.938 0" quat="0 0 0 1">
      <body name="clutter/wardrobe/0/root">
        <geom name="clutter/wardrobe/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.331 0.218 0.138 1" mesh="clutter/wardrobe/0/visual0"/>
        <geom name="clutter/wardrobe/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.078 0.076 0.087 1" mesh="clutter/wardrobe/0/visual1"/>
        <geom name="clutter/wardrobe/0/col0" size="0.2912 0.5148 1.0424" pos="-0.0075 0 1.0424" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.0262 6.4407 0" quat="0 0 0 1">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.598 0.246 0.196 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.31 0.511 0.228 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.8761 2.4574 0" quat="0 0 0 1">
      <body name="obj/toilet/1/root">
        <geom name="obj/toilet/1/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.952 0.965 0.951 1" mesh="obj/toilet/1/visual0"/>
        <geom name="obj/toilet/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.558 0.631 0.518 1" mesh="obj/toilet/1/visual1"/>
        <geom name="obj/toilet/1/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.709 0.739 0.752 1" mesh="obj/toilet/1/visual2"/>
        <geom name="obj/toilet/1/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/1/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.6206 2.43 0" quat="0.707107 0 0 0.707107">
      <body name="obj/sink/2/root">
        <geom name="obj/sink/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.789 0.739 0.635 1" mesh="obj/sink/2/visual0"/>
        <geom name="obj/sink/2/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.202 0.2 0.211 1" mesh="obj/sink/2/visual1"/>
        <geom name="obj/sink/2/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.799 0.825 0.827 1" mesh="obj/sink/2/visual2"/>
        <geom name="obj/sink/2/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/2/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.9462 0.2538 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.21 0.363 0.63 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.209 0.419 0.169 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.7165 11.3802 0.9744" quat="0.707105 0 0 0.707108">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.702 0.771 0.782 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.91 0.884 0.787 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.751 0.76 0.782 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.3762 11.2953 0.9744" quat="0.707105 0 0 0.707108">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.714 0.394 0.245 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.262 0.146 0.072 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.7491 11.3302 0.12" quat="0.707105 0 0 0.707108">
      <body name="obj/potted_plant/3/root">
        <geom name="obj/potted_plant/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.199 0.347 0.592 1" mesh="obj/potted_plant/3/visual0"/>
        <geom name="obj/potted_plant/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.304 0.51 0.22 1" mesh="obj/potted_plant/3/visual1"/>
        <geom name="obj/potted_plant/3/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/3/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.4785 11.3487 0.5472" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.72 0.584 0.43 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.081 0.07 0.071 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="1 0.946 0.853 1" mesh="obj/book/0/visual2"/>
        <geom name="obj/book/0/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.8703 11.3186 1.8538" quat="0.971314 0 0 0.2378">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.926 0.935 0.92 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.284 0.48 0.206 1" mesh="obj/vase/0/visual1"/>
        <geom name="obj/vase/0/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.6906 11.3071 0.5472" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/1/root">
        <geom name="obj/book/1/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.155 0.358 0.206 1" mesh="obj/book/1/visual0"/>
        <geom name="obj/book/1/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.77 0.617 0.445 1" mesh="obj/book/1/visual1"/>
        <geom name="obj/book/1/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.94 0.887 0.795 1" mesh="obj/book/1/visual2"/>
        <geom name="obj/book/1/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.8567 11.2613 1.4016" quat="0.707105 0 0 0.707108">
      <body name="obj/vase/1/root">
        <geom name="obj/vase/1/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.68 0.371 0.237 1" mesh="obj/vase/1/visual0"/>
        <geom name="obj/vase/1/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.2025 11.3115 1.4016" quat="0.707105 0 0 0.707108">
      <body name="obj/book/2/root">
        <geom name="obj/book/2/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.762 0.62 0.443 1" mesh="obj/book/2/visual0"/>
        <geom name="obj/book/2/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.879 0.858 0.745 1" mesh="obj/book/2/visual1"/>
        <geom name="obj/book/2/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.434 11.3195 0.12" quat="0.707105 0 0 0.707108">
      <body name="obj/cup/1/root">
        <geom name="obj/cup/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.577 0.245 0.193 1" mesh="obj/cup/1/visual0"/>
        <geom name="obj/cup/1/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.259 0.145 0.074 1" mesh="obj/cup/1/visual1"/>
        <geom name="obj/cup/1/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.5729 8.0475 0.5022" quat="0.707105 0 0 0.707108">
      <body name="obj/vase/2/root">
        <geom name="obj/vase/2/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.88 0.844 0.762 1" mesh="obj/vase/2/visual0"/>
        <geom name="obj/vase/2/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.2258 8.0558 0.5022" quat="0.707105 0 0 0.707108">
      <body name="obj/vase/3/root">
        <geom name="obj/vase/3/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.697 0.372 0.235 1" mesh="obj/vase/3/visual0"/>
        <geom name="obj/vase/3/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.1369 8.0569 1.3315" quat="0.959097 0 0 0.283076">
      <body name="obj/cup/2/root">
        <geom name="obj/cup/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.206 0.361 0.605 1" mesh="obj/cup/2/visual0"/>
        <geom name="obj/cup/2/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.183 0.102 0.05 1" mesh="obj/cup/2/visual1"/>
        <geom name="obj/cup/2/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.6008 8.0281 1.3315" quat="0.856137 0 0 0.51675">
      <body name="obj/vase/4/root">
        <geom name="obj/vase/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.57 0.237 0.186 1" mesh="obj/vase/4/visual0"/>
        <geom name="obj/vase/4/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.371 0.164 1" mesh="obj/vase/4/visual1"/>
        <geom name="obj/vase/4/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.5369 8.0485 0.9043" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/3/root">
        <geom name="obj/book/3/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.07 0.068 1" mesh="obj/book/3/visual0"/>
        <geom name="obj/book/3/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.078 0.069 0.069 1" mesh="obj/book/3/visual1"/>
        <geom name="obj/book/3/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.869 0.816 0.732 1" mesh="obj/book/3/visual2"/>
        <geom name="obj/book/3/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.9076 8.0388 1.3315" quat="0.496443 0 0 -0.868069">
      <body name="obj/vase/5/root">
        <geom name="obj/vase/5/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.958 0.971 0.949 1" mesh="obj/vase/5/visual0"/>
        <geom name="obj/vase/5/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.219 0.448 0.179 1" mesh="obj/vase/5/visual1"/>
        <geom name="obj/vase/5/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.6501 1.8655 0.7307" quat="0.44976 0 0 -0.89315">
      <body name="obj/book/4/root">
        <geom name="obj/book/4/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.387 0.116 0.096 1" mesh="obj/book/4/visual0"/>
        <geom name="obj/book/4/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.55 0.327 0.179 1" mesh="obj/book/4/visual1"/>
        <geom name="obj/book/4/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.973 0.961 0.856 1" mesh="obj/book/4/visual2"/>
        <geom name="obj/book/4/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.9734 1.9206 0.7307" quat="0.996709 0 0 -0.081061">
      <body name="obj/potted_plant/4/root">
        <geom name="obj/potted_plant/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.308 0.47 0.392 1" mesh="obj/potted_plant/4/visual0"/>
        <geom name="obj/potted_plant/4/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.315 0.528 0.234 1" mesh="obj/potted_plant/4/visual1"/>
        <geom name="obj/potted_plant/4/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/4/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.1934 4.0248 0.5462" quat="0.733798 0 0 -0.679367">
      <body name="clutter/table_lamp/0/root">
        <geom name="clutter/table_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.858 0.839 0.762 1" mesh="clutter/table_lamp/0/visual0"/>
        <geom name="clutter/table_lamp/0/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.882 0.852 0.817 1" mesh="clutter/table_lamp/0/visual1"/>
        <geom name="clutter/table_lamp/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.295 0.296 0.319 1" mesh="clutter/table_lamp/0/visual2"/>
        <geom name="clutter/table_lamp/0/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/0/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
