<mujoco model="Whitby">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.301 0.292 0.277" diffuse="0.32 0.32 0.32" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="clutter/bookshelf/0/main"/>
    <default class="clutter/cabinet/0/main"/>
    <default class="clutter/floor_lamp/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/dining_table/0/main"/>
    <default class="obj/chair/2/main"/>
    <default class="obj/chair/3/main"/>
    <default class="obj/chair/4/main"/>
    <default class="obj/chair/5/main"/>
    <default class="clutter/cabinet/1/main"/>
    <default class="clutter/floor_lamp/1/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/wardrobe/0/main"/>
    <default class="obj/tv/1/main"/>
    <default class="obj/bed/1/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="obj/potted_plant/3/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/cup/1/main"/>
    <default class="obj/potted_plant/4/main"/>
    <default class="obj/book/1/main"/>
    <default class="obj/book/2/main"/>
    <default class="obj/cup/2/main"/>
    <default class="obj/cup/3/main"/>
    <default class="obj/book/3/main"/>
    <default class="obj/book/4/main"/>
    <default class="obj/potted_plant/5/main"/>
    <default class="obj/book/5/main"/>
    <default class="obj/book/6/main"/>
    <default class="obj/vase/1/main"/>
    <default class="clutter/table_lamp/0/main"/>
    <default class="obj/cup/4/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="wood_1" file="wood_1.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_1" file="tiles_1.png"/>
    <texture type="2d" colorspace="linear" name="wood_0" file="wood_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_0" file="tiles_0.png"/>
    <material name="struct/room0/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.841 0.707 0.465 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.914 0.805 0.7 1"/>
    <material name="struct/room1/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.625 0.695 0.789 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.937 0.882 0.779 1"/>
    <material name="struct/room2/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.608 0.44 0.301 1"/>
    <material name="struct/room2/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.811 0.838 0.869 1"/>
    <material name="struct/room3/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.759 0.539 0.45 1"/>
    <material name="struct/room3/walls" texture="tiles_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.863 0.825 0.757 1"/>
    <material name="struct/room4/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.5 0.372 0.256 1"/>
    <material name="struct/room4/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.745 0.808 0.735 1"/>
    <material name="struct/room5/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.629 0.44 0.294 1"/>
    <material name="struct/room5/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.826 0.873 0.91 1"/>
    <material name="struct/room6/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.897 0.815 0.752 1"/>
    <material name="struct/room6/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.865 0.896 0.837 1"/>
    <mesh name="struct/room0/walls" vertex="7.15 0 0 7.15 0 2.5 7.15 0.05 0 7.15 0.05 2.5 10.45 0 0 10.45 0 2.5 10.45 0.05 0 10.45 0.05 2.5 7.15 9.65 0 7.15 9.65 2.5 7.15 9.7 0 7.15 9.7 2.5 10.45 9.65 0 10.45 9.65 2.5 10.45 9.7 0 10.45 9.7 2.5 7.2 -0.05 0 7.2 -0.05 2.5 7.2 3.7 0 7.2 3.7 2.5 7.25 -0.05 0 7.25 -0.05 2.5 7.25 3.7 0 7.25 3.7 2.5 7.2 3.6 0 7.2 3.6 2.5 7.2 3.75 0 7.2 3.75 2.5 7.25 3.6 0 7.25 3.6 2.5 7.25 3.75 0 7.25 3.75 2.5 7.2 5 0 7.2 5 2.5 7.2 5.15 0 7.2 5.15 2.5 7.25 5 0 7.25 5 2.5 7.25 5.15 0 7.25 5.15 2.5 7.2 5.05 0 7.2 5.05 2.5 7.2 9.75 0 7.2 9.75 2.5 7.25 5.05 0 7.25 5.05 2.5 7.25 9.75 0 7.25 9.75 2.5 10.35 -0.05 0 10.35 -0.05 2.5 10.35 9.75 0 10.35 9.75 2.5 10.4 -0.05 0 10.4 -0.05 2.5 10.4 9.75 0 10.4 9.75 2.5" texcoord="3.575 0 3.575 1.25 3.6 0 3.6 1.25 5.225 0 5.225 1.25 5.25 0 5.25 1.25 8.4 0 8.4 1.25 8.425 0 8.425 1.25 10.05 0 10.05 1.25 10.075 0 10.075 1.25 3.575 0 3.575 1.25 5.45 0 5.45 1.25 3.6 0 3.6 1.25 5.475 0 5.475 1.25 5.4 0 5.4 1.25 5.475 0 5.475 1.25 5.425 0 5.425 1.25 5.5 0 5.5 1.25 6.1 0 6.1 1.25 6.175 0 6.175 1.25 6.125 0 6.125 1.25 6.2 0 6.2 1.25 6.125 0 6.125 1.25 8.475 0 8.475 1.25 6.15 0 6.15 1.25 8.5 0 8.5 1.25 5.15 0 5.15 1.25 10.05 0 10.05 1.25 5.175 0 5.175 1.25 10.075 0 10.075 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room1/walls" vertex="4.45 5.1 0 4.45 5.1 2.5 4.45 5.15 0 4.45 5.15 2.5 4.895 5.1 0 4.895 5.1 2.5 4.895 5.15 0 4.895 5.15 2.5 5.795 5.1 0 5.795 5.1 2.5 5.795 5.15 0 5.795 5.15 2.5 7.25 5.1 0 7.25 5.1 2.5 7.25 5.15 0 7.25 5.15 2.5 4.845 5.1 2.1 4.845 5.1 2.5 4.845 5.15 2.1 4.845 5.15 2.5 5.845 5.1 2.1 5.845 5.1 2.5 5.845 5.15 2.1 5.845 5.15 2.5 4.45 9.65 0 4.45 9.65 2.5 4.45 9.7 0 4.45 9.7 2.5 7.25 9.65 0 7.25 9.65 2.5 7.25 9.7 0 7.25 9.7 2.5 4.5 5.05 0 4.5 5.05 2.5 4.5 7.843 0 4.5 7.843 2.5 4.55 5.05 0 4.55 5.05 2.5 4.55 7.843 0 4.55 7.843 2.5 4.5 8.743 0 4.5 8.743 2.5 4.5 9.75 0 4.5 9.75 2.5 4.55 8.743 0 4.55 8.743 2.5 4.55 9.75 0 4.55 9.75 2.5 4.5 7.793 2.1 4.5 7.793 2.5 4.5 8.793 2.1 4.5 8.793 2.5 4.55 7.793 2.1 4.55 7.793 2.5 4.55 8.793 2.1 4.55 8.793 2.5 7.15 5.05 0 7.15 5.05 2.5 7.15 9.75 0 7.15 9.75 2.5 7.2 5.05 0 7.2 5.05 2.5 7.2 9.75 0 7.2 9.75 2.5" texcoord="4.775 0 4.775 1.25 4.8 0 4.8 1.25 4.9975 0 4.9975 1.25 5.0225 0 5.0225 1.25 5.4475 0 5.4475 1.25 5.4725 0 5.4725 1.25 6.175 0 6.175 1.25 6.2 0 6.2 1.25 4.9725 1.05 4.9725 1.25 4.9975 1.05 4.9975 1.25 5.4725 1.05 5.4725 1.25 5.4975 1.05 5.4975 1.25 7.05 0 7.05 1.25 7.075 0 7.075 1.25 8.45 0 8.45 1.25 8.475 0 8.475 1.25 4.775 0 4.775 1.25 6.1715 0 6.1715 1.25 4.8 0 4.8 1.25 6.1965 0 6.1965 1.25 6.6215 0 6.6215 1.25 7.125 0 7.125 1.25 6.6465 0 6.6465 1.25 7.15 0 7.15 1.25 6.1465 1.05 6.1465 1.25 6.6465 1.05 6.6465 1.25 6.1715 1.05 6.1715 1.25 6.6715 1.05 6.6715 1.25 6.1 0 6.1 1.25 8.45 0 8.45 1.25 6.125 0 6.125 1.25 8.475 0 8.475 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room2/walls" vertex="1.65 5.1 0 1.65 5.1 2.5 1.65 5.15 0 1.65 5.15 2.5 2.726 5.1 0 2.726 5.1 2.5 2.726 5.15 0 2.726 5.15 2.5 3.626 5.1 0 3.626 5.1 2.5 3.626 5.15 0 3.626 5.15 2.5 4.55 5.1 0 4.55 5.1 2.5 4.55 5.15 0 4.55 5.15 2.5 2.676 5.1 2.1 2.676 5.1 2.5 2.676 5.15 2.1 2.676 5.15 2.5 3.676 5.1 2.1 3.676 5.1 2.5 3.676 5.15 2.1 3.676 5.15 2.5 1.65 9.65 0 1.65 9.65 2.5 1.65 9.7 0 1.65 9.7 2.5 4.55 9.65 0 4.55 9.65 2.5 4.55 9.7 0 4.55 9.7 2.5 1.7 5.05 0 1.7 5.05 2.5 1.7 9.75 0 1.7 9.75 2.5 1.75 5.05 0 1.75 5.05 2.5 1.75 9.75 0 1.75 9.75 2.5 4.45 5.05 0 4.45 5.05 2.5 4.45 7.843 0 4.45 7.843 2.5 4.5 5.05 0 4.5 5.05 2.5 4.5 7.843 0 4.5 7.843 2.5 4.45 8.743 0 4.45 8.743 2.5 4.45 9.75 0 4.45 9.75 2.5 4.5 8.743 0 4.5 8.743 2.5 4.5 9.75 0 4.5 9.75 2.5 4.45 7.793 2.1 4.45 7.793 2.5 4.45 8.793 2.1 4.45 8.793 2.5 4.5 7.793 2.1 4.5 7.793 2.5 4.5 8.793 2.1 4.5 8.793 2.5" texcoord="3.375 0 3.375 1.25 3.4 0 3.4 1.25 3.913 0 3.913 1.25 3.938 0 3.938 1.25 4.363 0 4.363 1.25 4.388 0 4.388 1.25 4.825 0 4.825 1.25 4.85 0 4.85 1.25 3.888 1.05 3.888 1.25 3.913 1.05 3.913 1.25 4.388 1.05 4.388 1.25 4.413 1.05 4.413 1.25 5.65 0 5.65 1.25 5.675 0 5.675 1.25 7.1 0 7.1 1.25 7.125 0 7.125 1.25 3.375 0 3.375 1.25 5.725 0 5.725 1.25 3.4 0 3.4 1.25 5.75 0 5.75 1.25 4.75 0 4.75 1.25 6.1465 0 6.1465 1.25 4.775 0 4.775 1.25 6.1715 0 6.1715 1.25 6.5965 0 6.5965 1.25 7.1 0 7.1 1.25 6.6215 0 6.6215 1.25 7.125 0 7.125 1.25 6.1215 1.05 6.1215 1.25 6.6215 1.05 6.6215 1.25 6.1465 1.05 6.1465 1.25 6.6465 1.05 6.6465 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room3/walls" vertex="-0.05 5.1 0 -0.05 5.1 2.5 -0.05 5.15 0 -0.05 5.15 2.5 0.36 5.1 0 0.36 5.1 2.5 0.36 5.15 0 0.36 5.15 2.5 1.26 5.1 0 1.26 5.1 2.5 1.26 5.15 0 1.26 5.15 2.5 1.75 5.1 0 1.75 5.1 2.5 1.75 5.15 0 1.75 5.15 2.5 0.31 5.1 2.1 0.31 5.1 2.5 0.31 5.15 2.1 0.31 5.15 2.5 1.31 5.1 2.1 1.31 5.1 2.5 1.31 5.15 2.1 1.31 5.15 2.5 -0.05 9.65 0 -0.05 9.65 2.5 -0.05 9.7 0 -0.05 9.7 2.5 1.75 9.65 0 1.75 9.65 2.5 1.75 9.7 0 1.75 9.7 2.5 0 5.05 0 0 5.05 2.5 0 9.75 0 0 9.75 2.5 0.05 5.05 0 0.05 5.05 2.5 0.05 9.75 0 0.05 9.75 2.5 1.65 5.05 0 1.65 5.05 2.5 1.65 9.75 0 1.65 9.75 2.5 1.7 5.05 0 1.7 5.05 2.5 1.7 9.75 0 1.7 9.75 2.5" texcoord="4.2083 0 4.2083 2.0833 4.25 0 4.25 2.0833 4.55 0 4.55 2.0833 4.5917 0 4.5917 2.0833 5.3 0 5.3 2.0833 5.3417 0 5.3417 2.0833 5.7083 0 5.7083 2.0833 5.75 0 5.75 2.0833 4.5083 1.75 4.5083 2.0833 4.55 1.75 4.55 2.0833 5.3417 1.75 5.3417 2.0833 5.3833 1.75 5.3833 2.0833 8 0 8 2.0833 8.0417 0 8.0417 2.0833 9.5 0 9.5 2.0833 9.5417 0 9.5417 2.0833 4.2083 0 4.2083 2.0833 8.125 0 8.125 2.0833 4.25 0 4.25 2.0833 8.1667 0 8.1667 2.0833 5.5833 0 5.5833 2.0833 9.5 0 9.5 2.0833 5.625 0 5.625 2.0833 9.5417 0 9.5417 2.0833" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room4/walls" vertex="3.25 0 0 3.25 0 2.5 3.25 0.05 0 3.25 0.05 2.5 7.25 0 0 7.25 0 2.5 7.25 0.05 0 7.25 0.05 2.5 3.25 3.6 0 3.25 3.6 2.5 3.25 3.65 0 3.25 3.65 2.5 3.962 3.6 0 3.962 3.6 2.5 3.962 3.65 0 3.962 3.65 2.5 4.862 3.6 0 4.862 3.6 2.5 4.862 3.65 0 4.862 3.65 2.5 7.25 3.6 0 7.25 3.6 2.5 7.25 3.65 0 7.25 3.65 2.5 3.912 3.6 2.1 3.912 3.6 2.5 3.912 3.65 2.1 3.912 3.65 2.5 4.912 3.6 2.1 4.912 3.6 2.5 4.912 3.65 2.1 4.912 3.65 2.5 3.3 -0.05 0 3.3 -0.05 2.5 3.3 3.7 0 3.3 3.7 2.5 3.35 -0.05 0 3.35 -0.05 2.5 3.35 3.7 0 3.35 3.7 2.5 7.15 -0.05 0 7.15 -0.05 2.5 7.15 3.7 0 7.15 3.7 2.5 7.2 -0.05 0 7.2 -0.05 2.5 7.2 3.7 0 7.2 3.7 2.5" texcoord="1.625 0 1.625 1.25 1.65 0 1.65 1.25 3.625 0 3.625 1.25 3.65 0 3.65 1.25 3.425 0 3.425 1.25 3.45 0 3.45 1.25 3.781 0 3.781 1.25 3.806 0 3.806 1.25 4.231 0 4.231 1.25 4.256 0 4.256 1.25 5.425 0 5.425 1.25 5.45 0 5.45 1.25 3.756 1.05 3.756 1.25 3.781 1.05 3.781 1.25 4.256 1.05 4.256 1.25 4.281 1.05 4.281 1.25 1.625 0 1.625 1.25 3.5 0 3.5 1.25 1.65 0 1.65 1.25 3.525 0 3.525 1.25 3.55 0 3.55 1.25 5.425 0 5.425 1.25 3.575 0 3.575 1.25 5.45 0 5.45 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room5/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 3.35 0 0 3.35 0 2.5 3.35 0.05 0 3.35 0.05 2.5 -0.05 3.6 0 -0.05 3.6 2.5 -0.05 3.65 0 -0.05 3.65 2.5 0.761 3.6 0 0.761 3.6 2.5 0.761 3.65 0 0.761 3.65 2.5 1.661 3.6 0 1.661 3.6 2.5 1.661 3.65 0 1.661 3.65 2.5 3.35 3.6 0 3.35 3.6 2.5 3.35 3.65 0 3.35 3.65 2.5 0.711 3.6 2.1 0.711 3.6 2.5 0.711 3.65 2.1 0.711 3.65 2.5 1.711 3.6 2.1 1.711 3.6 2.5 1.711 3.65 2.1 1.711 3.65 2.5 0 -0.05 0 0 -0.05 2.5 0 3.7 0 0 3.7 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 3.7 0 0.05 3.7 2.5 3.25 -0.05 0 3.25 -0.05 2.5 3.25 3.7 0 3.25 3.7 2.5 3.3 -0.05 0 3.3 -0.05 2.5 3.3 3.7 0 3.3 3.7 2.5" texcoord="-0.025 0 -0.025 1.25 0 0 0 1.25 1.675 0 1.675 1.25 1.7 0 1.7 1.25 1.775 0 1.775 1.25 1.8 0 1.8 1.25 2.1805 0 2.1805 1.25 2.2055 0 2.2055 1.25 2.6305 0 2.6305 1.25 2.6555 0 2.6555 1.25 3.475 0 3.475 1.25 3.5 0 3.5 1.25 2.1555 1.05 2.1555 1.25 2.1805 1.05 2.1805 1.25 2.6555 1.05 2.6555 1.25 2.6805 1.05 2.6805 1.25 -0.025 0 -0.025 1.25 1.85 0 1.85 1.25 0 0 0 1.25 1.875 0 1.875 1.25 1.6 0 1.6 1.25 3.475 0 3.475 1.25 1.625 0 1.625 1.25 3.5 0 3.5 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room6/walls" vertex="-0.05 3.65 0 -0.05 3.65 2.5 -0.05 3.7 0 -0.05 3.7 2.5 0.761 3.65 0 0.761 3.65 2.5 0.761 3.7 0 0.761 3.7 2.5 1.661 3.65 0 1.661 3.65 2.5 1.661 3.7 0 1.661 3.7 2.5 3.35 3.65 0 3.35 3.65 2.5 3.35 3.7 0 3.35 3.7 2.5 0.711 3.65 2.1 0.711 3.65 2.5 0.711 3.7 2.1 0.711 3.7 2.5 1.711 3.65 2.1 1.711 3.65 2.5 1.711 3.7 2.1 1.711 3.7 2.5 3.25 3.65 0 3.25 3.65 2.5 3.25 3.7 0 3.25 3.7 2.5 3.962 3.65 0 3.962 3.65 2.5 3.962 3.7 0 3.962 3.7 2.5 4.862 3.65 0 4.862 3.65 2.5 4.862 3.7 0 4.862 3.7 2.5 7.25 3.65 0 7.25 3.65 2.5 7.25 3.7 0 7.25 3.7 2.5 3.912 3.65 2.1 3.912 3.65 2.5 3.912 3.7 2.1 3.912 3.7 2.5 4.912 3.65 2.1 4.912 3.65 2.5 4.912 3.7 2.1 4.912 3.7 2.5 -0.05 5.05 0 -0.05 5.05 2.5 -0.05 5.1 0 -0.05 5.1 2.5 0.36 5.05 0 0.36 5.05 2.5 0.36 5.1 0 0.36 5.1 2.5 1.26 5.05 0 1.26 5.05 2.5 1.26 5.1 0 1.26 5.1 2.5 1.75 5.05 0 1.75 5.05 2.5 1.75 5.1 0 1.75 5.1 2.5 0.31 5.05 2.1 0.31 5.05 2.5 0.31 5.1 2.1 0.31 5.1 2.5 1.31 5.05 2.1 1.31 5.05 2.5 1.31 5.1 2.1 1.31 5.1 2.5 1.65 5.05 0 1.65 5.05 2.5 1.65 5.1 0 1.65 5.1 2.5 2.726 5.05 0 2.726 5.05 2.5 2.726 5.1 0 2.726 5.1 2.5 3.626 5.05 0 3.626 5.05 2.5 3.626 5.1 0 3.626 5.1 2.5 4.55 5.05 0 4.55 5.05 2.5 4.55 5.1 0 4.55 5.1 2.5 2.676 5.05 2.1 2.676 5.05 2.5 2.676 5.1 2.1 2.676 5.1 2.5 3.676 5.05 2.1 3.676 5.05 2.5 3.676 5.1 2.1 3.676 5.1 2.5 4.45 5.05 0 4.45 5.05 2.5 4.45 5.1 0 4.45 5.1 2.5 4.895 5.05 0 4.895 5.05 2.5 4.895 5.1 0 4.895 5.1 2.5 5.795 5.05 0 5.795 5.05 2.5 5.795 5.1 0 5.795 5.1 2.5 7.25 5.05 0 7.25 5.05 2.5 7.25 5.1 0 7.25 5.1 2.5 4.845 5.05 2.1 4.845 5.05 2.5 4.845 5.1 2.1 4.845 5.1 2.5 5.845 5.05 2.1 5.845 5.05 2.5 5.845 5.1 2.1 5.845 5.1 2.5 0 3.6 0 0 3.6 2.5 0 5.15 0 0 5.15 2.5 0.05 3.6 0 0.05 3.6 2.5 0.05 5.15 0 0.05 5.15 2.5 7.15 3.6 0 7.15 3.6 2.5 7.15 3.75 0 7.15 3.75 2.5 7.2 3.6 0 7.2 3.6 2.5 7.2 3.75 0 7.2 3.75 2.5 7.15 5 0 7.15 5 2.5 7.15 5.15 0 7.15 5.15 2.5 7.2 5 0 7.2 5 2.5 7.2 5.15 0 7.2 5.15 2.5" texcoord="1.8 0 1.8 1.25 1.825 0 1.825 1.25 2.2055 0 2.2055 1.25 2.2305 0 2.2305 1.25 2.6555 0 2.6555 1.25 2.6805 0 2.6805 1.25 3.5 0 3.5 1.25 3.525 0 3.525 1.25 2.1805 1.05 2.1805 1.25 2.2055 1.05 2.2055 1.25 2.6805 1.05 2.6805 1.25 2.7055 1.05 2.7055 1.25 3.45 0 3.45 1.25 3.475 0 3.475 1.25 3.806 0 3.806 1.25 3.831 0 3.831 1.25 4.256 0 4.256 1.25 4.281 0 4.281 1.25 5.45 0 5.45 1.25 5.475 0 5.475 1.25 3.781 1.05 3.781 1.25 3.806 1.05 3.806 1.25 4.281 1.05 4.281 1.25 4.306 1.05 4.306 1.25 2.5 0 2.5 1.25 2.525 0 2.525 1.25 2.705 0 2.705 1.25 2.73 0 2.73 1.25 3.155 0 3.155 1.25 3.18 0 3.18 1.25 3.4 0 3.4 1.25 3.425 0 3.425 1.25 2.68 1.05 2.68 1.25 2.705 1.05 2.705 1.25 3.18 1.05 3.18 1.25 3.205 1.05 3.205 1.25 3.35 0 3.35 1.25 3.375 0 3.375 1.25 3.888 0 3.888 1.25 3.913 0 3.913 1.25 4.338 0 4.338 1.25 4.363 0 4.363 1.25 4.8 0 4.8 1.25 4.825 0 4.825 1.25 3.863 1.05 3.863 1.25 3.888 1.05 3.888 1.25 4.363 1.05 4.363 1.25 4.388 1.05 4.388 1.25 4.75 0 4.75 1.25 4.775 0 4.775 1.25 4.9725 0 4.9725 1.25 4.9975 0 4.9975 1.25 5.4225 0 5.4225 1.25 5.4475 0 5.4475 1.25 6.15 0 6.15 1.25 6.175 0 6.175 1.25 4.9475 1.05 4.9475 1.25 4.9725 1.05 4.9725 1.25 5.4475 1.05 5.4475 1.25 5.4725 1.05 5.4725 1.25 1.8 0 1.8 1.25 2.575 0 2.575 1.25 1.825 0 1.825 1.25 2.6 0 2.6 1.25 5.375 0 5.375 1.25 5.45 0 5.45 1.25 5.4 0 5.4 1.25 5.475 0 5.475 1.25 6.075 0 6.075 1.25 6.15 0 6.15 1.25 6.1 0 6.1 1.25 6.175 0 6.175 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102 105 107 104 108 105 104 104 107 106 106 108 104 105 111 107 109 105 108 109 111 105 107 111 106 110 108 106 106 111 110 110 109 108 111 109 110 113 115 112 116 113 112 112 115 114 114 116 112 113 119 115 117 113 116 117 119 113 115 119 114 118 116 114 114 119 118 118 117 116 119 117 118 121 123 120 124 121 120 120 123 122 122 124 120 121 127 123 125 121 124 125 127 121 123 127 122 126 124 122 122 127 126 126 125 124 127 125 126 129 131 128 132 129 128 128 131 130 130 132 128 129 135 131 133 129 132 133 135 129 131 135 130 134 132 130 130 135 134 134 133 132 135 133 134 137 139 136 140 137 136 136 139 138 138 140 136 137 143 139 141 137 140 141 143 137 139 143 138 142 140 138 138 143 142 142 141 140 143 141 142"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 3.35 -0.05 0 3.35 -0.05 2.5 3.35 0 0 3.35 0 2.5 3.25 -0.05 0 3.25 -0.05 2.5 3.25 0 0 3.25 0 2.5 7.25 -0.05 0 7.25 -0.05 2.5 7.25 0 0 7.25 0 2.5 7.15 -0.05 0 7.15 -0.05 2.5 7.15 0 0 7.15 0 2.5 10.45 -0.05 0 10.45 -0.05 2.5 10.45 0 0 10.45 0 2.5 -0.05 9.7 0 -0.05 9.7 2.5 -0.05 9.75 0 -0.05 9.75 2.5 1.75 9.7 0 1.75 9.7 2.5 1.75 9.75 0 1.75 9.75 2.5 1.65 9.7 0 1.65 9.7 2.5 1.65 9.75 0 1.65 9.75 2.5 4.55 9.7 0 4.55 9.7 2.5 4.55 9.75 0 4.55 9.75 2.5 4.45 9.7 0 4.45 9.7 2.5 4.45 9.75 0 4.45 9.75 2.5 7.25 9.7 0 7.25 9.7 2.5 7.25 9.75 0 7.25 9.75 2.5 7.15 9.7 0 7.15 9.7 2.5 7.15 9.75 0 7.15 9.75 2.5 10.45 9.7 0 10.45 9.7 2.5 10.45 9.75 0 10.45 9.75 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 3.7 0 -0.05 3.7 2.5 0 -0.05 0 0 -0.05 2.5 0 3.7 0 0 3.7 2.5 -0.05 3.6 0 -0.05 3.6 2.5 -0.05 5.15 0 -0.05 5.15 2.5 0 3.6 0 0 3.6 2.5 0 5.15 0 0 5.15 2.5 -0.05 5.05 0 -0.05 5.05 2.5 -0.05 9.75 0 -0.05 9.75 2.5 0 5.05 0 0 5.05 2.5 0 9.75 0 0 9.75 2.5 10.4 -0.05 0 10.4 -0.05 2.5 10.4 9.75 0 10.4 9.75 2.5 10.45 -0.05 0 10.45 -0.05 2.5 10.45 9.75 0 10.45 9.75 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/1/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="clutter/bookshelf/0/visual0" content_type="model/obj" file="meshes/bookshelf_1_visual0.obj"/>
    <mesh name="clutter/bookshelf/0/visual1" content_type="model/obj" file="meshes/bookshelf_1_visual1.obj"/>
    <mesh name="clutter/cabinet/0/visual0" content_type="model/obj" file="meshes/cabinet_0_visual0.obj"/>
    <mesh name="clutter/cabinet/0/visual1" content_type="model/obj" file="meshes/cabinet_0_visual1.obj"/>
    <mesh name="clutter/cabinet/0/visual2" content_type="model/obj" file="meshes/cabinet_0_visual2.obj"/>
    <mesh name="clutter/floor_lamp/0/visual0" content_type="model/obj" file="meshes/floor_lamp_0_visual0.obj"/>
    <mesh name="clutter/floor_lamp/0/visual1" content_type="model/obj" file="meshes/floor_lamp_0_visual1.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/dining_table/0/visual0" content_type="model/obj" file="meshes/dining_table_1_visual0.obj"/>
    <mesh name="obj/dining_table/0/visual1" content_type="model/obj" file="meshes/dining_table_1_visual1.obj"/>
    <mesh name="obj/chair/2/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/2/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/3/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/3/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/4/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/4/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/5/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/5/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="clutter/cabinet/1/visual0" content_type="model/obj" file="meshes/cabinet_0_visual0.obj"/>
    <mesh name="clutter/cabinet/1/visual1" content_type="model/obj" file="meshes/cabinet_0_visual1.obj"/>
    <mesh name="clutter/cabinet/1/visual2" content_type="model/obj" file="meshes/cabinet_0_visual2.obj"/>
    <mesh name="clutter/floor_lamp/1/visual0" content_type="model/obj" file="meshes/floor_lamp_0_visual0.obj"/>
    <mesh name="clutter/floor_lamp/1/visual1" content_type="model/obj" file="meshes/floor_lamp_0_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/wardrobe/0/visual0" content_type="model/obj" file="meshes/wardrobe_0_visual0.obj"/>
    <mesh name="clutter/wardrobe/0/visual1" content_type="model/obj" file="meshes/wardrobe_0_visual1.obj"/>
    <mesh name="obj/tv/1/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/1/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/1/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/potted_plant/3/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/3/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/0/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/cup/1/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/1/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/potted_plant/4/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/4/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/book/1/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/1/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/2/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/2/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/2/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/cup/2/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/2/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/cup/3/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/3/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/book/3/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/3/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/4/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/4/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/4/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/potted_plant/5/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/5/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/book/5/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/5/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/5/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/6/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/6/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/vase/1/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/0/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/0/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/cup/4/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/4/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="6.2 5.85 0.1" pos="5.2 4.85 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="5.25 4.9 0.025" pos="5.2 4.85 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.7 0.05 1.25" pos="1.65 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="2 0.05 1.25" pos="5.25 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="1.65 0.05 1.25" pos="8.8 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="0.4055 0.05 1.25" pos="0.3555 3.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.8445 0.05 1.25" pos="2.5055 3.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.356 0.05 1.25" pos="3.606 3.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="1.194 0.05 1.25" pos="6.056 3.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.205 0.05 1.25" pos="0.155 5.1 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.245 0.05 1.25" pos="1.505 5.1 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.538 0.05 1.25" pos="2.188 5.1 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.462 0.05 1.25" pos="4.088 5.1 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.2225 0.05 1.25" pos="4.6725 5.1 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.7275 0.05 1.25" pos="6.5225 5.1 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.9 0.05 1.25" pos="0.85 9.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="1.45 0.05 1.25" pos="3.1 9.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="1.4 0.05 1.25" pos="5.85 9.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="1.65 0.05 1.25" pos="8.8 9.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 1.875 1.25" pos="0 1.825 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 0.775 1.25" pos="0 4.375 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 2.35 1.25" pos="0 7.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 2.35 1.25" pos="1.7 7.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="0.05 1.875 1.25" pos="3.3 1.825 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 1.3965 1.25" pos="4.5 6.4465 1.25" type="box" group="3"/>
    <geom name="struct/wall/col23" size="0.05 0.5035 1.25" pos="4.5 9.2465 1.25" type="box" group="3"/>
    <geom name="struct/wall/col24" size="0.05 1.875 1.25" pos="7.2 1.825 1.25" type="box" group="3"/>
    <geom name="struct/wall/col25" size="0.05 0.075 1.25" pos="7.2 3.675 1.25" type="box" group="3"/>
    <geom name="struct/wall/col26" size="0.05 0.075 1.25" pos="7.2 5.075 1.25" type="box" group="3"/>
    <geom name="struct/wall/col27" size="0.05 2.35 1.25" pos="7.2 7.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col28" size="0.05 4.9 1.25" pos="10.4 4.85 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="1.6 4.85 0.005" pos="8.8 4.85 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-4.61853e-14 -2.57572e-14 -6.66134e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.914 0.805 0.7 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.35 2.3 0.005" pos="5.85 7.4 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-3.64153e-14 -4.61853e-14 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.937 0.882 0.779 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.4 2.3 0.005" pos="3.1 7.4 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-2.04281e-14 -4.9738e-14 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.811 0.838 0.869 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="0.85 2.3 0.005" pos="0.85 7.4 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-2.9976e-15 -2.66454e-14 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.863 0.825 0.757 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="1.95 1.825 0.005" pos="5.25 1.825 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room4/floor"/>
    <geom name="struct/room4/walls" pos="-4.70735e-14 -1.57652e-14 -1.11022e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.745 0.808 0.735 1" material="struct/room4/walls" mesh="struct/room4/walls"/>
    <geom name="struct/room5/floor" size="1.65 1.825 0.005" pos="1.65 1.825 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room5/floor"/>
    <geom name="struct/room5/walls" pos="-8.88178e-15 -9.32587e-15 -6.66134e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.826 0.873 0.91 1" material="struct/room5/walls" mesh="struct/room5/walls"/>
    <geom name="struct/room6/floor" size="3.6 0.725 0.005" pos="3.6 4.375 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room6/floor"/>
    <geom name="struct/room6/walls" pos="-1.5099e-14 -2.30926e-14 -6.88338e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.865 0.896 0.837 1" material="struct/room6/walls" mesh="struct/room6/walls"/>
    <geom name="struct/exterior/walls" pos="-4.61853e-14 -4.35207e-14 -1.04361e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="5.2 4.85 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.389 0.377 0.358" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="5.2 4.85 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.389 0.377 0.358" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="9.873 5.4931 0" quat="0 0 0 1">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="4.02456e-16 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.24 0.318 0.465 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="1.51788e-17 0 -2.88658e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.305 0.411 0.592 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="0 0 -2.63678e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.545 0.362 0.216 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.457 1.0234 0.26" pos="0 0 0.26" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.175 0.8434 0.158" pos="-0.282 0 0.678" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.457 0.09 0.055" pos="0 -0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.457 0.09 0.055" pos="0 0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.47 6.15 0">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.309 0.311 0.332 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.06 0.061 0.07 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.072 0.083 0.103 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.6571 9.2509 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.547 0.239 0.2 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.575 0.251 0.205 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.859 0.75 0.576 1" mesh="obj/chair/0/visual2"/>
        <geom name="obj/chair/0/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.0935 0.4491 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.251 0.324 0.483 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.257 0.336 0.497 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.338 0.223 0.143 1" mesh="obj/chair/1/visual2"/>
        <geom name="obj/chair/1/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.438 2.1143 0">
      <body name="clutter/bookshelf/0/root">
        <geom name="clutter/bookshelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.432 0.267 0.164 1" mesh="clutter/bookshelf/0/visual0"/>
        <geom name="clutter/bookshelf/0/visual1" pos="2.60209e-18 0 -4.44089e-16" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.085 0.083 0.094 1" mesh="clutter/bookshelf/0/visual1"/>
        <geom name="clutter/bookshelf/0/col0" size="0.168 0.0125 0.9269" pos="0 -0.4791 0.9269" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col1" size="0.168 0.0125 0.9269" pos="0 0.4791 0.9269" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col2" size="0.168 0.4866 0.0125" pos="0 0 0.1075" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col3" size="0.168 0.4866 0.0125" pos="0 0 0.5347" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col4" size="0.168 0.4866 0.0125" pos="0 0 0.9619" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col5" size="0.168 0.4866 0.0125" pos="0 0 1.3891" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col6" size="0.168 0.4866 0.0125" pos="0 0 1.8413" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.1032 2.085 0" quat="0 0 0 1">
      <body name="clutter/cabinet/0/root">
        <geom name="clutter/cabinet/0/visual0" pos="4.51028e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.636 0.462 0.291 1" mesh="clutter/cabinet/0/visual0"/>
        <geom name="clutter/cabinet/0/visual1" pos="-5.27356e-16 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.941 0.933 0.864 1" mesh="clutter/cabinet/0/visual1"/>
        <geom name="clutter/cabinet/0/visual2" pos="-1.59595e-16 4.3944e-25 -6.10623e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.696 0.712 0.721 1" mesh="clutter/cabinet/0/visual2"/>
        <geom name="clutter/cabinet/0/col0" size="0.2193 0.837 0.3458" pos="-0.0075 0 0.3458" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.475 9.425 0" quat="0 0 0 1">
      <body name="clutter/floor_lamp/0/root">
        <geom name="clutter/floor_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.287 0.29 0.301 1" mesh="clutter/floor_lamp/0/visual0"/>
        <geom name="clutter/floor_lamp/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.799 0.808 0.83 1" mesh="clutter/floor_lamp/0/visual1"/>
        <geom name="clutter/floor_lamp/0/col0" size="0.14 0.015" pos="0 0 0.015" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/floor_lamp/0/col1" size="0.015 0.6224" pos="0 0 0.6524" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.1462 0.2538 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.291 0.433 0.364 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.209 0.43 0.172 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.0096 9.2985 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.124 0.124 0.135 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.574 0.576 0.599 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.9811 9.32 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.754 0.694 0.609 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.664 0.627 0.573 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.837 0.836 0.862 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.7238 7.1145 0">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.17 0.17 0.187 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.365 0.16 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.1 6.9937 0" quat="0.707107 0 0 0.707107">
      <body name="obj/dining_table/0/root">
        <geom name="obj/dining_table/0/visual0" pos="0 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.426 0.264 0.163 1" mesh="obj/dining_table/0/visual0"/>
        <geom name="obj/dining_table/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.301 0.3 0.32 1" mesh="obj/dining_table/0/visual1"/>
        <geom name="obj/dining_table/0/col0" size="0.4945 0.0325" pos="0 0 0.727" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col1" size="0.06 0.2722" pos="0 0 0.4222" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col2" size="0.28 0.075" pos="0 0 0.075" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.1 6.2474 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/2/root">
        <geom name="obj/chair/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.769 0.652 0.515 1" mesh="obj/chair/2/visual0"/>
        <geom name="obj/chair/2/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.645 0.564 0.466 1" mesh="obj/chair/2/visual1"/>
        <geom name="obj/chair/2/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.1 7.74 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/chair/3/root">
        <geom name="obj/chair/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.729 0.579 0.406 1" mesh="obj/chair/3/visual0"/>
        <geom name="obj/chair/3/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.655 0.567 0.472 1" mesh="obj/chair/3/visual1"/>
        <geom name="obj/chair/3/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.8463 6.9937 0" quat="0 0 0 -1">
      <body name="obj/chair/4/root">
        <geom name="obj/chair/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.786 0.614 0.437 1" mesh="obj/chair/4/visual0"/>
        <geom name="obj/chair/4/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.563 0.248 0.206 1" mesh="obj/chair/4/visual1"/>
        <geom name="obj/chair/4/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.3537 6.9937 0">
      <body name="obj/chair/5/root">
        <geom name="obj/chair/5/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.64 0.462 0.299 1" mesh="obj/chair/5/visual0"/>
        <geom name="obj/chair/5/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.251 0.331 0.48 1" mesh="obj/chair/5/visual1"/>
        <geom name="obj/chair/5/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/5/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/5/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/5/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/5/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/5/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.348 9.4032 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/cabinet/1/root">
        <geom name="clutter/cabinet/1/visual0" pos="4.51028e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.628 0.464 0.292 1" mesh="clutter/cabinet/1/visual0"/>
        <geom name="clutter/cabinet/1/visual1" pos="-5.27356e-16 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.873 0.876 0.855 1" mesh="clutter/cabinet/1/visual1"/>
        <geom name="clutter/cabinet/1/visual2" pos="-1.59595e-16 4.3944e-25 -6.10623e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.721 0.739 0.761 1" mesh="clutter/cabinet/1/visual2"/>
        <geom name="clutter/cabinet/1/col0" size="0.2193 0.837 0.3458" pos="-0.0075 0 0.3458" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.975 5.375 0">
      <body name="clutter/floor_lamp/1/root">
        <geom name="clutter/floor_lamp/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.299 0.297 0.312 1" mesh="clutter/floor_lamp/1/visual0"/>
        <geom name="clutter/floor_lamp/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.958 0.934 0.904 1" mesh="clutter/floor_lamp/1/visual1"/>
        <geom name="clutter/floor_lamp/1/col0" size="0.14 0.015" pos="0 0 0.015" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/floor_lamp/1/col1" size="0.015 0.6224" pos="0 0 0.6524" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.4132 8.4735 0">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="2.77556e-16 1.13659e-17 -1.16573e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.979 0.976 0.925 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" pos="-4.23273e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.982 0.957 0.922 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/col0" size="0.2483 0.1839 0.22" pos="0.09 0 0.22" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.0975 0.205 0.2041" pos="-0.2458 0 0.5841" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.38 6.9723 0">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.862 0.853 0.852 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.381 0.357 0.339 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.081 0.08 0.092 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.3348 1.082 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.565 0.372 0.227 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.894 0.895 0.853 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.328 0.333 0.352 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.6687 1.8519 0">
      <body name="clutter/wardrobe/0/root">
        <geom name="clutter/wardrobe/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.682 0.499 0.321 1" mesh="clutter/wardrobe/0/visual0"/>
        <geom name="clutter/wardrobe/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.816 0.826 0.842 1" mesh="clutter/wardrobe/0/visual1"/>
        <geom name="clutter/wardrobe/0/col0" size="0.2912 0.5148 1.0424" pos="-0.0075 0 1.0424" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.5393 3.38 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/tv/1/root">
        <geom name="obj/tv/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.709 0.714 0.74 1" mesh="obj/tv/1/visual0"/>
        <geom name="obj/tv/1/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.059 0.058 0.069 1" mesh="obj/tv/1/visual1"/>
        <geom name="obj/tv/1/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.07 0.081 0.101 1" mesh="obj/tv/1/visual2"/>
        <geom name="obj/tv/1/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/1/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/1/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.9954 1.082 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.328 0.22 0.139 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.937 0.913 0.914 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.625 0.541 0.454 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.0633 0.2638 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.338 0.222 0.144 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.084 0.084 0.094 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2538 3.9038 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.196 0.338 0.575 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.299 0.509 0.222 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.2979 4.8762 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/potted_plant/3/root">
        <geom name="obj/potted_plant/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.633 0.264 0.209 1" mesh="obj/potted_plant/3/visual0"/>
        <geom name="obj/potted_plant/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.217 0.447 0.18 1" mesh="obj/potted_plant/3/visual1"/>
        <geom name="obj/potted_plant/3/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/3/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.4555 2.0295 1.4016" quat="-3.67321e-06 0 0 -1">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.865 0.835 0.762 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.4332 2.2591 0.12">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.587 0.098 0.099 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.078 0.068 0.069 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.937 0.938 0.909 1" mesh="obj/book/0/visual2"/>
        <geom name="obj/book/0/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.3861 2.3056 0.9744" quat="-3.67321e-06 0 0 -1">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.318 0.48 0.399 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.335 0.19 0.095 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.4423 1.909 0.5472" quat="-3.67321e-06 0 0 -1">
      <body name="obj/cup/1/root">
        <geom name="obj/cup/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.18 0.175 0.195 1" mesh="obj/cup/1/visual0"/>
        <geom name="obj/cup/1/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.246 0.137 0.07 1" mesh="obj/cup/1/visual1"/>
        <geom name="obj/cup/1/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.4608 1.8062 0.9744">
      <body name="obj/potted_plant/4/root">
        <geom name="obj/potted_plant/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.204 0.35 0.609 1" mesh="obj/potted_plant/4/visual0"/>
        <geom name="obj/potted_plant/4/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.208 0.421 0.171 1" mesh="obj/potted_plant/4/visual1"/>
        <geom name="obj/potted_plant/4/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/4/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.3921 2.0844 0.9744">
      <body name="obj/book/1/root">
        <geom name="obj/book/1/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.704 0.574 0.415 1" mesh="obj/book/1/visual0"/>
        <geom name="obj/book/1/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.976 0.94 0.856 1" mesh="obj/book/1/visual1"/>
        <geom name="obj/book/1/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.4619 2.2464 0.5472" quat="-3.67321e-06 0 0 -1">
      <body name="obj/book/2/root">
        <geom name="obj/book/2/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.396 0.119 0.098 1" mesh="obj/book/2/visual0"/>
        <geom name="obj/book/2/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.386 0.118 0.097 1" mesh="obj/book/2/visual1"/>
        <geom name="obj/book/2/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.932 0.883 0.792 1" mesh="obj/book/2/visual2"/>
        <geom name="obj/book/2/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.3636 2.4077 0.5472" quat="-3.67321e-06 0 0 -1">
      <body name="obj/cup/2/root">
        <geom name="obj/cup/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.665 0.366 0.227 1" mesh="obj/cup/2/visual0"/>
        <geom name="obj/cup/2/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.252 0.14 0.07 1" mesh="obj/cup/2/visual1"/>
        <geom name="obj/cup/2/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.1146 2.6789 0.6916" quat="0.88172 0 0 0.471773">
      <body name="obj/cup/3/root">
        <geom name="obj/cup/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.283 0.432 0.364 1" mesh="obj/cup/3/visual0"/>
        <geom name="obj/cup/3/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.337 0.191 0.097 1" mesh="obj/cup/3/visual1"/>
        <geom name="obj/cup/3/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.1255 2.1187 0.6916" quat="0.943154 0 0 -0.332356">
      <body name="obj/book/3/root">
        <geom name="obj/book/3/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.564 0.334 0.185 1" mesh="obj/book/3/visual0"/>
        <geom name="obj/book/3/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.914 0.871 0.777 1" mesh="obj/book/3/visual1"/>
        <geom name="obj/book/3/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.5412 9.1598 0.8879" quat="0.981067 0 0 0.193668">
      <body name="obj/book/4/root">
        <geom name="obj/book/4/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.753 0.596 0.43 1" mesh="obj/book/4/visual0"/>
        <geom name="obj/book/4/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.157 0.362 0.206 1" mesh="obj/book/4/visual1"/>
        <geom name="obj/book/4/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="1 1 0.976 1" mesh="obj/book/4/visual2"/>
        <geom name="obj/book/4/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.1479 6.755 0.7595" quat="0.958129 0 0 -0.286335">
      <body name="obj/potted_plant/5/root">
        <geom name="obj/potted_plant/5/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.686 0.374 0.234 1" mesh="obj/potted_plant/5/visual0"/>
        <geom name="obj/potted_plant/5/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.19 0.38 0.265 1" mesh="obj/potted_plant/5/visual1"/>
        <geom name="obj/potted_plant/5/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/5/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.8998 9.4363 0.6916" quat="0.71267 0 0 -0.7015">
      <body name="obj/book/5/root">
        <geom name="obj/book/5/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.678 0.545 0.391 1" mesh="obj/book/5/visual0"/>
        <geom name="obj/book/5/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.294 0.166 0.097 1" mesh="obj/book/5/visual1"/>
        <geom name="obj/book/5/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.9 0.877 0.784 1" mesh="obj/book/5/visual2"/>
        <geom name="obj/book/5/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.7361 9.425 0.6916" quat="0.432755 0 0 0.901512">
      <body name="obj/book/6/root">
        <geom name="obj/book/6/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.141 0.336 0.192 1" mesh="obj/book/6/visual0"/>
        <geom name="obj/book/6/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.912 0.906 0.879 1" mesh="obj/book/6/visual1"/>
        <geom name="obj/book/6/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.6727 9.4203 0.6916" quat="0.614772 0 0 -0.788705">
      <body name="obj/vase/1/root">
        <geom name="obj/vase/1/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.192 0.189 0.209 1" mesh="obj/vase/1/visual0"/>
        <geom name="obj/vase/1/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.0751 0.2566 0.5462" quat="0.75447 0 0 0.656334">
      <body name="clutter/table_lamp/0/root">
        <geom name="clutter/table_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.959 0.974 0.941 1" mesh="clutter/table_lamp/0/visual0"/>
        <geom name="clutter/table_lamp/0/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.97 0.945 0.935 1" mesh="clutter/table_lamp/0/visual1"/>
        <geom name="clutter/table_lamp/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.852 0.865 0.878 1" mesh="clutter/table_lamp/0/visual2"/>
        <geom name="clutter/table_lamp/0/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/0/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.153 0.2815 0.1" quat="0.707105 0 0 0.707108">
      <body name="obj/cup/4/root">
        <geom name="obj/cup/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.979 0.972 0.944 1" mesh="obj/cup/4/visual0"/>
        <geom name="obj/cup/4/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.242 0.136 0.069 1" mesh="obj/cup/4/visual1"/>
        <geom name="obj/cup/4/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
