<mujoco model="Ventnor">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.364 0.364 0.364" diffuse="0.318 0.318 0.318" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="clutter/rug/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="clutter/bookshelf/0/main"/>
    <default class="clutter/cabinet/0/main"/>
    <default class="obj/dining_table/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="obj/chair/2/main"/>
    <default class="clutter/rug/1/main"/>
    <default class="clutter/cabinet/1/main"/>
    <default class="clutter/bookshelf/1/main"/>
    <default class="clutter/floor_lamp/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/oven/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="clutter/wardrobe/0/main"/>
    <default class="clutter/dresser/0/main"/>
    <default class="clutter/floor_lamp/1/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/1/main"/>
    <default class="obj/bed/1/main"/>
    <default class="clutter/side_table/1/main"/>
    <default class="clutter/wardrobe/1/main"/>
    <default class="clutter/dresser/1/main"/>
    <default class="obj/tv/1/main"/>
    <default class="clutter/floor_lamp/2/main"/>
    <default class="obj/bed/2/main"/>
    <default class="clutter/side_table/2/main"/>
    <default class="clutter/rug/2/main"/>
    <default class="clutter/wardrobe/2/main"/>
    <default class="clutter/shelf/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/clock/0/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/book/1/main"/>
    <default class="obj/book/2/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="obj/vase/1/main"/>
    <default class="obj/cup/1/main"/>
    <default class="obj/cup/2/main"/>
    <default class="obj/vase/2/main"/>
    <default class="obj/cup/3/main"/>
    <default class="obj/vase/3/main"/>
    <default class="obj/vase/4/main"/>
    <default class="obj/book/3/main"/>
    <default class="obj/book/4/main"/>
    <default class="obj/book/5/main"/>
    <default class="obj/book/6/main"/>
    <default class="obj/book/7/main"/>
    <default class="obj/cup/4/main"/>
    <default class="obj/bottle/1/main"/>
    <default class="obj/book/8/main"/>
    <default class="obj/book/9/main"/>
    <default class="clutter/table_lamp/0/main"/>
    <default class="obj/vase/5/main"/>
    <default class="obj/vase/6/main"/>
    <default class="obj/vase/7/main"/>
    <default class="obj/bottle/2/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="wood_1" file="wood_1.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="wood_0" file="wood_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_1" file="tiles_1.png"/>
    <texture type="2d" colorspace="linear" name="tiles_0" file="tiles_0.png"/>
    <texture type="2d" colorspace="linear" name="carpet_0" file="carpet_0.png"/>
    <material name="struct/room0/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.741 0.515 0.353 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.875 0.842 0.931 1"/>
    <material name="struct/room1/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.945 0.801 0.678 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.981 0.989 0.97 1"/>
    <material name="struct/room2/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.927 0.971 0.947 1"/>
    <material name="struct/room2/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.896 0.84 0.846 1"/>
    <material name="struct/room3/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.735 0.514 0.369 1"/>
    <material name="struct/room3/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.699 0.748 0.848 1"/>
    <material name="struct/room4/floor" texture="tiles_0" texrepeat="0.833333 0.833333" texuniform="true" specular="0.1" shininess="0.2" rgba="0.954 0.919 0.94 1"/>
    <material name="struct/room4/walls" texture="tiles_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.892 0.829 0.757 1"/>
    <material name="struct/room5/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.515 0.597 0.465 1"/>
    <material name="struct/room5/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.848 0.924 0.825 1"/>
    <material name="struct/room6/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.793 0.733 0.685 1"/>
    <material name="struct/room6/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.94 0.913 0.865 1"/>
    <material name="struct/room7/floor" texture="tiles_0" texrepeat="0.833333 0.833333" texuniform="true" specular="0.1" shininess="0.2" rgba="0.785 0.538 0.431 1"/>
    <material name="struct/room7/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.935 0.887 0.791 1"/>
    <mesh name="struct/room0/walls" vertex="7.25 0 0 7.25 0 2.5 7.25 0.05 0 7.25 0.05 2.5 11.95 0 0 11.95 0 2.5 11.95 0.05 0 11.95 0.05 2.5 7.25 5.95 0 7.25 5.95 2.5 7.25 6 0 7.25 6 2.5 8.65 5.95 0 8.65 5.95 2.5 8.65 6 0 8.65 6 2.5 8.55 5.95 0 8.55 5.95 2.5 8.55 6 0 8.55 6 2.5 9.145 5.95 0 9.145 5.95 2.5 9.145 6 0 9.145 6 2.5 10.045 5.95 0 10.045 5.95 2.5 10.045 6 0 10.045 6 2.5 11.95 5.95 0 11.95 5.95 2.5 11.95 6 0 11.95 6 2.5 9.095 5.95 2.1 9.095 5.95 2.5 9.095 6 2.1 9.095 6 2.5 10.095 5.95 2.1 10.095 5.95 2.5 10.095 6 2.1 10.095 6 2.5 7.3 -0.05 0 7.3 -0.05 2.5 7.3 0.514 0 7.3 0.514 2.5 7.35 -0.05 0 7.35 -0.05 2.5 7.35 0.514 0 7.35 0.514 2.5 7.3 1.414 0 7.3 1.414 2.5 7.3 4.6 0 7.3 4.6 2.5 7.35 1.414 0 7.35 1.414 2.5 7.35 4.6 0 7.35 4.6 2.5 7.3 0.464 2.1 7.3 0.464 2.5 7.3 1.464 2.1 7.3 1.464 2.5 7.35 0.464 2.1 7.35 0.464 2.5 7.35 1.464 2.1 7.35 1.464 2.5 7.3 4.5 0 7.3 4.5 2.5 7.3 4.65 0 7.3 4.65 2.5 7.35 4.5 0 7.35 4.5 2.5 7.35 4.65 0 7.35 4.65 2.5 7.3 5.9 0 7.3 5.9 2.5 7.3 6.05 0 7.3 6.05 2.5 7.35 5.9 0 7.35 5.9 2.5 7.35 6.05 0 7.35 6.05 2.5 11.85 -0.05 0 11.85 -0.05 2.5 11.85 6.05 0 11.85 6.05 2.5 11.9 -0.05 0 11.9 -0.05 2.5 11.9 6.05 0 11.9 6.05 2.5" texcoord="3.625 0 3.625 1.25 3.65 0 3.65 1.25 5.975 0 5.975 1.25 6 0 6 1.25 6.6 0 6.6 1.25 6.625 0 6.625 1.25 7.3 0 7.3 1.25 7.325 0 7.325 1.25 7.25 0 7.25 1.25 7.275 0 7.275 1.25 7.5475 0 7.5475 1.25 7.5725 0 7.5725 1.25 7.9975 0 7.9975 1.25 8.0225 0 8.0225 1.25 8.95 0 8.95 1.25 8.975 0 8.975 1.25 7.5225 1.05 7.5225 1.25 7.5475 1.05 7.5475 1.25 8.0225 1.05 8.0225 1.25 8.0475 1.05 8.0475 1.25 3.625 0 3.625 1.25 3.907 0 3.907 1.25 3.65 0 3.65 1.25 3.932 0 3.932 1.25 4.357 0 4.357 1.25 5.95 0 5.95 1.25 4.382 0 4.382 1.25 5.975 0 5.975 1.25 3.882 1.05 3.882 1.25 4.382 1.05 4.382 1.25 3.907 1.05 3.907 1.25 4.407 1.05 4.407 1.25 5.9 0 5.9 1.25 5.975 0 5.975 1.25 5.925 0 5.925 1.25 6 0 6 1.25 6.6 0 6.6 1.25 6.675 0 6.675 1.25 6.625 0 6.625 1.25 6.7 0 6.7 1.25 5.9 0 5.9 1.25 8.95 0 8.95 1.25 5.925 0 5.925 1.25 8.975 0 8.975 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86"/>
    <mesh name="struct/room1/walls" vertex="4.3 0 0 4.3 0 2.5 4.3 0.05 0 4.3 0.05 2.5 7.35 0 0 7.35 0 2.5 7.35 0.05 0 7.35 0.05 2.5 4.3 4.5 0 4.3 4.5 2.5 4.3 4.55 0 4.3 4.55 2.5 7.35 4.5 0 7.35 4.5 2.5 7.35 4.55 0 7.35 4.55 2.5 4.35 -0.05 0 4.35 -0.05 2.5 4.35 4.6 0 4.35 4.6 2.5 4.4 -0.05 0 4.4 -0.05 2.5 4.4 4.6 0 4.4 4.6 2.5 7.25 -0.05 0 7.25 -0.05 2.5 7.25 0.514 0 7.25 0.514 2.5 7.3 -0.05 0 7.3 -0.05 2.5 7.3 0.514 0 7.3 0.514 2.5 7.25 1.414 0 7.25 1.414 2.5 7.25 4.6 0 7.25 4.6 2.5 7.3 1.414 0 7.3 1.414 2.5 7.3 4.6 0 7.3 4.6 2.5 7.25 0.464 2.1 7.25 0.464 2.5 7.25 1.464 2.1 7.25 1.464 2.5 7.3 0.464 2.1 7.3 0.464 2.5 7.3 1.464 2.1 7.3 1.464 2.5" texcoord="2.15 0 2.15 1.25 2.175 0 2.175 1.25 3.675 0 3.675 1.25 3.7 0 3.7 1.25 4.4 0 4.4 1.25 4.425 0 4.425 1.25 5.925 0 5.925 1.25 5.95 0 5.95 1.25 2.15 0 2.15 1.25 4.475 0 4.475 1.25 2.175 0 2.175 1.25 4.5 0 4.5 1.25 3.6 0 3.6 1.25 3.882 0 3.882 1.25 3.625 0 3.625 1.25 3.907 0 3.907 1.25 4.332 0 4.332 1.25 5.925 0 5.925 1.25 4.357 0 4.357 1.25 5.95 0 5.95 1.25 3.857 1.05 3.857 1.25 4.357 1.05 4.357 1.25 3.882 1.05 3.882 1.25 4.382 1.05 4.382 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 4.4 0 0 4.4 0 2.5 4.4 0.05 0 4.4 0.05 2.5 -0.05 4.5 0 -0.05 4.5 2.5 -0.05 4.55 0 -0.05 4.55 2.5 1.503 4.5 0 1.503 4.5 2.5 1.503 4.55 0 1.503 4.55 2.5 2.403 4.5 0 2.403 4.5 2.5 2.403 4.55 0 2.403 4.55 2.5 4.4 4.5 0 4.4 4.5 2.5 4.4 4.55 0 4.4 4.55 2.5 1.453 4.5 2.1 1.453 4.5 2.5 1.453 4.55 2.1 1.453 4.55 2.5 2.453 4.5 2.1 2.453 4.5 2.5 2.453 4.55 2.1 2.453 4.55 2.5 0 -0.05 0 0 -0.05 2.5 0 4.6 0 0 4.6 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 4.6 0 0.05 4.6 2.5 4.3 -0.05 0 4.3 -0.05 2.5 4.3 4.6 0 4.3 4.6 2.5 4.35 -0.05 0 4.35 -0.05 2.5 4.35 4.6 0 4.35 4.6 2.5" texcoord="-0.025 0 -0.025 1.25 0 0 0 1.25 2.2 0 2.2 1.25 2.225 0 2.225 1.25 2.225 0 2.225 1.25 2.25 0 2.25 1.25 3.0015 0 3.0015 1.25 3.0265 0 3.0265 1.25 3.4515 0 3.4515 1.25 3.4765 0 3.4765 1.25 4.45 0 4.45 1.25 4.475 0 4.475 1.25 2.9765 1.05 2.9765 1.25 3.0015 1.05 3.0015 1.25 3.4765 1.05 3.4765 1.25 3.5015 1.05 3.5015 1.25 -0.025 0 -0.025 1.25 2.3 0 2.3 1.25 0 0 0 1.25 2.325 0 2.325 1.25 2.125 0 2.125 1.25 4.45 0 4.45 1.25 2.15 0 2.15 1.25 4.475 0 4.475 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="8.55 6 0 8.55 6 2.5 8.55 6.05 0 8.55 6.05 2.5 9.145 6 0 9.145 6 2.5 9.145 6.05 0 9.145 6.05 2.5 10.045 6 0 10.045 6 2.5 10.045 6.05 0 10.045 6.05 2.5 11.95 6 0 11.95 6 2.5 11.95 6.05 0 11.95 6.05 2.5 9.095 6 2.1 9.095 6 2.5 9.095 6.05 2.1 9.095 6.05 2.5 10.095 6 2.1 10.095 6 2.5 10.095 6.05 2.1 10.095 6.05 2.5 8.55 9.4 0 8.55 9.4 2.5 8.55 9.45 0 8.55 9.45 2.5 11.95 9.4 0 11.95 9.4 2.5 11.95 9.45 0 11.95 9.45 2.5 8.6 5.95 0 8.6 5.95 2.5 8.6 7.729 0 8.6 7.729 2.5 8.65 5.95 0 8.65 5.95 2.5 8.65 7.729 0 8.65 7.729 2.5 8.6 8.629 0 8.6 8.629 2.5 8.6 9.5 0 8.6 9.5 2.5 8.65 8.629 0 8.65 8.629 2.5 8.65 9.5 0 8.65 9.5 2.5 8.6 7.679 2.1 8.6 7.679 2.5 8.6 8.679 2.1 8.6 8.679 2.5 8.65 7.679 2.1 8.65 7.679 2.5 8.65 8.679 2.1 8.65 8.679 2.5 11.85 5.95 0 11.85 5.95 2.5 11.85 9.5 0 11.85 9.5 2.5 11.9 5.95 0 11.9 5.95 2.5 11.9 9.5 0 11.9 9.5 2.5" texcoord="7.275 0 7.275 1.25 7.3 0 7.3 1.25 7.5725 0 7.5725 1.25 7.5975 0 7.5975 1.25 8.0225 0 8.0225 1.25 8.0475 0 8.0475 1.25 8.975 0 8.975 1.25 9 0 9 1.25 7.5475 1.05 7.5475 1.25 7.5725 1.05 7.5725 1.25 8.0475 1.05 8.0475 1.25 8.0725 1.05 8.0725 1.25 8.975 0 8.975 1.25 9 0 9 1.25 10.675 0 10.675 1.25 10.7 0 10.7 1.25 7.275 0 7.275 1.25 8.1645 0 8.1645 1.25 7.3 0 7.3 1.25 8.1895 0 8.1895 1.25 8.6145 0 8.6145 1.25 9.05 0 9.05 1.25 8.6395 0 8.6395 1.25 9.075 0 9.075 1.25 8.1395 1.05 8.1395 1.25 8.6395 1.05 8.6395 1.25 8.1645 1.05 8.1645 1.25 8.6645 1.05 8.6645 1.25 8.9 0 8.9 1.25 10.675 0 10.675 1.25 8.925 0 8.925 1.25 10.7 0 10.7 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room4/walls" vertex="6.65 6 0 6.65 6 2.5 6.65 6.05 0 6.65 6.05 2.5 7.35 6 0 7.35 6 2.5 7.35 6.05 0 7.35 6.05 2.5 7.25 6 0 7.25 6 2.5 7.25 6.05 0 7.25 6.05 2.5 8.65 6 0 8.65 6 2.5 8.65 6.05 0 8.65 6.05 2.5 6.65 9.4 0 6.65 9.4 2.5 6.65 9.45 0 6.65 9.45 2.5 8.65 9.4 0 8.65 9.4 2.5 8.65 9.45 0 8.65 9.45 2.5 6.7 5.95 0 6.7 5.95 2.5 6.7 9.5 0 6.7 9.5 2.5 6.75 5.95 0 6.75 5.95 2.5 6.75 9.5 0 6.75 9.5 2.5 8.55 5.95 0 8.55 5.95 2.5 8.55 7.729 0 8.55 7.729 2.5 8.6 5.95 0 8.6 5.95 2.5 8.6 7.729 0 8.6 7.729 2.5 8.55 8.629 0 8.55 8.629 2.5 8.55 9.5 0 8.55 9.5 2.5 8.6 8.629 0 8.6 8.629 2.5 8.6 9.5 0 8.6 9.5 2.5 8.55 7.679 2.1 8.55 7.679 2.5 8.55 8.679 2.1 8.55 8.679 2.5 8.6 7.679 2.1 8.6 7.679 2.5 8.6 8.679 2.1 8.6 8.679 2.5" texcoord="10.5417 0 10.5417 2.0833 10.5833 0 10.5833 2.0833 11.125 0 11.125 2.0833 11.1667 0 11.1667 2.0833 11.0417 0 11.0417 2.0833 11.0833 0 11.0833 2.0833 12.2083 0 12.2083 2.0833 12.25 0 12.25 2.0833 13.375 0 13.375 2.0833 13.4167 0 13.4167 2.0833 15.0417 0 15.0417 2.0833 15.0833 0 15.0833 2.0833 10.5417 0 10.5417 2.0833 13.5 0 13.5 2.0833 10.5833 0 10.5833 2.0833 13.5417 0 13.5417 2.0833 12.0833 0 12.0833 2.0833 13.5658 0 13.5658 2.0833 12.125 0 12.125 2.0833 13.6075 0 13.6075 2.0833 14.3158 0 14.3158 2.0833 15.0417 0 15.0417 2.0833 14.3575 0 14.3575 2.0833 15.0833 0 15.0833 2.0833 13.5242 1.75 13.5242 2.0833 14.3575 1.75 14.3575 2.0833 13.5658 1.75 13.5658 2.0833 14.3992 1.75 14.3992 2.0833" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room5/walls" vertex="3.15 6 0 3.15 6 2.5 3.15 6.05 0 3.15 6.05 2.5 5.233 6 0 5.233 6 2.5 5.233 6.05 0 5.233 6.05 2.5 6.133 6 0 6.133 6 2.5 6.133 6.05 0 6.133 6.05 2.5 6.75 6 0 6.75 6 2.5 6.75 6.05 0 6.75 6.05 2.5 5.183 6 2.1 5.183 6 2.5 5.183 6.05 2.1 5.183 6.05 2.5 6.183 6 2.1 6.183 6 2.5 6.183 6.05 2.1 6.183 6.05 2.5 3.15 9.4 0 3.15 9.4 2.5 3.15 9.45 0 3.15 9.45 2.5 6.75 9.4 0 6.75 9.4 2.5 6.75 9.45 0 6.75 9.45 2.5 3.2 5.95 0 3.2 5.95 2.5 3.2 9.5 0 3.2 9.5 2.5 3.25 5.95 0 3.25 5.95 2.5 3.25 9.5 0 3.25 9.5 2.5 6.65 5.95 0 6.65 5.95 2.5 6.65 9.5 0 6.65 9.5 2.5 6.7 5.95 0 6.7 5.95 2.5 6.7 9.5 0 6.7 9.5 2.5" texcoord="4.575 0 4.575 1.25 4.6 0 4.6 1.25 5.6165 0 5.6165 1.25 5.6415 0 5.6415 1.25 6.0665 0 6.0665 1.25 6.0915 0 6.0915 1.25 6.375 0 6.375 1.25 6.4 0 6.4 1.25 5.5915 1.05 5.5915 1.25 5.6165 1.05 5.6165 1.25 6.0915 1.05 6.0915 1.25 6.1165 1.05 6.1165 1.25 6.275 0 6.275 1.25 6.3 0 6.3 1.25 8.075 0 8.075 1.25 8.1 0 8.1 1.25 4.575 0 4.575 1.25 6.35 0 6.35 1.25 4.6 0 4.6 1.25 6.375 0 6.375 1.25 6.3 0 6.3 1.25 8.075 0 8.075 1.25 6.325 0 6.325 1.25 8.1 0 8.1 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room6/walls" vertex="-0.05 6 0 -0.05 6 2.5 -0.05 6.05 0 -0.05 6.05 2.5 0.493 6 0 0.493 6 2.5 0.493 6.05 0 0.493 6.05 2.5 1.393 6 0 1.393 6 2.5 1.393 6.05 0 1.393 6.05 2.5 3.25 6 0 3.25 6 2.5 3.25 6.05 0 3.25 6.05 2.5 0.443 6 2.1 0.443 6 2.5 0.443 6.05 2.1 0.443 6.05 2.5 1.443 6 2.1 1.443 6 2.5 1.443 6.05 2.1 1.443 6.05 2.5 -0.05 9.4 0 -0.05 9.4 2.5 -0.05 9.45 0 -0.05 9.45 2.5 3.25 9.4 0 3.25 9.4 2.5 3.25 9.45 0 3.25 9.45 2.5 0 5.95 0 0 5.95 2.5 0 9.5 0 0 9.5 2.5 0.05 5.95 0 0.05 5.95 2.5 0.05 9.5 0 0.05 9.5 2.5 3.15 5.95 0 3.15 5.95 2.5 3.15 9.5 0 3.15 9.5 2.5 3.2 5.95 0 3.2 5.95 2.5 3.2 9.5 0 3.2 9.5 2.5" texcoord="2.975 0 2.975 1.25 3 0 3 1.25 3.2465 0 3.2465 1.25 3.2715 0 3.2715 1.25 3.6965 0 3.6965 1.25 3.7215 0 3.7215 1.25 4.625 0 4.625 1.25 4.65 0 4.65 1.25 3.2215 1.05 3.2215 1.25 3.2465 1.05 3.2465 1.25 3.7215 1.05 3.7215 1.25 3.7465 1.05 3.7465 1.25 4.675 0 4.675 1.25 4.7 0 4.7 1.25 6.325 0 6.325 1.25 6.35 0 6.35 1.25 2.975 0 2.975 1.25 4.75 0 4.75 1.25 3 0 3 1.25 4.775 0 4.775 1.25 4.55 0 4.55 1.25 6.325 0 6.325 1.25 4.575 0 4.575 1.25 6.35 0 6.35 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room7/walls" vertex="-0.05 4.55 0 -0.05 4.55 2.5 -0.05 4.6 0 -0.05 4.6 2.5 1.503 4.55 0 1.503 4.55 2.5 1.503 4.6 0 1.503 4.6 2.5 2.403 4.55 0 2.403 4.55 2.5 2.403 4.6 0 2.403 4.6 2.5 4.4 4.55 0 4.4 4.55 2.5 4.4 4.6 0 4.4 4.6 2.5 1.453 4.55 2.1 1.453 4.55 2.5 1.453 4.6 2.1 1.453 4.6 2.5 2.453 4.55 2.1 2.453 4.55 2.5 2.453 4.6 2.1 2.453 4.6 2.5 4.3 4.55 0 4.3 4.55 2.5 4.3 4.6 0 4.3 4.6 2.5 7.35 4.55 0 7.35 4.55 2.5 7.35 4.6 0 7.35 4.6 2.5 -0.05 5.95 0 -0.05 5.95 2.5 -0.05 6 0 -0.05 6 2.5 0.493 5.95 0 0.493 5.95 2.5 0.493 6 0 0.493 6 2.5 1.393 5.95 0 1.393 5.95 2.5 1.393 6 0 1.393 6 2.5 3.25 5.95 0 3.25 5.95 2.5 3.25 6 0 3.25 6 2.5 0.443 5.95 2.1 0.443 5.95 2.5 0.443 6 2.1 0.443 6 2.5 1.443 5.95 2.1 1.443 5.95 2.5 1.443 6 2.1 1.443 6 2.5 3.15 5.95 0 3.15 5.95 2.5 3.15 6 0 3.15 6 2.5 5.233 5.95 0 5.233 5.95 2.5 5.233 6 0 5.233 6 2.5 6.133 5.95 0 6.133 5.95 2.5 6.133 6 0 6.133 6 2.5 6.75 5.95 0 6.75 5.95 2.5 6.75 6 0 6.75 6 2.5 5.183 5.95 2.1 5.183 5.95 2.5 5.183 6 2.1 5.183 6 2.5 6.183 5.95 2.1 6.183 5.95 2.5 6.183 6 2.1 6.183 6 2.5 6.65 5.95 0 6.65 5.95 2.5 6.65 6 0 6.65 6 2.5 7.35 5.95 0 7.35 5.95 2.5 7.35 6 0 7.35 6 2.5 0 4.5 0 0 4.5 2.5 0 6.05 0 0 6.05 2.5 0.05 4.5 0 0.05 4.5 2.5 0.05 6.05 0 0.05 6.05 2.5 7.25 4.5 0 7.25 4.5 2.5 7.25 4.65 0 7.25 4.65 2.5 7.3 4.5 0 7.3 4.5 2.5 7.3 4.65 0 7.3 4.65 2.5 7.25 5.9 0 7.25 5.9 2.5 7.25 6.05 0 7.25 6.05 2.5 7.3 5.9 0 7.3 5.9 2.5 7.3 6.05 0 7.3 6.05 2.5" texcoord="2.25 0 2.25 1.25 2.275 0 2.275 1.25 3.0265 0 3.0265 1.25 3.0515 0 3.0515 1.25 3.4765 0 3.4765 1.25 3.5015 0 3.5015 1.25 4.475 0 4.475 1.25 4.5 0 4.5 1.25 3.0015 1.05 3.0015 1.25 3.0265 1.05 3.0265 1.25 3.5015 1.05 3.5015 1.25 3.5265 1.05 3.5265 1.25 4.425 0 4.425 1.25 4.45 0 4.45 1.25 5.95 0 5.95 1.25 5.975 0 5.975 1.25 2.95 0 2.95 1.25 2.975 0 2.975 1.25 3.2215 0 3.2215 1.25 3.2465 0 3.2465 1.25 3.6715 0 3.6715 1.25 3.6965 0 3.6965 1.25 4.6 0 4.6 1.25 4.625 0 4.625 1.25 3.1965 1.05 3.1965 1.25 3.2215 1.05 3.2215 1.25 3.6965 1.05 3.6965 1.25 3.7215 1.05 3.7215 1.25 4.55 0 4.55 1.25 4.575 0 4.575 1.25 5.5915 0 5.5915 1.25 5.6165 0 5.6165 1.25 6.0415 0 6.0415 1.25 6.0665 0 6.0665 1.25 6.35 0 6.35 1.25 6.375 0 6.375 1.25 5.5665 1.05 5.5665 1.25 5.5915 1.05 5.5915 1.25 6.0665 1.05 6.0665 1.25 6.0915 1.05 6.0915 1.25 6.3 0 6.3 1.25 6.325 0 6.325 1.25 6.65 0 6.65 1.25 6.675 0 6.675 1.25 2.25 0 2.25 1.25 3.025 0 3.025 1.25 2.275 0 2.275 1.25 3.05 0 3.05 1.25 5.875 0 5.875 1.25 5.95 0 5.95 1.25 5.9 0 5.9 1.25 5.975 0 5.975 1.25 6.575 0 6.575 1.25 6.65 0 6.65 1.25 6.6 0 6.6 1.25 6.675 0 6.675 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102 105 107 104 108 105 104 104 107 106 106 108 104 105 111 107 109 105 108 109 111 105 107 111 106 110 108 106 106 111 110 110 109 108 111 109 110"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 4.4 -0.05 0 4.4 -0.05 2.5 4.4 0 0 4.4 0 2.5 4.3 -0.05 0 4.3 -0.05 2.5 4.3 0 0 4.3 0 2.5 7.35 -0.05 0 7.35 -0.05 2.5 7.35 0 0 7.35 0 2.5 7.25 -0.05 0 7.25 -0.05 2.5 7.25 0 0 7.25 0 2.5 11.95 -0.05 0 11.95 -0.05 2.5 11.95 0 0 11.95 0 2.5 -0.05 9.45 0 -0.05 9.45 2.5 -0.05 9.5 0 -0.05 9.5 2.5 3.25 9.45 0 3.25 9.45 2.5 3.25 9.5 0 3.25 9.5 2.5 3.15 9.45 0 3.15 9.45 2.5 3.15 9.5 0 3.15 9.5 2.5 6.75 9.45 0 6.75 9.45 2.5 6.75 9.5 0 6.75 9.5 2.5 6.65 9.45 0 6.65 9.45 2.5 6.65 9.5 0 6.65 9.5 2.5 8.65 9.45 0 8.65 9.45 2.5 8.65 9.5 0 8.65 9.5 2.5 8.55 9.45 0 8.55 9.45 2.5 8.55 9.5 0 8.55 9.5 2.5 11.95 9.45 0 11.95 9.45 2.5 11.95 9.5 0 11.95 9.5 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 4.6 0 -0.05 4.6 2.5 0 -0.05 0 0 -0.05 2.5 0 4.6 0 0 4.6 2.5 -0.05 4.5 0 -0.05 4.5 2.5 -0.05 6.05 0 -0.05 6.05 2.5 0 4.5 0 0 4.5 2.5 0 6.05 0 0 6.05 2.5 -0.05 5.95 0 -0.05 5.95 2.5 -0.05 9.5 0 -0.05 9.5 2.5 0 5.95 0 0 5.95 2.5 0 9.5 0 0 9.5 2.5 11.9 -0.05 0 11.9 -0.05 2.5 11.9 6.05 0 11.9 6.05 2.5 11.95 -0.05 0 11.95 -0.05 2.5 11.95 6.05 0 11.95 6.05 2.5 11.9 5.95 0 11.9 5.95 2.5 11.9 9.5 0 11.9 9.5 2.5 11.95 5.95 0 11.95 5.95 2.5 11.95 9.5 0 11.95 9.5 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="clutter/rug/0/visual0" content_type="model/obj" file="meshes/rug_0_visual0.obj"/>
    <mesh name="clutter/rug/0/visual1" content_type="model/obj" file="meshes/rug_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="clutter/bookshelf/0/visual0" content_type="model/obj" file="meshes/bookshelf_1_visual0.obj"/>
    <mesh name="clutter/bookshelf/0/visual1" content_type="model/obj" file="meshes/bookshelf_1_visual1.obj"/>
    <mesh name="clutter/cabinet/0/visual0" content_type="model/obj" file="meshes/cabinet_0_visual0.obj"/>
    <mesh name="clutter/cabinet/0/visual1" content_type="model/obj" file="meshes/cabinet_0_visual1.obj"/>
    <mesh name="clutter/cabinet/0/visual2" content_type="model/obj" file="meshes/cabinet_0_visual2.obj"/>
    <mesh name="obj/dining_table/0/visual0" content_type="model/obj" file="meshes/dining_table_1_visual0.obj"/>
    <mesh name="obj/dining_table/0/visual1" content_type="model/obj" file="meshes/dining_table_1_visual1.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/1/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="obj/chair/2/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/2/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/2/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="clutter/rug/1/visual0" content_type="model/obj" file="meshes/rug_1_visual0.obj"/>
    <mesh name="clutter/rug/1/visual1" content_type="model/obj" file="meshes/rug_1_visual1.obj"/>
    <mesh name="clutter/cabinet/1/visual0" content_type="model/obj" file="meshes/cabinet_0_visual0.obj"/>
    <mesh name="clutter/cabinet/1/visual1" content_type="model/obj" file="meshes/cabinet_0_visual1.obj"/>
    <mesh name="clutter/cabinet/1/visual2" content_type="model/obj" file="meshes/cabinet_0_visual2.obj"/>
    <mesh name="clutter/bookshelf/1/visual0" content_type="model/obj" file="meshes/bookshelf_0_visual0.obj"/>
    <mesh name="clutter/bookshelf/1/visual1" content_type="model/obj" file="meshes/bookshelf_0_visual1.obj"/>
    <mesh name="clutter/floor_lamp/0/visual0" content_type="model/obj" file="meshes/floor_lamp_0_visual0.obj"/>
    <mesh name="clutter/floor_lamp/0/visual1" content_type="model/obj" file="meshes/floor_lamp_0_visual1.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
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
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/wardrobe/0/visual0" content_type="model/obj" file="meshes/wardrobe_0_visual0.obj"/>
    <mesh name="clutter/wardrobe/0/visual1" content_type="model/obj" file="meshes/wardrobe_0_visual1.obj"/>
    <mesh name="clutter/dresser/0/visual0" content_type="model/obj" file="meshes/dresser_0_visual0.obj"/>
    <mesh name="clutter/dresser/0/visual1" content_type="model/obj" file="meshes/dresser_0_visual1.obj"/>
    <mesh name="clutter/floor_lamp/1/visual0" content_type="model/obj" file="meshes/floor_lamp_0_visual0.obj"/>
    <mesh name="clutter/floor_lamp/1/visual1" content_type="model/obj" file="meshes/floor_lamp_0_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/1/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/1/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="clutter/side_table/1/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/1/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/wardrobe/1/visual0" content_type="model/obj" file="meshes/wardrobe_0_visual0.obj"/>
    <mesh name="clutter/wardrobe/1/visual1" content_type="model/obj" file="meshes/wardrobe_0_visual1.obj"/>
    <mesh name="clutter/dresser/1/visual0" content_type="model/obj" file="meshes/dresser_0_visual0.obj"/>
    <mesh name="clutter/dresser/1/visual1" content_type="model/obj" file="meshes/dresser_0_visual1.obj"/>
    <mesh name="obj/tv/1/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/1/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/1/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="clutter/floor_lamp/2/visual0" content_type="model/obj" file="meshes/floor_lamp_0_visual0.obj"/>
    <mesh name="clutter/floor_lamp/2/visual1" content_type="model/obj" file="meshes/floor_lamp_0_visual1.obj"/>
    <mesh name="obj/bed/2/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/2/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/2/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/side_table/2/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/2/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/rug/2/visual0" content_type="model/obj" file="meshes/rug_1_visual0.obj"/>
    <mesh name="clutter/rug/2/visual1" content_type="model/obj" file="meshes/rug_1_visual1.obj"/>
    <mesh name="clutter/wardrobe/2/visual0" content_type="model/obj" file="meshes/wardrobe_0_visual0.obj"/>
    <mesh name="clutter/wardrobe/2/visual1" content_type="model/obj" file="meshes/wardrobe_0_visual1.obj"/>
    <mesh name="clutter/shelf/0/visual0" content_type="model/obj" file="meshes/shelf_0_visual0.obj"/>
    <mesh name="clutter/shelf/0/visual1" content_type="model/obj" file="meshes/shelf_0_visual1.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/0/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/0/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/book/1/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/1/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/2/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/2/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/2/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/vase/1/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/1/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/cup/1/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/1/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/cup/2/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/2/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/vase/2/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/2/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/cup/3/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/3/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/vase/3/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/vase/4/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/4/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/book/3/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/3/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/4/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/4/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/4/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/5/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/5/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/5/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/6/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/6/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/7/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/7/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/cup/4/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/4/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/bottle/1/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/1/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/1/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/book/8/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/8/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/9/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/9/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/0/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/vase/5/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/vase/6/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/6/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/vase/7/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/bottle/2/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/2/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/2/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="6.95 5.725 0.1" pos="5.95 4.725 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="6 4.775 0.025" pos="5.95 4.725 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="2.225 0.05 1.25" pos="2.175 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.525 0.05 1.25" pos="5.825 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="2.35 0.05 1.25" pos="9.6 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="0.7765 0.05 1.25" pos="0.7265 4.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.9985 0.05 1.25" pos="3.4015 4.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="1.525 0.05 1.25" pos="5.825 4.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.2715 0.05 1.25" pos="0.2215 6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.9285 0.05 1.25" pos="2.3215 6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="1.0415 0.05 1.25" pos="4.1915 6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.3085 0.05 1.25" pos="6.4415 6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.35 0.05 1.25" pos="7 6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.7 0.05 1.25" pos="7.95 6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.2975 0.05 1.25" pos="8.8475 6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.9525 0.05 1.25" pos="10.9975 6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="1.65 0.05 1.25" pos="1.6 9.45 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="1.8 0.05 1.25" pos="4.95 9.45 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="1 0.05 1.25" pos="7.65 9.45 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="1.7 0.05 1.25" pos="10.25 9.45 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 2.325 1.25" pos="0 2.275 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 0.775 1.25" pos="0 5.275 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 1.775 1.25" pos="0 7.725 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="0.05 1.775 1.25" pos="3.2 7.725 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 2.325 1.25" pos="4.35 2.275 1.25" type="box" group="3"/>
    <geom name="struct/wall/col23" size="0.05 1.775 1.25" pos="6.7 7.725 1.25" type="box" group="3"/>
    <geom name="struct/wall/col24" size="0.05 0.282 1.25" pos="7.3 0.232 1.25" type="box" group="3"/>
    <geom name="struct/wall/col25" size="0.05 1.593 1.25" pos="7.3 3.007 1.25" type="box" group="3"/>
    <geom name="struct/wall/col26" size="0.05 0.075 1.25" pos="7.3 4.575 1.25" type="box" group="3"/>
    <geom name="struct/wall/col27" size="0.05 0.075 1.25" pos="7.3 5.975 1.25" type="box" group="3"/>
    <geom name="struct/wall/col28" size="0.05 0.8895 1.25" pos="8.6 6.8395 1.25" type="box" group="3"/>
    <geom name="struct/wall/col29" size="0.05 0.4355 1.25" pos="8.6 9.0645 1.25" type="box" group="3"/>
    <geom name="struct/wall/col30" size="0.05 3.05 1.25" pos="11.9 3 1.25" type="box" group="3"/>
    <geom name="struct/wall/col31" size="0.05 1.775 1.25" pos="11.9 7.725 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="2.3 3 0.005" pos="9.6 3 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-6.03961e-14 -1.82077e-14 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.875 0.842 0.931 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.475 2.275 0.005" pos="5.825 2.275 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-2.84217e-14 -1.11022e-14 -6.21725e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.981 0.989 0.97 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="2.175 2.275 0.005" pos="2.175 2.275 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-1.06581e-14 -1.06581e-14 -5.9952e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.896 0.84 0.846 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="1.65 1.725 0.005" pos="10.25 7.725 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-4.9738e-14 -3.81917e-14 -6.21725e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.699 0.748 0.848 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="0.95 1.725 0.005" pos="7.65 7.725 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room4/floor"/>
    <geom name="struct/room4/walls" pos="-4.44089e-14 -4.44089e-14 -6.88338e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.892 0.829 0.757 1" material="struct/room4/walls" mesh="struct/room4/walls"/>
    <geom name="struct/room5/floor" size="1.75 1.725 0.005" pos="4.95 7.725 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room5/floor"/>
    <geom name="struct/room5/walls" pos="-3.90799e-14 -6.21725e-14 -9.99201e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.848 0.924 0.825 1" material="struct/room5/walls" mesh="struct/room5/walls"/>
    <geom name="struct/room6/floor" size="1.6 1.725 0.005" pos="1.6 7.725 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room6/floor"/>
    <geom name="struct/room6/walls" pos="-8.65974e-15 -4.17444e-14 -6.66134e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.94 0.913 0.865 1" material="struct/room6/walls" mesh="struct/room6/walls"/>
    <geom name="struct/room7/floor" size="3.65 0.725 0.005" pos="3.65 5.275 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room7/floor"/>
    <geom name="struct/room7/walls" pos="-1.82077e-14 -3.28626e-14 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.935 0.887 0.791 1" material="struct/room7/walls" mesh="struct/room7/walls"/>
    <geom name="struct/exterior/walls" pos="-5.24025e-14 -4.17444e-14 -1.04361e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="5.95 4.725 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.436 0.436 0.436" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="5.95 4.725 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.436 0.436 0.436" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="11.373 2.9188 0" quat="0 0 0 1">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="4.02456e-16 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.625 0.525 0.264 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="1.51788e-17 0 -2.88658e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.747 0.614 0.307 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="0 0 -2.63678e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.447 0.276 0.17 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.457 1.0234 0.26" pos="0 0 0.26" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.175 0.8434 0.158" pos="-0.282 0 0.678" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.457 0.09 0.055" pos="0 -0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.457 0.09 0.055" pos="0 0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.5642 3.3764 0">
      <body name="clutter/rug/0/root">
        <geom name="clutter/rug/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.744 0.682 0.577 1" mesh="clutter/rug/0/visual0"/>
        <geom name="clutter/rug/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.627 0.56 0.467 1" mesh="clutter/rug/0/visual1"/>
      </body>
    </frame>
    <frame pos="7.57 3 0">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.314 0.312 0.327 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.063 0.063 0.075 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.07 0.08 0.101 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.5369 0.238 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/bookshelf/0/root">
        <geom name="clutter/bookshelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.564 0.374 0.223 1" mesh="clutter/bookshelf/0/visual0"/>
        <geom name="clutter/bookshelf/0/visual1" pos="2.60209e-18 0 -4.44089e-16" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.717 0.573 0.315 1" mesh="clutter/bookshelf/0/visual1"/>
        <geom name="clutter/bookshelf/0/col0" size="0.168 0.0125 0.9269" pos="0 -0.4791 0.9269" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col1" size="0.168 0.0125 0.9269" pos="0 0.4791 0.9269" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col2" size="0.168 0.4866 0.0125" pos="0 0 0.1075" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col3" size="0.168 0.4866 0.0125" pos="0 0 0.5347" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col4" size="0.168 0.4866 0.0125" pos="0 0 0.9619" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col5" size="0.168 0.4866 0.0125" pos="0 0 1.3891" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col6" size="0.168 0.4866 0.0125" pos="0 0 1.8413" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.8605 0.2968 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/cabinet/0/root">
        <geom name="clutter/cabinet/0/visual0" pos="4.51028e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.796 0.663 0.524 1" mesh="clutter/cabinet/0/visual0"/>
        <geom name="clutter/cabinet/0/visual1" pos="-5.27356e-16 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.207 0.282 0.42 1" mesh="clutter/cabinet/0/visual1"/>
        <geom name="clutter/cabinet/0/visual2" pos="-1.59595e-16 4.3944e-25 -6.10623e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.746 0.768 0.782 1" mesh="clutter/cabinet/0/visual2"/>
        <geom name="clutter/cabinet/0/col0" size="0.2193 0.837 0.3458" pos="-0.0075 0 0.3458" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.4309 2.3839 0" quat="0.707107 0 0 0.707107">
      <body name="obj/dining_table/0/root">
        <geom name="obj/dining_table/0/visual0" pos="0 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.855 0.739 0.581 1" mesh="obj/dining_table/0/visual0"/>
        <geom name="obj/dining_table/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.764 0.794 0.8 1" mesh="obj/dining_table/0/visual1"/>
        <geom name="obj/dining_table/0/col0" size="0.4945 0.0325" pos="0 0 0.727" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col1" size="0.06 0.2722" pos="0 0 0.4222" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col2" size="0.28 0.075" pos="0 0 0.075" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.4309 1.4803 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.455 0.467 0.492 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.512 0.534 0.558 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.852 0.748 0.585 1" mesh="obj/chair/0/visual2"/>
        <geom name="obj/chair/0/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.4309 3.2875 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.255 0.334 0.478 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.281 0.374 0.547 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.795 0.676 0.536 1" mesh="obj/chair/1/visual2"/>
        <geom name="obj/chair/1/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.3345 2.3839 0" quat="0 0 0 -1">
      <body name="obj/chair/2/root">
        <geom name="obj/chair/2/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.571 0.474 0.233 1" mesh="obj/chair/2/visual0"/>
        <geom name="obj/chair/2/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.676 0.562 0.28 1" mesh="obj/chair/2/visual1"/>
        <geom name="obj/chair/2/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.317 0.211 0.134 1" mesh="obj/chair/2/visual2"/>
        <geom name="obj/chair/2/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.4309 2.3839 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/rug/1/root">
        <geom name="clutter/rug/1/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.419 0.447 0.476 1" mesh="clutter/rug/1/visual0"/>
        <geom name="clutter/rug/1/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.554 0.246 0.204 1" mesh="clutter/rug/1/visual1"/>
      </body>
    </frame>
    <frame pos="5.2726 0.2968 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/cabinet/1/root">
        <geom name="clutter/cabinet/1/visual0" pos="4.51028e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.768 0.658 0.519 1" mesh="clutter/cabinet/1/visual0"/>
        <geom name="clutter/cabinet/1/visual1" pos="-5.27356e-16 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.625 0.651 0.67 1" mesh="clutter/cabinet/1/visual1"/>
        <geom name="clutter/cabinet/1/visual2" pos="-1.59595e-16 4.3944e-25 -6.10623e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.289 0.29 0.306 1" mesh="clutter/cabinet/1/visual2"/>
        <geom name="clutter/cabinet/1/col0" size="0.2193 0.837 0.3458" pos="-0.0075 0 0.3458" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.8366 4.323 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/bookshelf/1/root">
        <geom name="clutter/bookshelf/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.554 0.38 0.225 1" mesh="clutter/bookshelf/1/visual0"/>
        <geom name="clutter/bookshelf/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.628 0.653 0.659 1" mesh="clutter/bookshelf/1/visual1"/>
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
    <frame pos="7.025 4.275 0">
      <body name="clutter/floor_lamp/0/root">
        <geom name="clutter/floor_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.301 0.302 0.319 1" mesh="clutter/floor_lamp/0/visual0"/>
        <geom name="clutter/floor_lamp/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.976 0.953 0.919 1" mesh="clutter/floor_lamp/0/visual1"/>
        <geom name="clutter/floor_lamp/0/col0" size="0.14 0.015" pos="0 0 0.015" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/floor_lamp/0/col1" size="0.015 0.6224" pos="0 0 0.6524" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.9275 4.3262 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.627 0.258 0.204 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.22 0.446 0.177 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.6464 0.4015 0" quat="0.707107 0 0 0.707107">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.117 0.114 0.124 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.85 0.869 0.839 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.6179 0.38 0" quat="0.707107 0 0 0.707107">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.642 0.663 0.668 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.696 0.666 0.597 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.81 0.813 0.844 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.5127 0.391 0" quat="0.707107 0 0 0.707107">
      <body name="obj/oven/0/root">
        <geom name="obj/oven/0/visual0" pos="-3.98986e-17 8.47033e-21 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.869 0.851 0.798 1" mesh="obj/oven/0/visual0"/>
        <geom name="obj/oven/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.569 0.576 0.599 1" mesh="obj/oven/0/visual1"/>
        <geom name="obj/oven/0/col0" size="0.31 0.2962 0.4583" pos="-0.011 0 0.4583" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.217 0.38 0" quat="0.707107 0 0 0.707107">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.19 0.254 0.384 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.855 0.847 0.815 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.725 0.568 0.31 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.3155 8.3997 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.351 0.231 0.15 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.854 0.842 0.785 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.588 0.523 0.434 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.5674 9.1862 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.449 0.28 0.171 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.081 0.09 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.8435 6.3687 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/wardrobe/0/root">
        <geom name="clutter/wardrobe/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.459 0.289 0.177 1" mesh="clutter/wardrobe/0/visual0"/>
        <geom name="clutter/wardrobe/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.847 0.849 0.888 1" mesh="clutter/wardrobe/0/visual1"/>
        <geom name="clutter/wardrobe/0/col0" size="0.2912 0.5148 1.0424" pos="-0.0075 0 1.0424" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="11.6038 8.38 0" quat="0 0 0 1">
      <body name="clutter/dresser/0/root">
        <geom name="clutter/dresser/0/visual0" pos="-2.77556e-17 -1.15805e-23 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.793 0.615 0.43 1" mesh="clutter/dresser/0/visual0"/>
        <geom name="clutter/dresser/0/visual1" pos="-5.82867e-16 0 -1.27676e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.3 0.305 0.327 1" mesh="clutter/dresser/0/visual1"/>
        <geom name="clutter/dresser/0/col0" size="0.2137 0.5157 0.4409" pos="-0.0125 0 0.4409" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.845 7.1689 0">
      <body name="clutter/floor_lamp/1/root">
        <geom name="clutter/floor_lamp/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.795 0.795 0.825 1" mesh="clutter/floor_lamp/1/visual0"/>
        <geom name="clutter/floor_lamp/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.897 0.89 0.881 1" mesh="clutter/floor_lamp/1/visual1"/>
        <geom name="clutter/floor_lamp/1/col0" size="0.14 0.015" pos="0 0 0.015" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/floor_lamp/1/col1" size="0.015 0.6224" pos="0 0 0.6524" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.7764 6.3738 0" quat="0.707107 0 0 0.707107">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.961 0.962 0.96 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.634 0.654 0.66 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.812 0.817 0.848 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.2642 9.07 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/sink/1/root">
        <geom name="obj/sink/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.881 0.884 0.865 1" mesh="obj/sink/1/visual0"/>
        <geom name="obj/sink/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.89 0.877 0.834 1" mesh="obj/sink/1/visual1"/>
        <geom name="obj/sink/1/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.687 0.542 0.294 1" mesh="obj/sink/1/visual2"/>
        <geom name="obj/sink/1/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/1/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.1372 8.3997 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.617 0.459 0.288 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.78 0.799 0.812 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.289 0.4 0.302 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.3891 9.1862 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/1/root">
        <geom name="clutter/side_table/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.534 0.357 0.216 1" mesh="clutter/side_table/1/visual0"/>
        <geom name="clutter/side_table/1/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.834 0.847 0.871 1" mesh="clutter/side_table/1/visual1"/>
        <geom name="clutter/side_table/1/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.5687 7.6684 0">
      <body name="clutter/wardrobe/1/root">
        <geom name="clutter/wardrobe/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.716 0.574 0.399 1" mesh="clutter/wardrobe/1/visual0"/>
        <geom name="clutter/wardrobe/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.084 0.083 0.093 1" mesh="clutter/wardrobe/1/visual1"/>
        <geom name="clutter/wardrobe/1/col0" size="0.2912 0.5148 1.0424" pos="-0.0075 0 1.0424" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.4038 7.2381 0" quat="0 0 0 1">
      <body name="clutter/dresser/1/root">
        <geom name="clutter/dresser/1/visual0" pos="-2.77556e-17 -1.15805e-23 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.561 0.379 0.228 1" mesh="clutter/dresser/1/visual0"/>
        <geom name="clutter/dresser/1/visual1" pos="-5.82867e-16 0 -1.27676e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.077 0.076 0.086 1" mesh="clutter/dresser/1/visual1"/>
        <geom name="clutter/dresser/1/col0" size="0.2137 0.5157 0.4409" pos="-0.0125 0 0.4409" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.0855 6.2863 0" quat="0.707107 0 0 0.707107">
      <body name="obj/tv/1/root">
        <geom name="obj/tv/1/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.647 0.475 0.303 1" mesh="obj/tv/1/visual0"/>
        <geom name="obj/tv/1/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.879 0.899 0.867 1" mesh="obj/tv/1/visual1"/>
        <geom name="obj/tv/1/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.099 0.107 0.145 1" mesh="obj/tv/1/visual2"/>
        <geom name="obj/tv/1/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/1/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.475 9.175 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/floor_lamp/2/root">
        <geom name="clutter/floor_lamp/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.666 0.531 0.286 1" mesh="clutter/floor_lamp/2/visual0"/>
        <geom name="clutter/floor_lamp/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.828 0.822 0.765 1" mesh="clutter/floor_lamp/2/visual1"/>
        <geom name="clutter/floor_lamp/2/col0" size="0.14 0.015" pos="0 0 0.015" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/floor_lamp/2/col1" size="0.015 0.6224" pos="0 0 0.6524" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.6 8.368 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/2/root">
        <geom name="obj/bed/2/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.45 0.283 1" mesh="obj/bed/2/visual0"/>
        <geom name="obj/bed/2/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.76 0.782 0.819 1" mesh="obj/bed/2/visual1"/>
        <geom name="obj/bed/2/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.253 0.334 0.482 1" mesh="obj/bed/2/visual2"/>
        <geom name="obj/bed/2/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/2/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.5321 9.1862 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/2/root">
        <geom name="clutter/side_table/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.312 0.211 0.136 1" mesh="clutter/side_table/2/visual0"/>
        <geom name="clutter/side_table/2/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.079 0.09 1" mesh="clutter/side_table/2/visual1"/>
        <geom name="clutter/side_table/2/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.6 8.368 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/rug/2/root">
        <geom name="clutter/rug/2/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.437 0.445 0.478 1" mesh="clutter/rug/2/visual0"/>
        <geom name="clutter/rug/2/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.456 0.479 0.511 1" mesh="clutter/rug/2/visual1"/>
      </body>
    </frame>
    <frame pos="2.11 6.3687 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/wardrobe/2/root">
        <geom name="clutter/wardrobe/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.842 0.711 0.559 1" mesh="clutter/wardrobe/2/visual0"/>
        <geom name="clutter/wardrobe/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.749 0.76 0.787 1" mesh="clutter/wardrobe/2/visual1"/>
        <geom name="clutter/wardrobe/2/col0" size="0.2912 0.5148 1.0424" pos="-0.0075 0 1.0424" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.1642 4.7738 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/shelf/0/root">
        <geom name="clutter/shelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.3 0.326 0.36 1" mesh="clutter/shelf/0/visual0"/>
        <geom name="clutter/shelf/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.464 0.288 0.179 1" mesh="clutter/shelf/0/visual1"/>
        <geom name="clutter/shelf/0/col0" size="0.1538 0.0125 0.6658" pos="0 -0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col1" size="0.1538 0.0125 0.6658" pos="0 0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col2" size="0.1538 0.4876 0.05" pos="0 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col3" size="0.1538 0.4626 0.0125" pos="0 0 0.4897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col4" size="0.1538 0.4626 0.0125" pos="0 0 0.8918" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col5" size="0.1538 0.4626 0.0125" pos="0 0 1.319" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.2154 0.2437 0.9744" quat="0.707105 0 0 -0.707108">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.611 0.252 0.204 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.164 0.342 0.154 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.2745 0.2675 0.5472" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.076 0.066 0.066 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.925 0.881 0.78 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.3988 0.2315 1.8538" quat="0.805813 0 0 -0.592171">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.878 0.866 0.857 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.18 0.101 0.05 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.5625 0.2049 0.12" quat="0.707105 0 0 0.707108">
      <body name="obj/clock/0/root">
        <geom name="obj/clock/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.763 0.596 0.411 1" mesh="obj/clock/0/visual0"/>
        <geom name="obj/clock/0/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.92 0.818 1" mesh="obj/clock/0/visual1"/>
        <geom name="obj/clock/0/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.31 0.316 0.334 1" mesh="obj/clock/0/visual2"/>
        <geom name="obj/clock/0/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.8545 0.2221 1.8538" quat="0.767317 0 0 -0.641268">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.829 0.813 0.743 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.317 0.532 0.231 1" mesh="obj/vase/0/visual1"/>
        <geom name="obj/vase/0/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.554 0.1941 1.4016" quat="0.707105 0 0 0.707108">
      <body name="obj/book/1/root">
        <geom name="obj/book/1/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.53 0.325 0.177 1" mesh="obj/book/1/visual0"/>
        <geom name="obj/book/1/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.975 0.946 0.843 1" mesh="obj/book/1/visual1"/>
        <geom name="obj/book/1/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.1804 0.2384 0.12" quat="0.707105 0 0 0.707108">
      <body name="obj/book/2/root">
        <geom name="obj/book/2/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.544 0.327 0.181 1" mesh="obj/book/2/visual0"/>
        <geom name="obj/book/2/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.147 0.197 0.323 1" mesh="obj/book/2/visual1"/>
        <geom name="obj/book/2/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.873 0.855 0.753 1" mesh="obj/book/2/visual2"/>
        <geom name="obj/book/2/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.3694 0.2123 0.12" quat="0.707105 0 0 -0.707108">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.143 0.245 0.433 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.867 0.822 0.73 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.299 0.301 0.324 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.1919 0.2466 1.8538" quat="0.948952 0 0 -0.315421">
      <body name="obj/vase/1/root">
        <geom name="obj/vase/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.184 0.188 0.203 1" mesh="obj/vase/1/visual0"/>
        <geom name="obj/vase/1/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.167 0.354 0.156 1" mesh="obj/vase/1/visual1"/>
        <geom name="obj/vase/1/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.7047 0.1675 0.9744" quat="0.707105 0 0 -0.707108">
      <body name="obj/cup/1/root">
        <geom name="obj/cup/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.31 0.471 0.395 1" mesh="obj/cup/1/visual0"/>
        <geom name="obj/cup/1/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.358 0.208 0.102 1" mesh="obj/cup/1/visual1"/>
        <geom name="obj/cup/1/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.5172 0.2647 0.5472" quat="0.707105 0 0 -0.707108">
      <body name="obj/cup/2/root">
        <geom name="obj/cup/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.188 0.185 0.204 1" mesh="obj/cup/2/visual0"/>
        <geom name="obj/cup/2/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.18 0.098 0.05 1" mesh="obj/cup/2/visual1"/>
        <geom name="obj/cup/2/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.8678 0.2918 0.6916" quat="0.149682 0 0 -0.988734">
      <body name="obj/vase/2/root">
        <geom name="obj/vase/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.709 0.383 0.238 1" mesh="obj/vase/2/visual0"/>
        <geom name="obj/vase/2/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.224 0.457 0.182 1" mesh="obj/vase/2/visual1"/>
        <geom name="obj/vase/2/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.555 2.2401 0.7595" quat="0.210412 0 0 -0.977613">
      <body name="obj/cup/3/root">
        <geom name="obj/cup/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.611 0.256 0.202 1" mesh="obj/cup/3/visual0"/>
        <geom name="obj/cup/3/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.342 0.196 0.098 1" mesh="obj/cup/3/visual1"/>
        <geom name="obj/cup/3/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.5999 0.3716 0.6916" quat="0.995543 0 0 0.0943096">
      <body name="obj/vase/3/root">
        <geom name="obj/vase/3/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.18 0.18 0.202 1" mesh="obj/vase/3/visual0"/>
        <geom name="obj/vase/3/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.0735 0.2933 0.6916" quat="0.877007 0 0 -0.480478">
      <body name="obj/vase/4/root">
        <geom name="obj/vase/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.854 0.824 0.754 1" mesh="obj/vase/4/visual0"/>
        <geom name="obj/vase/4/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.198 0.388 0.272 1" mesh="obj/vase/4/visual1"/>
        <geom name="obj/vase/4/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.869 4.3412 0.5194" quat="0.707105 0 0 0.707108">
      <body name="obj/book/3/root">
        <geom name="obj/book/3/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.577 0.096 0.098 1" mesh="obj/book/3/visual0"/>
        <geom name="obj/book/3/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.977 0.947 0.85 1" mesh="obj/book/3/visual1"/>
        <geom name="obj/book/3/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.6013 4.3282 1.8874" quat="0.85466 0 0 -0.519187">
      <body name="obj/book/4/root">
        <geom name="obj/book/4/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.617 0.103 0.103 1" mesh="obj/book/4/visual0"/>
        <geom name="obj/book/4/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.159 0.362 0.207 1" mesh="obj/book/4/visual1"/>
        <geom name="obj/book/4/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.895 0.839 0.747 1" mesh="obj/book/4/visual2"/>
        <geom name="obj/book/4/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.7995 4.3437 0.9687" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/5/root">
        <geom name="obj/book/5/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.077 0.066 0.066 1" mesh="obj/book/5/visual0"/>
        <geom name="obj/book/5/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.587 0.099 0.098 1" mesh="obj/book/5/visual1"/>
        <geom name="obj/book/5/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.923 0.895 0.801 1" mesh="obj/book/5/visual2"/>
        <geom name="obj/book/5/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.8827 4.3289 1.8874" quat="0.0053463 0 0 0.999986">
      <body name="obj/book/6/root">
        <geom name="obj/book/6/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.304 0.173 0.101 1" mesh="obj/book/6/visual0"/>
        <geom name="obj/book/6/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.891 0.839 0.742 1" mesh="obj/book/6/visual1"/>
        <geom name="obj/book/6/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.7571 4.3126 0.07" quat="0.707105 0 0 0.707108">
      <body name="obj/book/7/root">
        <geom name="obj/book/7/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.153 0.357 0.202 1" mesh="obj/book/7/visual0"/>
        <geom name="obj/book/7/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.965 0.934 0.847 1" mesh="obj/book/7/visual1"/>
        <geom name="obj/book/7/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.5626 4.3225 1.4181" quat="0.707105 0 0 0.707108">
      <body name="obj/cup/4/root">
        <geom name="obj/cup/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.681 0.375 0.238 1" mesh="obj/cup/4/visual0"/>
        <geom name="obj/cup/4/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.169 0.093 0.047 1" mesh="obj/cup/4/visual1"/>
        <geom name="obj/cup/4/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.4798 0.566 0.8879" quat="0.890979 0 0 0.454045">
      <body name="obj/bottle/1/root">
        <geom name="obj/bottle/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.142 0.383 0.187 1" mesh="obj/bottle/1/visual0"/>
        <geom name="obj/bottle/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.885 0.87 0.769 1" mesh="obj/bottle/1/visual1"/>
        <geom name="obj/bottle/1/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.72 0.714 0.74 1" mesh="obj/bottle/1/visual2"/>
        <geom name="obj/bottle/1/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="11.6243 8.2674 0.8817" quat="0.83649 0 0 0.547982">
      <body name="obj/book/8/root">
        <geom name="obj/book/8/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.282 0.16 0.096 1" mesh="obj/book/8/visual0"/>
        <geom name="obj/book/8/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.999 0.955 0.87 1" mesh="obj/book/8/visual1"/>
        <geom name="obj/book/8/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="11.6339 8.6898 0.8817" quat="0.643297 0 0 0.765617">
      <body name="obj/book/9/root">
        <geom name="obj/book/9/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.538 0.323 0.176 1" mesh="obj/book/9/visual0"/>
        <geom name="obj/book/9/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.928 0.929 0.886 1" mesh="obj/book/9/visual1"/>
        <geom name="obj/book/9/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.3999 6.9712 0.8817" quat="0.98939 0 0 -0.145284">
      <body name="clutter/table_lamp/0/root">
        <geom name="clutter/table_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.203 0.358 0.603 1" mesh="clutter/table_lamp/0/visual0"/>
        <geom name="clutter/table_lamp/0/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.836 0.813 0.762 1" mesh="clutter/table_lamp/0/visual1"/>
        <geom name="clutter/table_lamp/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.722 0.739 0.757 1" mesh="clutter/table_lamp/0/visual2"/>
        <geom name="clutter/table_lamp/0/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/0/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.3561 7.3673 0.8817" quat="0.919181 0 0 0.393835">
      <body name="obj/vase/5/root">
        <geom name="obj/vase/5/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.945 0.906 1" mesh="obj/vase/5/visual0"/>
        <geom name="obj/vase/5/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.5731 9.1125 0.5462" quat="0.67506 0 0 0.737763">
      <body name="obj/vase/6/root">
        <geom name="obj/vase/6/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.665 0.356 0.226 1" mesh="obj/vase/6/visual0"/>
        <geom name="obj/vase/6/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.319 0.523 0.235 1" mesh="obj/vase/6/visual1"/>
        <geom name="obj/vase/6/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.3955 4.7742 1.3315" quat="0.981758 0 0 -0.190135">
      <body name="obj/vase/7/root">
        <geom name="obj/vase/7/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.288 0.439 0.371 1" mesh="obj/vase/7/visual0"/>
        <geom name="obj/vase/7/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.0965 4.8157 0.9043" quat="0.707105 0 0 0.707108">
      <body name="obj/bottle/2/root">
        <geom name="obj/bottle/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.759 0.794 0.826 1" mesh="obj/bottle/2/visual0"/>
        <geom name="obj/bottle/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.898 0.847 0.761 1" mesh="obj/bottle/2/visual1"/>
        <geom name="obj/bottle/2/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.297 0.289 0.311 1" mesh="obj/bottle/2/visual2"/>
        <geom name="obj/bottle/2/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
