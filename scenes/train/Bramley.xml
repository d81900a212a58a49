<mujoco model="Bramley">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.386 0.386 0.386" diffuse="0.307 0.307 0.307" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="clutter/coffee_table/0/main"/>
    <default class="clutter/rug/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/dining_table/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="obj/chair/2/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="clutter/cabinet/0/main"/>
    <default class="clutter/desk/0/main"/>
    <default class="obj/chair/3/main"/>
    <default class="clutter/bookshelf/0/main"/>
    <default class="clutter/floor_lamp/0/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="clutter/cabinet/1/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/1/main"/>
    <default class="clutter/side_table/2/main"/>
    <default class="clutter/dresser/0/main"/>
    <default class="obj/chair/4/main"/>
    <default class="clutter/bookshelf/1/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/bed/1/main"/>
    <default class="clutter/side_table/3/main"/>
    <default class="clutter/side_table/4/main"/>
    <default class="clutter/wardrobe/0/main"/>
    <default class="clutter/floor_lamp/1/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="obj/bed/2/main"/>
    <default class="clutter/side_table/5/main"/>
    <default class="clutter/wardrobe/1/main"/>
    <default class="clutter/floor_lamp/2/main"/>
    <default class="obj/bed/3/main"/>
    <default class="clutter/side_table/6/main"/>
    <default class="clutter/rug/1/main"/>
    <default class="clutter/wardrobe/2/main"/>
    <default class="obj/potted_plant/3/main"/>
    <default class="obj/clock/0/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="obj/potted_plant/4/main"/>
    <default class="clutter/table_lamp/0/main"/>
    <default class="obj/book/1/main"/>
    <default class="obj/book/2/main"/>
    <default class="obj/book/3/main"/>
    <default class="obj/book/4/main"/>
    <default class="obj/book/5/main"/>
    <default class="obj/book/6/main"/>
    <default class="obj/cup/0/main"/>
    <default class="clutter/table_lamp/1/main"/>
    <default class="obj/vase/1/main"/>
    <default class="obj/book/7/main"/>
    <default class="obj/book/8/main"/>
    <default class="obj/book/9/main"/>
    <default class="obj/potted_plant/5/main"/>
    <default class="obj/book/10/main"/>
    <default class="clutter/table_lamp/2/main"/>
    <default class="obj/book/11/main"/>
    <default class="obj/potted_plant/6/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="wood_1" file="wood_1.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_1" file="tiles_1.png"/>
    <texture type="2d" colorspace="linear" name="tiles_0" file="tiles_0.png"/>
    <texture type="2d" colorspace="linear" name="carpet_0" file="carpet_0.png"/>
    <texture type="2d" colorspace="linear" name="wood_0" file="wood_0.png"/>
    <material name="struct/room0/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.83 0.666 0.477 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.924 0.902 0.81 1"/>
    <material name="struct/room1/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.427 0.433 0.454 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.837 0.898 0.824 1"/>
    <material name="struct/room2/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.85 0.659 0.486 1"/>
    <material name="struct/room2/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.954 0.965 0.959 1"/>
    <material name="struct/room3/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.418 0.448 0.464 1"/>
    <material name="struct/room3/walls" texture="tiles_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.967 0.947 0.918 1"/>
    <material name="struct/room4/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.81 0.775 0.664 1"/>
    <material name="struct/room4/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.753 0.796 0.754 1"/>
    <material name="struct/room5/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.534 0.608 0.47 1"/>
    <material name="struct/room5/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.863 0.858 0.928 1"/>
    <material name="struct/room6/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.761 0.5 0.362 1"/>
    <material name="struct/room6/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.786 0.825 0.849 1"/>
    <material name="struct/room7/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.523 0.611 0.476 1"/>
    <material name="struct/room7/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.939 0.895 0.78 1"/>
    <material name="struct/room8/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.779 0.755 0.725 1"/>
    <material name="struct/room8/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.943 0.943 0.876 1"/>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 5.9 0 0 5.9 0 2.5 5.9 0.05 0 5.9 0.05 2.5 -0.05 3.3 0 -0.05 3.3 2.5 -0.05 3.35 0 -0.05 3.35 2.5 3.248 3.3 0 3.248 3.3 2.5 3.248 3.35 0 3.248 3.35 2.5 4.148 3.3 0 4.148 3.3 2.5 4.148 3.35 0 4.148 3.35 2.5 4.65 3.3 0 4.65 3.3 2.5 4.65 3.35 0 4.65 3.35 2.5 3.198 3.3 2.1 3.198 3.3 2.5 3.198 3.35 2.1 3.198 3.35 2.5 4.198 3.3 2.1 4.198 3.3 2.5 4.198 3.35 2.1 4.198 3.35 2.5 4.55 3.3 0 4.55 3.3 2.5 4.55 3.35 0 4.55 3.35 2.5 4.7 3.3 0 4.7 3.3 2.5 4.7 3.35 0 4.7 3.35 2.5 5.75 3.3 0 5.75 3.3 2.5 5.75 3.35 0 5.75 3.35 2.5 5.9 3.3 0 5.9 3.3 2.5 5.9 3.35 0 5.9 3.35 2.5 0 -0.05 0 0 -0.05 2.5 0 3.4 0 0 3.4 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 3.4 0 0.05 3.4 2.5 5.8 -0.05 0 5.8 -0.05 2.5 5.8 0.942 0 5.8 0.942 2.5 5.85 -0.05 0 5.85 -0.05 2.5 5.85 0.942 0 5.85 0.942 2.5 5.8 1.842 0 5.8 1.842 2.5 5.8 3.2 0 5.8 3.2 2.5 5.85 1.842 0 5.85 1.842 2.5 5.85 3.2 0 5.85 3.2 2.5 5.8 0.892 2.1 5.8 0.892 2.5 5.8 1.892 2.1 5.8 1.892 2.5 5.85 0.892 2.1 5.85 0.892 2.5 5.85 1.892 2.1 5.85 1.892 2.5 5.8 3.1 0 5.8 3.1 2.5 5.8 3.4 0 5.8 3.4 2.5 5.85 3.1 0 5.85 3.1 2.5 5.85 3.4 0 5.85 3.4 2.5" texcoord="-0.025 0 -0.025 1.25 0 0 0 1.25 2.95 0 2.95 1.25 2.975 0 2.975 1.25 1.625 0 1.625 1.25 1.65 0 1.65 1.25 3.274 0 3.274 1.25 3.299 0 3.299 1.25 3.724 0 3.724 1.25 3.749 0 3.749 1.25 3.975 0 3.975 1.25 4 0 4 1.25 3.249 1.05 3.249 1.25 3.274 1.05 3.274 1.25 3.749 1.05 3.749 1.25 3.774 1.05 3.774 1.25 3.925 0 3.925 1.25 3.95 0 3.95 1.25 4 0 4 1.25 4.025 0 4.025 1.25 4.525 0 4.525 1.25 4.55 0 4.55 1.25 4.6 0 4.6 1.25 4.625 0 4.625 1.25 -0.025 0 -0.025 1.25 1.7 0 1.7 1.25 0 0 0 1.25 1.725 0 1.725 1.25 2.875 0 2.875 1.25 3.371 0 3.371 1.25 2.9 0 2.9 1.25 3.396 0 3.396 1.25 3.821 0 3.821 1.25 4.5 0 4.5 1.25 3.846 0 3.846 1.25 4.525 0 4.525 1.25 3.346 1.05 3.346 1.25 3.846 1.05 3.846 1.25 3.371 1.05 3.371 1.25 3.871 1.05 3.871 1.25 4.45 0 4.45 1.25 4.6 0 4.6 1.25 4.475 0 4.475 1.25 4.625 0 4.625 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86"/>
    <mesh name="struct/room1/walls" vertex="-0.05 3.35 0 -0.05 3.35 2.5 -0.05 3.4 0 -0.05 3.4 2.5 3.248 3.35 0 3.248 3.35 2.5 3.248 3.4 0 3.248 3.4 2.5 4.148 3.35 0 4.148 3.35 2.5 4.148 3.4 0 4.148 3.4 2.5 4.65 3.35 0 4.65 3.35 2.5 4.65 3.4 0 4.65 3.4 2.5 3.198 3.35 2.1 3.198 3.35 2.5 3.198 3.4 2.1 3.198 3.4 2.5 4.198 3.35 2.1 4.198 3.35 2.5 4.198 3.4 2.1 4.198 3.4 2.5 -0.05 5.7 0 -0.05 5.7 2.5 -0.05 5.75 0 -0.05 5.75 2.5 4.65 5.7 0 4.65 5.7 2.5 4.65 5.75 0 4.65 5.75 2.5 0 3.3 0 0 3.3 2.5 0 5.8 0 0 5.8 2.5 0.05 3.3 0 0.05 3.3 2.5 0.05 5.8 0 0.05 5.8 2.5 4.55 3.3 0 4.55 3.3 2.5 4.55 5.8 0 4.55 5.8 2.5 4.6 3.3 0 4.6 3.3 2.5 4.6 5.8 0 4.6 5.8 2.5" texcoord="1.65 0 1.65 1.25 1.675 0 1.675 1.25 3.299 0 3.299 1.25 3.324 0 3.324 1.25 3.749 0 3.749 1.25 3.774 0 3.774 1.25 4 0 4 1.25 4.025 0 4.025 1.25 3.274 1.05 3.274 1.25 3.299 1.05 3.299 1.25 3.774 1.05 3.774 1.25 3.799 1.05 3.799 1.25 2.825 0 2.825 1.25 2.85 0 2.85 1.25 5.175 0 5.175 1.25 5.2 0 5.2 1.25 1.65 0 1.65 1.25 2.9 0 2.9 1.25 1.675 0 1.675 1.25 2.925 0 2.925 1.25 3.925 0 3.925 1.25 5.175 0 5.175 1.25 3.95 0 3.95 1.25 5.2 0 5.2 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="-0.05 5.75 0 -0.05 5.75 2.5 -0.05 5.8 0 -0.05 5.8 2.5 4.65 5.75 0 4.65 5.75 2.5 4.65 5.8 0 4.65 5.8 2.5 -0.05 8.1 0 -0.05 8.1 2.5 -0.05 8.15 0 -0.05 8.15 2.5 4.65 8.1 0 4.65 8.1 2.5 4.65 8.15 0 4.65 8.15 2.5 0 5.7 0 0 5.7 2.5 0 8.2 0 0 8.2 2.5 0.05 5.7 0 0.05 5.7 2.5 0.05 8.2 0 0.05 8.2 2.5 4.55 5.7 0 4.55 5.7 2.5 4.55 6.31 0 4.55 6.31 2.5 4.6 5.7 0 4.6 5.7 2.5 4.6 6.31 0 4.6 6.31 2.5 4.55 7.21 0 4.55 7.21 2.5 4.55 8.2 0 4.55 8.2 2.5 4.6 7.21 0 4.6 7.21 2.5 4.6 8.2 0 4.6 8.2 2.5 4.55 6.26 2.1 4.55 6.26 2.5 4.55 7.26 2.1 4.55 7.26 2.5 4.6 6.26 2.1 4.6 6.26 2.5 4.6 7.26 2.1 4.6 7.26 2.5" texcoord="2.85 0 2.85 1.25 2.875 0 2.875 1.25 5.2 0 5.2 1.25 5.225 0 5.225 1.25 4.025 0 4.025 1.25 4.05 0 4.05 1.25 6.375 0 6.375 1.25 6.4 0 6.4 1.25 2.85 0 2.85 1.25 4.1 0 4.1 1.25 2.875 0 2.875 1.25 4.125 0 4.125 1.25 5.125 0 5.125 1.25 5.43 0 5.43 1.25 5.15 0 5.15 1.25 5.455 0 5.455 1.25 5.88 0 5.88 1.25 6.375 0 6.375 1.25 5.905 0 5.905 1.25 6.4 0 6.4 1.25 5.405 1.05 5.405 1.25 5.905 1.05 5.905 1.25 5.43 1.05 5.43 1.25 5.93 1.05 5.93 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="-0.05 8.15 0 -0.05 8.15 2.5 -0.05 8.2 0 -0.05 8.2 2.5 4.65 8.15 0 4.65 8.15 2.5 4.65 8.2 0 4.65 8.2 2.5 -0.05 9.8 0 -0.05 9.8 2.5 -0.05 9.85 0 -0.05 9.85 2.5 4.65 9.8 0 4.65 9.8 2.5 4.65 9.85 0 4.65 9.85 2.5 0 8.1 0 0 8.1 2.5 0 9.9 0 0 9.9 2.5 0.05 8.1 0 0.05 8.1 2.5 0.05 9.9 0 0.05 9.9 2.5 4.55 8.1 0 4.55 8.1 2.5 4.55 8.582 0 4.55 8.582 2.5 4.6 8.1 0 4.6 8.1 2.5 4.6 8.582 0 4.6 8.582 2.5 4.55 9.482 0 4.55 9.482 2.5 4.55 9.9 0 4.55 9.9 2.5 4.6 9.482 0 4.6 9.482 2.5 4.6 9.9 0 4.6 9.9 2.5 4.55 8.532 2.1 4.55 8.532 2.5 4.55 9.532 2.1 4.55 9.532 2.5 4.6 8.532 2.1 4.6 8.532 2.5 4.6 9.532 2.1 4.6 9.532 2.5" texcoord="6.75 0 6.75 2.0833 6.7917 0 6.7917 2.0833 10.6667 0 10.6667 2.0833 10.7083 0 10.7083 2.0833 8.125 0 8.125 2.0833 8.1667 0 8.1667 2.0833 12.0417 0 12.0417 2.0833 12.0833 0 12.0833 2.0833 6.75 0 6.75 2.0833 8.25 0 8.25 2.0833 6.7917 0 6.7917 2.0833 8.2917 0 8.2917 2.0833 10.5417 0 10.5417 2.0833 10.9433 0 10.9433 2.0833 10.5833 0 10.5833 2.0833 10.985 0 10.985 2.0833 11.6933 0 11.6933 2.0833 12.0417 0 12.0417 2.0833 11.735 0 11.735 2.0833 12.0833 0 12.0833 2.0833 10.9017 1.75 10.9017 2.0833 11.735 1.75 11.735 2.0833 10.9433 1.75 10.9433 2.0833 11.7767 1.75 11.7767 2.0833" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room4/walls" vertex="5.8 0 0 5.8 0 2.5 5.8 0.05 0 5.8 0.05 2.5 10.5 0 0 10.5 0 2.5 10.5 0.05 0 10.5 0.05 2.5 5.8 3.1 0 5.8 3.1 2.5 5.8 3.15 0 5.8 3.15 2.5 10.5 3.1 0 10.5 3.1 2.5 10.5 3.15 0 10.5 3.15 2.5 5.85 -0.05 0 5.85 -0.05 2.5 5.85 0.942 0 5.85 0.942 2.5 5.9 -0.05 0 5.9 -0.05 2.5 5.9 0.942 0 5.9 0.942 2.5 5.85 1.842 0 5.85 1.842 2.5 5.85 3.2 0 5.85 3.2 2.5 5.9 1.842 0 5.9 1.842 2.5 5.9 3.2 0 5.9 3.2 2.5 5.85 0.892 2.1 5.85 0.892 2.5 5.85 1.892 2.1 5.85 1.892 2.5 5.9 0.892 2.1 5.9 0.892 2.5 5.9 1.892 2.1 5.9 1.892 2.5 10.4 -0.05 0 10.4 -0.05 2.5 10.4 3.2 0 10.4 3.2 2.5 10.45 -0.05 0 10.45 -0.05 2.5 10.45 3.2 0 10.45 3.2 2.5" texcoord="2.9 0 2.9 1.25 2.925 0 2.925 1.25 5.25 0 5.25 1.25 5.275 0 5.275 1.25 4.45 0 4.45 1.25 4.475 0 4.475 1.25 6.8 0 6.8 1.25 6.825 0 6.825 1.25 2.9 0 2.9 1.25 3.396 0 3.396 1.25 2.925 0 2.925 1.25 3.421 0 3.421 1.25 3.846 0 3.846 1.25 4.525 0 4.525 1.25 3.871 0 3.871 1.25 4.55 0 4.55 1.25 3.371 1.05 3.371 1.25 3.871 1.05 3.871 1.25 3.396 1.05 3.396 1.25 3.896 1.05 3.896 1.25 5.175 0 5.175 1.25 6.8 0 6.8 1.25 5.2 0 5.2 1.25 6.825 0 6.825 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room5/walls" vertex="5.8 3.15 0 5.8 3.15 2.5 5.8 3.2 0 5.8 3.2 2.5 10.5 3.15 0 10.5 3.15 2.5 10.5 3.2 0 10.5 3.2 2.5 5.8 5.9 0 5.8 5.9 2.5 5.8 5.95 0 5.8 5.95 2.5 10.5 5.9 0 10.5 5.9 2.5 10.5 5.95 0 10.5 5.95 2.5 5.85 3.1 0 5.85 3.1 2.5 5.85 3.4 0 5.85 3.4 2.5 5.9 3.1 0 5.9 3.1 2.5 5.9 3.4 0 5.9 3.4 2.5 5.85 3.3 0 5.85 3.3 2.5 5.85 4.029 0 5.85 4.029 2.5 5.9 3.3 0 5.9 3.3 2.5 5.9 4.029 0 5.9 4.029 2.5 5.85 4.929 0 5.85 4.929 2.5 5.85 6 0 5.85 6 2.5 5.9 4.929 0 5.9 4.929 2.5 5.9 6 0 5.9 6 2.5 5.85 3.979 2.1 5.85 3.979 2.5 5.85 4.979 2.1 5.85 4.979 2.5 5.9 3.979 2.1 5.9 3.979 2.5 5.9 4.979 2.1 5.9 4.979 2.5 10.4 3.1 0 10.4 3.1 2.5 10.4 6 0 10.4 6 2.5 10.45 3.1 0 10.45 3.1 2.5 10.45 6 0 10.45 6 2.5" texcoord="4.475 0 4.475 1.25 4.5 0 4.5 1.25 6.825 0 6.825 1.25 6.85 0 6.85 1.25 5.85 0 5.85 1.25 5.875 0 5.875 1.25 8.2 0 8.2 1.25 8.225 0 8.225 1.25 4.475 0 4.475 1.25 4.625 0 4.625 1.25 4.5 0 4.5 1.25 4.65 0 4.65 1.25 4.575 0 4.575 1.25 4.9395 0 4.9395 1.25 4.6 0 4.6 1.25 4.9645 0 4.9645 1.25 5.3895 0 5.3895 1.25 5.925 0 5.925 1.25 5.4145 0 5.4145 1.25 5.95 0 5.95 1.25 4.9145 1.05 4.9145 1.25 5.4145 1.05 5.4145 1.25 4.9395 1.05 4.9395 1.25 5.4395 1.05 5.4395 1.25 6.75 0 6.75 1.25 8.2 0 8.2 1.25 6.775 0 6.775 1.25 8.225 0 8.225 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room6/walls" vertex="5.8 5.95 0 5.8 5.95 2.5 5.8 6 0 5.8 6 2.5 10.5 5.95 0 10.5 5.95 2.5 10.5 6 0 10.5 6 2.5 5.8 8.7 0 5.8 8.7 2.5 5.8 8.75 0 5.8 8.75 2.5 10.5 8.7 0 10.5 8.7 2.5 10.5 8.75 0 10.5 8.75 2.5 5.85 5.9 0 5.85 5.9 2.5 5.85 6.869 0 5.85 6.869 2.5 5.9 5.9 0 5.9 5.9 2.5 5.9 6.869 0 5.9 6.869 2.5 5.85 7.769 0 5.85 7.769 2.5 5.85 8.8 0 5.85 8.8 2.5 5.9 7.769 0 5.9 7.769 2.5 5.9 8.8 0 5.9 8.8 2.5 5.85 6.819 2.1 5.85 6.819 2.5 5.85 7.819 2.1 5.85 7.819 2.5 5.9 6.819 2.1 5.9 6.819 2.5 5.9 7.819 2.1 5.9 7.819 2.5 10.4 5.9 0 10.4 5.9 2.5 10.4 8.8 0 10.4 8.8 2.5 10.45 5.9 0 10.45 5.9 2.5 10.45 8.8 0 10.45 8.8 2.5" texcoord="5.875 0 5.875 1.25 5.9 0 5.9 1.25 8.225 0 8.225 1.25 8.25 0 8.25 1.25 7.25 0 7.25 1.25 7.275 0 7.275 1.25 9.6 0 9.6 1.25 9.625 0 9.625 1.25 5.875 0 5.875 1.25 6.3595 0 6.3595 1.25 5.9 0 5.9 1.25 6.3845 0 6.3845 1.25 6.8095 0 6.8095 1.25 7.325 0 7.325 1.25 6.8345 0 6.8345 1.25 7.35 0 7.35 1.25 6.3345 1.05 6.3345 1.25 6.8345 1.05 6.8345 1.25 6.3595 1.05 6.3595 1.25 6.8595 1.05 6.8595 1.25 8.15 0 8.15 1.25 9.6 0 9.6 1.25 8.175 0 8.175 1.25 9.625 0 9.625 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room7/walls" vertex="5.8 8.75 0 5.8 8.75 2.5 5.8 8.8 0 5.8 8.8 2.5 10.5 8.75 0 10.5 8.75 2.5 10.5 8.8 0 10.5 8.8 2.5 5.8 11.5 0 5.8 11.5 2.5 5.8 11.55 0 5.8 11.55 2.5 10.5 11.5 0 10.5 11.5 2.5 10.5 11.55 0 10.5 11.55 2.5 5.85 8.7 0 5.85 8.7 2.5 5.85 9.701 0 5.85 9.701 2.5 5.9 8.7 0 5.9 8.7 2.5 5.9 9.701 0 5.9 9.701 2.5 5.85 10.601 0 5.85 10.601 2.5 5.85 11.6 0 5.85 11.6 2.5 5.9 10.601 0 5.9 10.601 2.5 5.9 11.6 0 5.9 11.6 2.5 5.85 9.651 2.1 5.85 9.651 2.5 5.85 10.651 2.1 5.85 10.651 2.5 5.9 9.651 2.1 5.9 9.651 2.5 5.9 10.651 2.1 5.9 10.651 2.5 10.4 8.7 0 10.4 8.7 2.5 10.4 11.6 0 10.4 11.6 2.5 10.45 8.7 0 10.45 8.7 2.5 10.45 11.6 0 10.45 11.6 2.5" texcoord="7.275 0 7.275 1.25 7.3 0 7.3 1.25 9.625 0 9.625 1.25 9.65 0 9.65 1.25 8.65 0 8.65 1.25 8.675 0 8.675 1.25 11 0 11 1.25 11.025 0 11.025 1.25 7.275 0 7.275 1.25 7.7755 0 7.7755 1.25 7.3 0 7.3 1.25 7.8005 0 7.8005 1.25 8.2255 0 8.2255 1.25 8.725 0 8.725 1.25 8.2505 0 8.2505 1.25 8.75 0 8.75 1.25 7.7505 1.05 7.7505 1.25 8.2505 1.05 8.2505 1.25 7.7755 1.05 7.7755 1.25 8.2755 1.05 8.2755 1.25 9.55 0 9.55 1.25 11 0 11 1.25 9.575 0 9.575 1.25 11.025 0 11.025 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room8/walls" vertex="4.55 3.35 0 4.55 3.35 2.5 4.55 3.4 0 4.55 3.4 2.5 4.7 3.35 0 4.7 3.35 2.5 4.7 3.4 0 4.7 3.4 2.5 5.75 3.35 0 5.75 3.35 2.5 5.75 3.4 0 5.75 3.4 2.5 5.9 3.35 0 5.9 3.35 2.5 5.9 3.4 0 5.9 3.4 2.5 4.55 11.5 0 4.55 11.5 2.5 4.55 11.55 0 4.55 11.55 2.5 5.9 11.5 0 5.9 11.5 2.5 5.9 11.55 0 5.9 11.55 2.5 4.6 3.3 0 4.6 3.3 2.5 4.6 5.8 0 4.6 5.8 2.5 4.65 3.3 0 4.65 3.3 2.5 4.65 5.8 0 4.65 5.8 2.5 4.6 5.7 0 4.6 5.7 2.5 4.6 6.31 0 4.6 6.31 2.5 4.65 5.7 0 4.65 5.7 2.5 4.65 6.31 0 4.65 6.31 2.5 4.6 7.21 0 4.6 7.21 2.5 4.6 8.2 0 4.6 8.2 2.5 4.65 7.21 0 4.65 7.21 2.5 4.65 8.2 0 4.65 8.2 2.5 4.6 6.26 2.1 4.6 6.26 2.5 4.6 7.26 2.1 4.6 7.26 2.5 4.65 6.26 2.1 4.65 6.26 2.5 4.65 7.26 2.1 4.65 7.26 2.5 4.6 8.1 0 4.6 8.1 2.5 4.6 8.582 0 4.6 8.582 2.5 4.65 8.1 0 4.65 8.1 2.5 4.65 8.582 0 4.65 8.582 2.5 4.6 9.482 0 4.6 9.482 2.5 4.6 9.9 0 4.6 9.9 2.5 4.65 9.482 0 4.65 9.482 2.5 4.65 9.9 0 4.65 9.9 2.5 4.6 8.532 2.1 4.6 8.532 2.5 4.6 9.532 2.1 4.6 9.532 2.5 4.65 8.532 2.1 4.65 8.532 2.5 4.65 9.532 2.1 4.65 9.532 2.5 4.6 9.8 0 4.6 9.8 2.5 4.6 11.6 0 4.6 11.6 2.5 4.65 9.8 0 4.65 9.8 2.5 4.65 11.6 0 4.65 11.6 2.5 5.8 3.3 0 5.8 3.3 2.5 5.8 4.029 0 5.8 4.029 2.5 5.85 3.3 0 5.85 3.3 2.5 5.85 4.029 0 5.85 4.029 2.5 5.8 4.929 0 5.8 4.929 2.5 5.8 6 0 5.8 6 2.5 5.85 4.929 0 5.85 4.929 2.5 5.85 6 0 5.85 6 2.5 5.8 3.979 2.1 5.8 3.979 2.5 5.8 4.979 2.1 5.8 4.979 2.5 5.85 3.979 2.1 5.85 3.979 2.5 5.85 4.979 2.1 5.85 4.979 2.5 5.8 5.9 0 5.8 5.9 2.5 5.8 6.869 0 5.8 6.869 2.5 5.85 5.9 0 5.85 5.9 2.5 5.85 6.869 0 5.85 6.869 2.5 5.8 7.769 0 5.8 7.769 2.5 5.8 8.8 0 5.8 8.8 2.5 5.85 7.769 0 5.85 7.769 2.5 5.85 8.8 0 5.85 8.8 2.5 5.8 6.819 2.1 5.8 6.819 2.5 5.8 7.819 2.1 5.8 7.819 2.5 5.85 6.819 2.1 5.85 6.819 2.5 5.85 7.819 2.1 5.85 7.819 2.5 5.8 8.7 0 5.8 8.7 2.5 5.8 9.701 0 5.8 9.701 2.5 5.85 8.7 0 5.85 8.7 2.5 5.85 9.701 0 5.85 9.701 2.5 5.8 10.601 0 5.8 10.601 2.5 5.8 11.6 0 5.8 11.6 2.5 5.85 10.601 0 5.85 10.601 2.5 5.85 11.6 0 5.85 11.6 2.5 5.8 9.651 2.1 5.8 9.651 2.5 5.8 10.651 2.1 5.8 10.651 2.5 5.85 9.651 2.1 5.85 9.651 2.5 5.85 10.651 2.1 5.85 10.651 2.5" texcoord="3.95 0 3.95 1.25 3.975 0 3.975 1.25 4.025 0 4.025 1.25 4.05 0 4.05 1.25 4.55 0 4.55 1.25 4.575 0 4.575 1.25 4.625 0 4.625 1.25 4.65 0 4.65 1.25 8.025 0 8.025 1.25 8.05 0 8.05 1.25 8.7 0 8.7 1.25 8.725 0 8.725 1.25 3.95 0 3.95 1.25 5.2 0 5.2 1.25 3.975 0 3.975 1.25 5.225 0 5.225 1.25 5.15 0 5.15 1.25 5.455 0 5.455 1.25 5.175 0 5.175 1.25 5.48 0 5.48 1.25 5.905 0 5.905 1.25 6.4 0 6.4 1.25 5.93 0 5.93 1.25 6.425 0 6.425 1.25 5.43 1.05 5.43 1.25 5.93 1.05 5.93 1.25 5.455 1.05 5.455 1.25 5.955 1.05 5.955 1.25 6.35 0 6.35 1.25 6.591 0 6.591 1.25 6.375 0 6.375 1.25 6.616 0 6.616 1.25 7.041 0 7.041 1.25 7.25 0 7.25 1.25 7.066 0 7.066 1.25 7.275 0 7.275 1.25 6.566 1.05 6.566 1.25 7.066 1.05 7.066 1.25 6.591 1.05 6.591 1.25 7.091 1.05 7.091 1.25 7.2 0 7.2 1.25 8.1 0 8.1 1.25 7.225 0 7.225 1.25 8.125 0 8.125 1.25 4.55 0 4.55 1.25 4.9145 0 4.9145 1.25 4.575 0 4.575 1.25 4.9395 0 4.9395 1.25 5.3645 0 5.3645 1.25 5.9 0 5.9 1.25 5.3895 0 5.3895 1.25 5.925 0 5.925 1.25 4.8895 1.05 4.8895 1.25 5.3895 1.05 5.3895 1.25 4.9145 1.05 4.9145 1.25 5.4145 1.05 5.4145 1.25 5.85 0 5.85 1.25 6.3345 0 6.3345 1.25 5.875 0 5.875 1.25 6.3595 0 6.3595 1.25 6.7845 0 6.7845 1.25 7.3 0 7.3 1.25 6.8095 0 6.8095 1.25 7.325 0 7.325 1.25 6.3095 1.05 6.3095 1.25 6.8095 1.05 6.8095 1.25 6.3345 1.05 6.3345 1.25 6.8345 1.05 6.8345 1.25 7.25 0 7.25 1.25 7.7505 0 7.7505 1.25 7.275 0 7.275 1.25 7.7755 0 7.7755 1.25 8.2005 0 8.2005 1.25 8.7 0 8.7 1.25 8.2255 0 8.2255 1.25 8.725 0 8.725 1.25 7.7255 1.05 7.7255 1.25 8.2255 1.05 8.2255 1.25 7.7505 1.05 7.7505 1.25 8.2505 1.05 8.2505 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102 105 107 104 108 105 104 104 107 106 106 108 104 105 111 107 109 105 108 109 111 105 107 111 106 110 108 106 106 111 110 110 109 108 111 109 110 113 115 112 116 113 112 112 115 114 114 116 112 113 119 115 117 113 116 117 119 113 115 119 114 118 116 114 114 119 118 118 117 116 119 117 118 121 123 120 124 121 120 120 123 122 122 124 120 121 127 123 125 121 124 125 127 121 123 127 122 126 124 122 122 127 126 126 125 124 127 125 126 129 131 128 132 129 128 128 131 130 130 132 128 129 135 131 133 129 132 133 135 129 131 135 130 134 132 130 130 135 134 134 133 132 135 133 134 137 139 136 140 137 136 136 139 138 138 140 136 137 143 139 141 137 140 141 143 137 139 143 138 142 140 138 138 143 142 142 141 140 143 141 142 145 147 144 148 145 144 144 147 146 146 148 144 145 151 147 149 145 148 149 151 145 147 151 146 150 148 146 146 151 150 150 149 148 151 149 150 153 155 152 156 153 152 152 155 154 154 156 152 153 159 155 157 153 156 157 159 153 155 159 154 158 156 154 154 159 158 158 157 156 159 157 158"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 5.9 -0.05 0 5.9 -0.05 2.5 5.9 0 0 5.9 0 2.5 5.8 -0.05 0 5.8 -0.05 2.5 5.8 0 0 5.8 0 2.5 10.5 -0.05 0 10.5 -0.05 2.5 10.5 0 0 10.5 0 2.5 -0.05 9.85 0 -0.05 9.85 2.5 -0.05 9.9 0 -0.05 9.9 2.5 4.65 9.85 0 4.65 9.85 2.5 4.65 9.9 0 4.65 9.9 2.5 4.55 11.55 0 4.55 11.55 2.5 4.55 11.6 0 4.55 11.6 2.5 5.9 11.55 0 5.9 11.55 2.5 5.9 11.6 0 5.9 11.6 2.5 5.8 11.55 0 5.8 11.55 2.5 5.8 11.6 0 5.8 11.6 2.5 10.5 11.55 0 10.5 11.55 2.5 10.5 11.6 0 10.5 11.6 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 3.4 0 -0.05 3.4 2.5 0 -0.05 0 0 -0.05 2.5 0 3.4 0 0 3.4 2.5 -0.05 3.3 0 -0.05 3.3 2.5 -0.05 5.8 0 -0.05 5.8 2.5 0 3.3 0 0 3.3 2.5 0 5.8 0 0 5.8 2.5 -0.05 5.7 0 -0.05 5.7 2.5 -0.05 8.2 0 -0.05 8.2 2.5 0 5.7 0 0 5.7 2.5 0 8.2 0 0 8.2 2.5 -0.05 8.1 0 -0.05 8.1 2.5 -0.05 9.9 0 -0.05 9.9 2.5 0 8.1 0 0 8.1 2.5 0 9.9 0 0 9.9 2.5 4.55 9.8 0 4.55 9.8 2.5 4.55 11.6 0 4.55 11.6 2.5 4.6 9.8 0 4.6 9.8 2.5 4.6 11.6 0 4.6 11.6 2.5 10.45 -0.05 0 10.45 -0.05 2.5 10.45 3.2 0 10.45 3.2 2.5 10.5 -0.05 0 10.5 -0.05 2.5 10.5 3.2 0 10.5 3.2 2.5 10.45 3.1 0 10.45 3.1 2.5 10.45 6 0 10.45 6 2.5 10.5 3.1 0 10.5 3.1 2.5 10.5 6 0 10.5 6 2.5 10.45 5.9 0 10.45 5.9 2.5 10.45 8.8 0 10.45 8.8 2.5 10.5 5.9 0 10.5 5.9 2.5 10.5 8.8 0 10.5 8.8 2.5 10.45 8.7 0 10.45 8.7 2.5 10.45 11.6 0 10.45 11.6 2.5 10.5 8.7 0 10.5 8.7 2.5 10.5 11.6 0 10.5 11.6 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102 105 107 104 108 105 104 104 107 106 106 108 104 105 111 107 109 105 108 109 111 105 107 111 106 110 108 106 106 111 110 110 109 108 111 109 110"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="clutter/coffee_table/0/visual0" content_type="model/obj" file="meshes/coffee_table_0_visual0.obj"/>
    <mesh name="clutter/coffee_table/0/visual1" content_type="model/obj" file="meshes/coffee_table_0_visual1.obj"/>
    <mesh name="clutter/rug/0/visual0" content_type="model/obj" file="meshes/rug_1_visual0.obj"/>
    <mesh name="clutter/rug/0/visual1" content_type="model/obj" file="meshes/rug_1_visual1.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="obj/dining_table/0/visual0" content_type="model/obj" file="meshes/dining_table_0_visual0.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/2/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/2/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="clutter/cabinet/0/visual0" content_type="model/obj" file="meshes/cabinet_1_visual0.obj"/>
    <mesh name="clutter/cabinet/0/visual1" content_type="model/obj" file="meshes/cabinet_1_visual1.obj"/>
    <mesh name="clutter/desk/0/visual0" content_type="model/obj" file="meshes/desk_0_visual0.obj"/>
    <mesh name="clutter/desk/0/visual1" content_type="model/obj" file="meshes/desk_0_visual1.obj"/>
    <mesh name="clutter/desk/0/visual2" content_type="model/obj" file="meshes/desk_0_visual2.obj"/>
    <mesh name="obj/chair/3/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/3/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/3/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="clutter/bookshelf/0/visual0" content_type="model/obj" file="meshes/bookshelf_1_visual0.obj"/>
    <mesh name="clutter/bookshelf/0/visual1" content_type="model/obj" file="meshes/bookshelf_1_visual1.obj"/>
    <mesh name="clutter/floor_lamp/0/visual0" content_type="model/obj" file="meshes/floor_lamp_0_visual0.obj"/>
    <mesh name="clutter/floor_lamp/0/visual1" content_type="model/obj" file="meshes/floor_lamp_0_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="clutter/cabinet/1/visual0" content_type="model/obj" file="meshes/cabinet_1_visual0.obj"/>
    <mesh name="clutter/cabinet/1/visual1" content_type="model/obj" file="meshes/cabinet_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="clutter/side_table/1/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/1/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/side_table/2/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/2/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/dresser/0/visual0" content_type="model/obj" file="meshes/dresser_0_visual0.obj"/>
    <mesh name="clutter/dresser/0/visual1" content_type="model/obj" file="meshes/dresser_0_visual1.obj"/>
    <mesh name="obj/chair/4/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/4/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/4/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="clutter/bookshelf/1/visual0" content_type="model/obj" file="meshes/bookshelf_0_visual0.obj"/>
    <mesh name="clutter/bookshelf/1/visual1" content_type="model/obj" file="meshes/bookshelf_0_visual1.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="clutter/side_table/3/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/3/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/side_table/4/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/4/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/wardrobe/0/visual0" content_type="model/obj" file="meshes/wardrobe_0_visual0.obj"/>
    <mesh name="clutter/wardrobe/0/visual1" content_type="model/obj" file="meshes/wardrobe_0_visual1.obj"/>
    <mesh name="clutter/floor_lamp/1/visual0" content_type="model/obj" file="meshes/floor_lamp_0_visual0.obj"/>
    <mesh name="clutter/floor_lamp/1/visual1" content_type="model/obj" file="meshes/floor_lamp_0_visual1.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/bed/2/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/2/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/2/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="clutter/side_table/5/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/5/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/wardrobe/1/visual0" content_type="model/obj" file="meshes/wardrobe_0_visual0.obj"/>
    <mesh name="clutter/wardrobe/1/visual1" content_type="model/obj" file="meshes/wardrobe_0_visual1.obj"/>
    <mesh name="clutter/floor_lamp/2/visual0" content_type="model/obj" file="meshes/floor_lamp_0_visual0.obj"/>
    <mesh name="clutter/floor_lamp/2/visual1" content_type="model/obj" file="meshes/floor_lamp_0_visual1.obj"/>
    <mesh name="obj/bed/3/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/3/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/3/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/side_table/6/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/6/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/rug/1/visual0" content_type="model/obj" file="meshes/rug_0_visual0.obj"/>
    <mesh name="clutter/rug/1/visual1" content_type="model/obj" file="meshes/rug_0_visual1.obj"/>
    <mesh name="clutter/wardrobe/2/visual0" content_type="model/obj" file="meshes/wardrobe_1_visual0.obj"/>
    <mesh name="clutter/wardrobe/2/visual1" content_type="model/obj" file="meshes/wardrobe_1_visual1.obj"/>
    <mesh name="clutter/wardrobe/2/visual2" content_type="model/obj" file="meshes/wardrobe_1_visual2.obj"/>
    <mesh name="obj/potted_plant/3/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/3/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/clock/0/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/0/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/0/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/0/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/potted_plant/4/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/4/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/0/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/book/1/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/1/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/2/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/2/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/2/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/3/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/3/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/4/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/4/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/4/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/5/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/5/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/5/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/6/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/6/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/6/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/1/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/1/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/1/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/vase/1/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/1/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/book/7/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/7/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/7/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/8/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/8/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/8/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/9/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/9/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/9/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/potted_plant/5/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/5/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/book/10/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/10/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/10/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="clutter/table_lamp/2/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/2/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/2/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/book/11/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/11/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/11/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/potted_plant/6/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/6/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="6.225 6.775 0.1" pos="5.225 5.775 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="5.275 5.825 0.025" pos="5.225 5.775 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="2.975 0.05 1.25" pos="2.925 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="2.35 0.05 1.25" pos="8.15 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="2.35 0.05 1.25" pos="8.15 3.15 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="1.649 0.05 1.25" pos="1.599 3.35 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.251 0.05 1.25" pos="4.399 3.35 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.075 0.05 1.25" pos="4.625 3.35 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.075 0.05 1.25" pos="5.825 3.35 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="2.35 0.05 1.25" pos="2.3 5.75 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="2.35 0.05 1.25" pos="8.15 5.95 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="2.35 0.05 1.25" pos="2.3 8.15 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="2.35 0.05 1.25" pos="8.15 8.75 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="2.35 0.05 1.25" pos="2.3 9.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.675 0.05 1.25" pos="5.225 11.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="2.35 0.05 1.25" pos="8.15 11.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 1.725 1.25" pos="0 1.675 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 1.25 1.25" pos="0 4.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 1.25 1.25" pos="0 6.95 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 0.9 1.25" pos="0 9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 1.25 1.25" pos="4.6 4.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 0.305 1.25" pos="4.6 6.005 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 0.495 1.25" pos="4.6 7.705 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="0.05 0.241 1.25" pos="4.6 8.341 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 0.209 1.25" pos="4.6 9.691 1.25" type="box" group="3"/>
    <geom name="struct/wall/col23" size="0.05 0.9 1.25" pos="4.6 10.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col24" size="0.05 0.496 1.25" pos="5.85 0.446 1.25" type="box" group="3"/>
    <geom name="struct/wall/col25" size="0.05 0.679 1.25" pos="5.85 2.521 1.25" type="box" group="3"/>
    <geom name="struct/wall/col26" size="0.05 0.15 1.25" pos="5.85 3.25 1.25" type="box" group="3"/>
    <geom name="struct/wall/col27" size="0.05 0.3645 1.25" pos="5.85 3.6645 1.25" type="box" group="3"/>
    <geom name="struct/wall/col28" size="0.05 0.5355 1.25" pos="5.85 5.4645 1.25" type="box" group="3"/>
    <geom name="struct/wall/col29" size="0.05 0.4845 1.25" pos="5.85 6.3845 1.25" type="box" group="3"/>
    <geom name="struct/wall/col30" size="0.05 0.5155 1.25" pos="5.85 8.2845 1.25" type="box" group="3"/>
    <geom name="struct/wall/col31" size="0.05 0.5005 1.25" pos="5.85 9.2005 1.25" type="box" group="3"/>
    <geom name="struct/wall/col32" size="0.05 0.4995 1.25" pos="5.85 11.1005 1.25" type="box" group="3"/>
    <geom name="struct/wall/col33" size="0.05 1.625 1.25" pos="10.45 1.575 1.25" type="box" group="3"/>
    <geom name="struct/wall/col34" size="0.05 1.45 1.25" pos="10.45 4.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col35" size="0.05 1.45 1.25" pos="10.45 7.35 1.25" type="box" group="3"/>
    <geom name="struct/wall/col36" size="0.05 1.45 1.25" pos="10.45 10.15 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="2.925 1.675 0.005" pos="2.925 1.675 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-2.44249e-14 -1.44329e-14 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.924 0.902 0.81 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="2.3 1.2 0.005" pos="2.3 4.55 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-1.82077e-14 -3.64153e-14 -9.99201e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.837 0.898 0.824 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="2.3 1.2 0.005" pos="2.3 6.95 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-1.82077e-14 -5.86198e-14 -1.06581e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.954 0.965 0.959 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="2.3 0.85 0.005" pos="2.3 9 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-1.33227e-14 -5.50671e-14 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.967 0.947 0.918 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="2.3 1.575 0.005" pos="8.15 1.575 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room4/floor"/>
    <geom name="struct/room4/walls" pos="-7.28306e-14 -1.39888e-14 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.753 0.796 0.754 1" material="struct/room4/walls" mesh="struct/room4/walls"/>
    <geom name="struct/room5/floor" size="2.3 1.4 0.005" pos="8.15 4.55 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room5/floor"/>
    <geom name="struct/room5/walls" pos="-6.57252e-14 -3.64153e-14 -1.02141e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.863 0.858 0.928 1" material="struct/room5/walls" mesh="struct/room5/walls"/>
    <geom name="struct/room6/floor" size="2.3 1.4 0.005" pos="8.15 7.35 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room6/floor"/>
    <geom name="struct/room6/walls" pos="-5.86198e-14 -5.24025e-14 -9.10383e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.786 0.825 0.849 1" material="struct/room6/walls" mesh="struct/room6/walls"/>
    <geom name="struct/room7/floor" size="2.3 1.4 0.005" pos="8.15 10.15 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room7/floor"/>
    <geom name="struct/room7/walls" pos="-7.63833e-14 -9.41469e-14 -1.17684e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.939 0.895 0.78 1" material="struct/room7/walls" mesh="struct/room7/walls"/>
    <geom name="struct/room8/floor" size="0.625 4.1 0.005" pos="5.225 7.45 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room8/floor"/>
    <geom name="struct/room8/walls" pos="-1.42109e-14 -2.13163e-14 -3.55271e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.943 0.943 0.876 1" material="struct/room8/walls" mesh="struct/room8/walls"/>
    <geom name="struct/exterior/walls" pos="-3.37508e-14 -3.37508e-14 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="5.225 5.775 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.537 0.537 0.537" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="5.225 5.775 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.537 0.537 0.537" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="0.4975 0.9772 0">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="3.05311e-16 0 -2.16493e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.298 0.418 0.315 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="-1.94289e-16 0 -3.21965e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.245 0.322 0.468 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="4.26205e-18 0 -4.02456e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.076 0.077 0.087 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.4275 0.7364 0.265" pos="0 0 0.265" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.09 0.5764 0.1447" pos="-0.3375 0 0.6747" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.4275 0.08 0.055" pos="0 -0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.4275 0.08 0.055" pos="0 0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.7333 0.9772 0">
      <body name="clutter/coffee_table/0/root">
        <geom name="clutter/coffee_table/0/visual0" pos="0 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.516 0.347 0.211 1" mesh="clutter/coffee_table/0/visual0"/>
        <geom name="clutter/coffee_table/0/visual1" pos="0 0 -1.02696e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.291 0.293 0.307 1" mesh="clutter/coffee_table/0/visual1"/>
        <geom name="clutter/coffee_table/0/col0" size="0.3083 0.5578 0.015" pos="0 0 0.4006" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col1" size="0.2683 0.5178 0.01" pos="0 0 0.11" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col2" size="0.0225 0.0225 0.1928" pos="-0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col3" size="0.0225 0.0225 0.1928" pos="-0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col4" size="0.0225 0.0225 0.1928" pos="0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col5" size="0.0225 0.0225 0.1928" pos="0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.894 1.9741 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/rug/0/root">
        <geom name="clutter/rug/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.435 0.458 0.489 1" mesh="clutter/rug/0/visual0"/>
        <geom name="clutter/rug/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.293 0.412 0.317 1" mesh="clutter/rug/0/visual1"/>
      </body>
    </frame>
    <frame pos="0.2638 1.9757 0">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.469 0.291 0.178 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.683 0.537 0.296 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.4776 0.27 0" quat="0.707107 0 0 0.707107">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.859 0.859 0.875 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.058 0.057 0.066 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.07 0.081 0.101 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.3706 2.9009 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.514 0.225 0.188 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.624 0.272 0.23 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.546 0.365 0.217 1" mesh="obj/chair/0/visual2"/>
        <geom name="obj/chair/0/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.1362 1.9566 0">
      <body name="obj/dining_table/0/root">
        <geom name="obj/dining_table/0/visual0" pos="0 0 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.334 0.226 0.144 1" mesh="obj/dining_table/0/visual0"/>
        <geom name="obj/dining_table/0/col0" size="0.4399 0.6821 0.0575" pos="0 0 0.6732" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col1" size="0.03 0.03 0.3078" pos="-0.3699 -0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col2" size="0.03 0.03 0.3078" pos="-0.3699 0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col3" size="0.03 0.03 0.3078" pos="0.3699 -0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col4" size="0.03 0.03 0.3078" pos="0.3699 0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.4445 1.6156 0">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.574 0.385 0.233 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.34 0.333 0.36 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.8279 2.2976 0" quat="0 0 0 -1">
      <body name="obj/chair/2/root">
        <geom name="obj/chair/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.683 0.493 0.317 1" mesh="obj/chair/2/visual0"/>
        <geom name="obj/chair/2/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.599 0.496 0.249 1" mesh="obj/chair/2/visual1"/>
        <geom name="obj/chair/2/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.3389 3.0224 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.2 0.346 0.599 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.202 0.406 0.278 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.1985 4.4721 0" quat="0 0 0 1">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.815 0.797 0.739 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.064 0.064 0.073 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.6201 5.37 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.772 0.715 0.625 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.406 0.392 0.364 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.685 0.694 0.723 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.5162 5.5073 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/cabinet/0/root">
        <geom name="clutter/cabinet/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.205 0.273 0.404 1" mesh="clutter/cabinet/0/visual0"/>
        <geom name="clutter/cabinet/0/visual1" pos="-4.16334e-16 -6.38378e-16 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.747 0.773 0.792 1" mesh="clutter/cabinet/0/visual1"/>
        <geom name="clutter/cabinet/0/col0" size="0.1602 0.2975 0.9028" pos="-0.0125 0 0.9028" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.7965 7.7714 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/desk/0/root">
        <geom name="clutter/desk/0/visual0" pos="1.249e-16 5.0307e-17 -1.66533e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.476 0.291 0.176 1" mesh="clutter/desk/0/visual0"/>
        <geom name="clutter/desk/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.87 0.849 0.814 1" mesh="clutter/desk/0/visual1"/>
        <geom name="clutter/desk/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.794 0.817 0.816 1" mesh="clutter/desk/0/visual2"/>
        <geom name="clutter/desk/0/col0" size="0.3086 0.6539 0.015" pos="0 0 0.7495" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/desk/0/col1" size="0.2986 0.21 0.3673" pos="-0.01 0.4439 0.3673" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/desk/0/col2" size="0.2836 0.015 0.3673" pos="-0.005 -0.6389 0.3673" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/desk/0/col3" size="0.01 0.6539 0.1923" pos="-0.2786 0 0.5423" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.7965 7.3006 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/3/root">
        <geom name="obj/chair/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.456 0.49 0.52 1" mesh="obj/chair/3/visual0"/>
        <geom name="obj/chair/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.842 0.845 0.834 1" mesh="obj/chair/3/visual1"/>
        <geom name="obj/chair/3/visual2" pos="-1.38778e-16 0 -6.66134e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.821 0.825 0.836 1" mesh="obj/chair/3/visual2"/>
        <geom name="obj/chair/3/col0" size="0.2449 0.055" pos="0.0243 0 0.055" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col1" size="0.03 0.1477" pos="0.0243 0 0.2577" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col2" size="0.23 0.24 0.04" pos="0.0243 0 0.4454" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col3" size="0.03 0.22 0.2639" pos="-0.1957 0 0.7493" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col4" size="0.125 0.03 0.115" pos="-0.0007 -0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col5" size="0.125 0.03 0.115" pos="-0.0007 0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.238 7.5703 0">
      <body name="clutter/bookshelf/0/root">
        <geom name="clutter/bookshelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.526 0.35 0.209 1" mesh="clutter/bookshelf/0/visual0"/>
        <geom name="clutter/bookshelf/0/visual1" pos="2.60209e-18 0 -4.44089e-16" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.083 0.085 0.094 1" mesh="clutter/bookshelf/0/visual1"/>
        <geom name="clutter/bookshelf/0/col0" size="0.168 0.0125 0.9269" pos="0 -0.4791 0.9269" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col1" size="0.168 0.0125 0.9269" pos="0 0.4791 0.9269" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col2" size="0.168 0.4866 0.0125" pos="0 0 0.1075" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col3" size="0.168 0.4866 0.0125" pos="0 0 0.5347" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col4" size="0.168 0.4866 0.0125" pos="0 0 0.9619" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col5" size="0.168 0.4866 0.0125" pos="0 0 1.3891" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col6" size="0.168 0.4866 0.0125" pos="0 0 1.8413" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.275 6.025 0" quat="0 0 0 1">
      <body name="clutter/floor_lamp/0/root">
        <geom name="clutter/floor_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.311 0.314 0.338 1" mesh="clutter/floor_lamp/0/visual0"/>
        <geom name="clutter/floor_lamp/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.895 0.874 0.847 1" mesh="clutter/floor_lamp/0/visual1"/>
        <geom name="clutter/floor_lamp/0/col0" size="0.14 0.015" pos="0 0 0.015" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/floor_lamp/0/col1" size="0.015 0.6224" pos="0 0 0.6524" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.3738 9.3448 0">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.937 0.912 0.89 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.201 0.269 0.404 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.685 0.695 0.694 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.1948 9.47 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.595 0.602 0.619 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.554 0.544 0.522 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.084 0.083 0.093 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.2689 8.3927 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/cabinet/1/root">
        <geom name="clutter/cabinet/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.756 0.692 0.603 1" mesh="clutter/cabinet/1/visual0"/>
        <geom name="clutter/cabinet/1/visual1" pos="-4.16334e-16 -6.38378e-16 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.314 0.316 0.341 1" mesh="clutter/cabinet/1/visual1"/>
        <geom name="clutter/cabinet/1/col0" size="0.1602 0.2975 0.9028" pos="-0.0125 0 0.9028" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.15 1.0503 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.532 0.358 0.215 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.871 0.789 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.317 0.449 0.339 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.8981 0.2638 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/side_table/1/root">
        <geom name="clutter/side_table/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.796 0.636 0.438 1" mesh="clutter/side_table/1/visual0"/>
        <geom name="clutter/side_table/1/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.738 0.573 0.311 1" mesh="clutter/side_table/1/visual1"/>
        <geom name="clutter/side_table/1/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.4019 0.2638 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/side_table/2/root">
        <geom name="clutter/side_table/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.77 0.609 0.435 1" mesh="clutter/side_table/2/visual0"/>
        <geom name="clutter/side_table/2/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.708 0.722 0.734 1" mesh="clutter/side_table/2/visual1"/>
        <geom name="clutter/side_table/2/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.1538 2.507 0" quat="0 0 0 1">
      <body name="clutter/dresser/0/root">
        <geom name="clutter/dresser/0/visual0" pos="-2.77556e-17 -1.15805e-23 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.663 0.488 0.311 1" mesh="clutter/dresser/0/visual0"/>
        <geom name="clutter/dresser/0/visual1" pos="-5.82867e-16 0 -1.27676e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.833 0.826 0.848 1" mesh="clutter/dresser/0/visual1"/>
        <geom name="clutter/dresser/0/col0" size="0.2137 0.5157 0.4409" pos="-0.0125 0 0.4409" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.0009 0.6983 0" quat="0 0 0 1">
      <body name="obj/chair/4/root">
        <geom name="obj/chair/4/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.619 0.556 0.458 1" mesh="obj/chair/4/visual0"/>
        <geom name="obj/chair/4/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.712 0.637 0.518 1" mesh="obj/chair/4/visual1"/>
        <geom name="obj/chair/4/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.708 0.563 0.4 1" mesh="obj/chair/4/visual2"/>
        <geom name="obj/chair/4/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.0189 2.923 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/bookshelf/1/root">
        <geom name="clutter/bookshelf/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.34 0.226 0.143 1" mesh="clutter/bookshelf/1/visual0"/>
        <geom name="clutter/bookshelf/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.206 0.277 0.407 1" mesh="clutter/bookshelf/1/visual1"/>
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
    <frame pos="6.1038 2.8962 0" quat="0 0 0 1">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.799 0.777 0.699 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.368 0.164 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.15 4.8997 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.348 0.233 0.146 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.865 0.823 0.759 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.574 0.247 0.208 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.4019 5.6862 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/3/root">
        <geom name="clutter/side_table/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.861 0.734 0.586 1" mesh="clutter/side_table/3/visual0"/>
        <geom name="clutter/side_table/3/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.716 0.569 0.306 1" mesh="clutter/side_table/3/visual1"/>
        <geom name="clutter/side_table/3/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/3/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/3/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/3/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/3/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.8981 5.6862 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/4/root">
        <geom name="clutter/side_table/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.656 0.485 0.313 1" mesh="clutter/side_table/4/visual0"/>
        <geom name="clutter/side_table/4/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.822 0.838 0.853 1" mesh="clutter/side_table/4/visual1"/>
        <geom name="clutter/side_table/4/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/4/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/4/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/4/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/4/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.0813 4.1901 0" quat="0 0 0 1">
      <body name="clutter/wardrobe/0/root">
        <geom name="clutter/wardrobe/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.77 0.618 0.426 1" mesh="clutter/wardrobe/0/visual0"/>
        <geom name="clutter/wardrobe/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.316 0.312 0.34 1" mesh="clutter/wardrobe/0/visual1"/>
        <geom name="clutter/wardrobe/0/col0" size="0.2912 0.5148 1.0424" pos="-0.0075 0 1.0424" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.175 5.675 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/floor_lamp/1/root">
        <geom name="clutter/floor_lamp/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.297 0.293 0.314 1" mesh="clutter/floor_lamp/1/visual0"/>
        <geom name="clutter/floor_lamp/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.824 0.786 0.72 1" mesh="clutter/floor_lamp/1/visual1"/>
        <geom name="clutter/floor_lamp/1/col0" size="0.14 0.015" pos="0 0 0.015" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/floor_lamp/1/col1" size="0.015 0.6224" pos="0 0 0.6524" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.1776 5.6112 0" quat="0 0 0 1">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.791 0.772 0.701 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.21 0.423 0.17 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.8445 7.6997 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/2/root">
        <geom name="obj/bed/2/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.769 0.596 0.424 1" mesh="obj/bed/2/visual0"/>
        <geom name="obj/bed/2/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.915 0.885 0.858 1" mesh="obj/bed/2/visual1"/>
        <geom name="obj/bed/2/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.45 0.47 0.502 1" mesh="obj/bed/2/visual2"/>
        <geom name="obj/bed/2/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/2/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.0964 8.4862 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/5/root">
        <geom name="clutter/side_table/5/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.46 0.282 0.174 1" mesh="clutter/side_table/5/visual0"/>
        <geom name="clutter/side_table/5/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.733 0.566 0.317 1" mesh="clutter/side_table/5/visual1"/>
        <geom name="clutter/side_table/5/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/5/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/5/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/5/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/5/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.836 8.3813 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/wardrobe/1/root">
        <geom name="clutter/wardrobe/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.441 0.277 0.169 1" mesh="clutter/wardrobe/1/visual0"/>
        <geom name="clutter/wardrobe/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.079 0.079 0.089 1" mesh="clutter/wardrobe/1/visual1"/>
        <geom name="clutter/wardrobe/1/col0" size="0.2912 0.5148 1.0424" pos="-0.0075 0 1.0424" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.125 8.475 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/floor_lamp/2/root">
        <geom name="clutter/floor_lamp/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.834 0.853 0.874 1" mesh="clutter/floor_lamp/2/visual0"/>
        <geom name="clutter/floor_lamp/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.781 0.79 0.838 1" mesh="clutter/floor_lamp/2/visual1"/>
        <geom name="clutter/floor_lamp/2/col0" size="0.14 0.015" pos="0 0 0.015" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/floor_lamp/2/col1" size="0.015 0.6224" pos="0 0 0.6524" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.368 10.15 0" quat="0 0 0 1">
      <body name="obj/bed/3/root">
        <geom name="obj/bed/3/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.775 0.611 0.432 1" mesh="obj/bed/3/visual0"/>
        <geom name="obj/bed/3/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.799 0.821 0.837 1" mesh="obj/bed/3/visual1"/>
        <geom name="obj/bed/3/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.339 0.339 0.363 1" mesh="obj/bed/3/visual2"/>
        <geom name="obj/bed/3/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/3/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.1862 11.2179 0" quat="0 0 0 -1">
      <body name="clutter/side_table/6/root">
        <geom name="clutter/side_table/6/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.517 0.357 0.208 1" mesh="clutter/side_table/6/visual0"/>
        <geom name="clutter/side_table/6/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.692 0.704 0.711 1" mesh="clutter/side_table/6/visual1"/>
        <geom name="clutter/side_table/6/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/6/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/6/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/6/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/6/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.368 10.15 0" quat="0 0 0 1">
      <body name="clutter/rug/1/root">
        <geom name="clutter/rug/1/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.236 0.313 0.456 1" mesh="clutter/rug/1/visual0"/>
        <geom name="clutter/rug/1/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.666 0.603 0.517 1" mesh="clutter/rug/1/visual1"/>
      </body>
    </frame>
    <frame pos="6.734 11.1831 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/wardrobe/2/root">
        <geom name="clutter/wardrobe/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.837 0.706 0.565 1" mesh="clutter/wardrobe/2/visual0"/>
        <geom name="clutter/wardrobe/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.917 0.898 0.831 1" mesh="clutter/wardrobe/2/visual1"/>
        <geom name="clutter/wardrobe/2/visual2" pos="-7.77156e-16 -4.16334e-17 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.082 0.081 0.094 1" mesh="clutter/wardrobe/2/visual2"/>
        <geom name="clutter/wardrobe/2/col0" size="0.2894 0.8257 1.0787" pos="-0.0075 0 1.0787" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.6997 0.5916 0.4156" quat="0.706716 0 0 -0.707497">
      <body name="obj/potted_plant/3/root">
        <geom name="obj/potted_plant/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.788 0.782 0.698 1" mesh="obj/potted_plant/3/visual0"/>
        <geom name="obj/potted_plant/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.195 0.389 0.28 1" mesh="obj/potted_plant/3/visual1"/>
        <geom name="obj/potted_plant/3/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/3/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.8182 0.8707 0.4156" quat="0.418775 0 0 0.90809">
      <body name="obj/clock/0/root">
        <geom name="obj/clock/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.558 0.374 0.218 1" mesh="obj/clock/0/visual0"/>
        <geom name="obj/clock/0/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.919 0.88 0.796 1" mesh="obj/clock/0/visual1"/>
        <geom name="obj/clock/0/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.718 0.566 0.311 1" mesh="obj/clock/0/visual2"/>
        <geom name="obj/clock/0/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.2192 1.4302 0.7307" quat="0.452794 0 0 0.891615">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.653 0.358 0.226 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.224 0.458 0.181 1" mesh="obj/vase/0/visual1"/>
        <geom name="obj/vase/0/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.2757 2.2294 0.7307" quat="0.964751 0 0 -0.263164">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.083 0.072 0.074 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.152 0.363 0.209 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.869 0.814 0.726 1" mesh="obj/book/0/visual2"/>
        <geom name="obj/book/0/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.2054 1.7064 0.7307" quat="0.279138 0 0 0.960251">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.407 0.225 0.082 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.991 0.973 0.939 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.317 0.319 0.336 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.0324 5.4723 0.8879" quat="0.0818546 0 0 -0.996644">
      <body name="obj/potted_plant/4/root">
        <geom name="obj/potted_plant/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.314 0.471 0.397 1" mesh="obj/potted_plant/4/visual0"/>
        <geom name="obj/potted_plant/4/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.192 0.388 0.272 1" mesh="obj/potted_plant/4/visual1"/>
        <geom name="obj/potted_plant/4/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/4/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.1081 7.7818 0.7645" quat="0.996113 0 0 -0.0880857">
      <body name="clutter/table_lamp/0/root">
        <geom name="clutter/table_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.175 0.176 0.193 1" mesh="clutter/table_lamp/0/visual0"/>
        <geom name="clutter/table_lamp/0/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.896 0.883 0.853 1" mesh="clutter/table_lamp/0/visual1"/>
        <geom name="clutter/table_lamp/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.28 0.284 0.306 1" mesh="clutter/table_lamp/0/visual2"/>
        <geom name="clutter/table_lamp/0/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/0/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.6494 7.6287 0.7645" quat="0.99435 0 0 0.10615">
      <body name="obj/book/1/root">
        <geom name="obj/book/1/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.562 0.33 0.179 1" mesh="obj/book/1/visual0"/>
        <geom name="obj/book/1/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.878 0.847 0.734 1" mesh="obj/book/1/visual1"/>
        <geom name="obj/book/1/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2369 7.6289 1.8538" quat="0.214516 0 0 0.97672">
      <body name="obj/book/2/root">
        <geom name="obj/book/2/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.692 0.562 0.407 1" mesh="obj/book/2/visual0"/>
        <geom name="obj/book/2/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.38 0.114 0.095 1" mesh="obj/book/2/visual1"/>
        <geom name="obj/book/2/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.857 0.815 0.714 1" mesh="obj/book/2/visual2"/>
        <geom name="obj/book/2/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2126 7.2864 0.5472">
      <body name="obj/book/3/root">
        <geom name="obj/book/3/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.078 0.07 0.07 1" mesh="obj/book/3/visual0"/>
        <geom name="obj/book/3/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.968 0.982 0.941 1" mesh="obj/book/3/visual1"/>
        <geom name="obj/book/3/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2486 7.8611 1.4016">
      <body name="obj/book/4/root">
        <geom name="obj/book/4/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.692 0.559 0.413 1" mesh="obj/book/4/visual0"/>
        <geom name="obj/book/4/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.156 0.211 0.33 1" mesh="obj/book/4/visual1"/>
        <geom name="obj/book/4/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.962 0.933 0.902 1" mesh="obj/book/4/visual2"/>
        <geom name="obj/book/4/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2589 7.4788 0.9744">
      <body name="obj/book/5/root">
        <geom name="obj/book/5/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.155 0.205 0.326 1" mesh="obj/book/5/visual0"/>
        <geom name="obj/book/5/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.545 0.327 0.18 1" mesh="obj/book/5/visual1"/>
        <geom name="obj/book/5/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.958 0.915 0.803 1" mesh="obj/book/5/visual2"/>
        <geom name="obj/book/5/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2684 7.3044 0.12">
      <body name="obj/book/6/root">
        <geom name="obj/book/6/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.677 0.54 0.397 1" mesh="obj/book/6/visual0"/>
        <geom name="obj/book/6/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.313 0.18 0.106 1" mesh="obj/book/6/visual1"/>
        <geom name="obj/book/6/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.923 0.907 0.81 1" mesh="obj/book/6/visual2"/>
        <geom name="obj/book/6/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.8345 0.3372 0.1" quat="0.707105 0 0 0.707108">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.743 0.399 0.25 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.188 0.103 0.051 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.1608 2.7822 0.8817" quat="0.889384 0 0 0.457161">
      <body name="clutter/table_lamp/1/root">
        <geom name="clutter/table_lamp/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.175 0.176 0.198 1" mesh="clutter/table_lamp/1/visual0"/>
        <geom name="clutter/table_lamp/1/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.822 0.8 0.769 1" mesh="clutter/table_lamp/1/visual1"/>
        <geom name="clutter/table_lamp/1/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.309 0.307 0.331 1" mesh="clutter/table_lamp/1/visual2"/>
        <geom name="clutter/table_lamp/1/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/1/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.238 2.9009 1.4181" quat="0.707105 0 0 0.707108">
      <body name="obj/vase/1/root">
        <geom name="obj/vase/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.954 0.945 0.932 1" mesh="obj/vase/1/visual0"/>
        <geom name="obj/vase/1/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.285 0.482 0.215 1" mesh="obj/vase/1/visual1"/>
        <geom name="obj/vase/1/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.799 2.898 0.9687" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/7/root">
        <geom name="obj/book/7/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.516 0.309 0.172 1" mesh="obj/book/7/visual0"/>
        <geom name="obj/book/7/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.394 0.119 0.098 1" mesh="obj/book/7/visual1"/>
        <geom name="obj/book/7/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.921 0.891 0.804 1" mesh="obj/book/7/visual2"/>
        <geom name="obj/book/7/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.9276 2.9346 0.07" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/8/root">
        <geom name="obj/book/8/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.145 0.33 0.19 1" mesh="obj/book/8/visual0"/>
        <geom name="obj/book/8/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.141 0.335 0.192 1" mesh="obj/book/8/visual1"/>
        <geom name="obj/book/8/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.958 0.965 0.926 1" mesh="obj/book/8/visual2"/>
        <geom name="obj/book/8/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.127 2.8997 0.9687" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/9/root">
        <geom name="obj/book/9/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.298 0.171 0.1 1" mesh="obj/book/9/visual0"/>
        <geom name="obj/book/9/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.416 0.125 0.103 1" mesh="obj/book/9/visual1"/>
        <geom name="obj/book/9/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.918 0.88 0.774 1" mesh="obj/book/9/visual2"/>
        <geom name="obj/book/9/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.9473 2.9246 1.8874" quat="0.649743 0 0 0.760154">
      <body name="obj/potted_plant/5/root">
        <geom name="obj/potted_plant/5/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.92 0.899 1" mesh="obj/potted_plant/5/visual0"/>
        <geom name="obj/potted_plant/5/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.286 0.467 0.204 1" mesh="obj/potted_plant/5/visual1"/>
        <geom name="obj/potted_plant/5/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/5/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.9068 2.9408 1.4181" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/10/root">
        <geom name="obj/book/10/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.294 0.17 0.099 1" mesh="obj/book/10/visual0"/>
        <geom name="obj/book/10/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.57 0.342 0.184 1" mesh="obj/book/10/visual1"/>
        <geom name="obj/book/10/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.962 0.901 0.803 1" mesh="obj/book/10/visual2"/>
        <geom name="obj/book/10/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.4122 5.6898 0.5462" quat="0.774134 0 0 -0.633021">
      <body name="clutter/table_lamp/2/root">
        <geom name="clutter/table_lamp/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.641 0.263 0.209 1" mesh="clutter/table_lamp/2/visual0"/>
        <geom name="clutter/table_lamp/2/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.883 0.868 0.849 1" mesh="clutter/table_lamp/2/visual1"/>
        <geom name="clutter/table_lamp/2/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.315 0.312 0.334 1" mesh="clutter/table_lamp/2/visual2"/>
        <geom name="clutter/table_lamp/2/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/2/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.3909 5.6708 0.1" quat="0.707105 0 0 0.707108">
      <body name="obj/book/11/root">
        <geom name="obj/book/11/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.3 0.168 0.1 1" mesh="obj/book/11/visual0"/>
        <geom name="obj/book/11/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.533 0.321 0.175 1" mesh="obj/book/11/visual1"/>
        <geom name="obj/book/11/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="1 0.975 0.957 1" mesh="obj/book/11/visual2"/>
        <geom name="obj/book/11/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.0858 8.4652 0.5462" quat="0.581276 0 0 0.813706">
      <body name="obj/potted_plant/6/root">
        <geom name="obj/potted_plant/6/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.821 0.791 0.712 1" mesh="obj/potted_plant/6/visual0"/>
        <geom name="obj/potted_plant/6/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.167 0.346 0.155 1" mesh="obj/potted_plant/6/visual1"/>
        <geom name="obj/potted_plant/6/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/6/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
