<mujoco model="Penrith">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.296 0.296 0.296" diffuse="0.362 0.362 0.362" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="clutter/coffee_table/0/main"/>
    <default class="clutter/rug/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="clutter/side_table/1/main"/>
    <default class="obj/tv/0/main"/>
    <default class="clutter/bookshelf/0/main"/>
    <default class="clutter/floor_lamp/0/main"/>
    <default class="obj/dining_table/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="obj/chair/2/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/oven/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="clutter/desk/0/main"/>
    <default class="obj/chair/3/main"/>
    <default class="clutter/bookshelf/1/main"/>
    <default class="clutter/shelf/0/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/1/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/2/main"/>
    <default class="clutter/rug/1/main"/>
    <default class="obj/bed/1/main"/>
    <default class="clutter/rug/2/main"/>
    <default class="clutter/dresser/0/main"/>
    <default class="obj/tv/1/main"/>
    <default class="obj/potted_plant/3/main"/>
    <default class="obj/potted_plant/4/main"/>
    <default class="obj/clock/0/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/book/1/main"/>
    <default class="obj/book/2/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="obj/bottle/1/main"/>
    <default class="clutter/table_lamp/0/main"/>
    <default class="obj/potted_plant/5/main"/>
    <default class="obj/clock/1/main"/>
    <default class="obj/clock/2/main"/>
    <default class="obj/book/3/main"/>
    <default class="obj/vase/1/main"/>
    <default class="obj/book/4/main"/>
    <default class="obj/book/5/main"/>
    <default class="obj/book/6/main"/>
    <default class="obj/book/7/main"/>
    <default class="obj/clock/3/main"/>
    <default class="clutter/table_lamp/1/main"/>
    <default class="obj/book/8/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="carpet_0" file="carpet_0.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="wood_0" file="wood_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_1" file="tiles_1.png"/>
    <texture type="2d" colorspace="linear" name="wood_1" file="wood_1.png"/>
    <texture type="2d" colorspace="linear" name="tiles_0" file="tiles_0.png"/>
    <material name="struct/room0/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.825 0.74 0.66 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.936 0.917 0.893 1"/>
    <material name="struct/room1/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.632 0.435 0.31 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.985 0.989 0.968 1"/>
    <material name="struct/room2/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.965 0.971 0.943 1"/>
    <material name="struct/room2/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.921 0.815 0.711 1"/>
    <material name="struct/room3/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.514 0.369 0.263 1"/>
    <material name="struct/room3/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.887 0.863 0.94 1"/>
    <material name="struct/room4/floor" texture="tiles_0" texrepeat="0.833333 0.833333" texuniform="true" specular="0.1" shininess="0.2" rgba="0.871 0.815 0.765 1"/>
    <material name="struct/room4/walls" texture="tiles_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.688 0.725 0.739 1"/>
    <material name="struct/room5/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.832 0.789 0.69 1"/>
    <material name="struct/room5/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.913 0.89 0.824 1"/>
    <material name="struct/room6/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.699 0.505 0.502 1"/>
    <material name="struct/room6/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.835 0.879 0.921 1"/>
    <material name="struct/room7/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.659 0.735 0.803 1"/>
    <material name="struct/room7/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.696 0.747 0.829 1"/>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 5.85 0 0 5.85 0 2.5 5.85 0.05 0 5.85 0.05 2.5 -0.05 4.35 0 -0.05 4.35 2.5 -0.05 4.4 0 -0.05 4.4 2.5 0.3 4.35 0 0.3 4.35 2.5 0.3 4.4 0 0.3 4.4 2.5 4.15 4.35 0 4.15 4.35 2.5 4.15 4.4 0 4.15 4.4 2.5 4.5 4.35 0 4.5 4.35 2.5 4.5 4.4 0 4.5 4.4 2.5 4.4 4.35 0 4.4 4.35 2.5 4.4 4.4 0 4.4 4.4 2.5 4.55 4.35 0 4.55 4.35 2.5 4.55 4.4 0 4.55 4.4 2.5 5.7 4.35 0 5.7 4.35 2.5 5.7 4.4 0 5.7 4.4 2.5 5.85 4.35 0 5.85 4.35 2.5 5.85 4.4 0 5.85 4.4 2.5 0 -0.05 0 0 -0.05 2.5 0 4.45 0 0 4.45 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 4.45 0 0.05 4.45 2.5 5.75 -0.05 0 5.75 -0.05 2.5 5.75 0.779 0 5.75 0.779 2.5 5.8 -0.05 0 5.8 -0.05 2.5 5.8 0.779 0 5.8 0.779 2.5 5.75 1.679 0 5.75 1.679 2.5 5.75 2.45 0 5.75 2.45 2.5 5.8 1.679 0 5.8 1.679 2.5 5.8 2.45 0 5.8 2.45 2.5 5.75 0.729 2.1 5.75 0.729 2.5 5.75 1.729 2.1 5.75 1.729 2.5 5.8 0.729 2.1 5.8 0.729 2.5 5.8 1.729 2.1 5.8 1.729 2.5 5.75 2.35 0 5.75 2.35 2.5 5.75 2.831 0 5.75 2.831 2.5 5.8 2.35 0 5.8 2.35 2.5 5.8 2.831 0 5.8 2.831 2.5 5.75 3.731 0 5.75 3.731 2.5 5.75 4.15 0 5.75 4.15 2.5 5.8 3.731 0 5.8 3.731 2.5 5.8 4.15 0 5.8 4.15 2.5 5.75 2.781 2.1 5.75 2.781 2.5 5.75 3.781 2.1 5.75 3.781 2.5 5.8 2.781 2.1 5.8 2.781 2.5 5.8 3.781 2.1 5.8 3.781 2.5 5.75 4.05 0 5.75 4.05 2.5 5.75 4.45 0 5.75 4.45 2.5 5.8 4.05 0 5.8 4.05 2.5 5.8 4.45 0 5.8 4.45 2.5" texcoord="-0.025 0 -0.025 1.25 0 0 0 1.25 2.925 0 2.925 1.25 2.95 0 2.95 1.25 2.15 0 2.15 1.25 2.175 0 2.175 1.25 2.325 0 2.325 1.25 2.35 0 2.35 1.25 4.25 0 4.25 1.25 4.275 0 4.275 1.25 4.425 0 4.425 1.25 4.45 0 4.45 1.25 4.375 0 4.375 1.25 4.4 0 4.4 1.25 4.45 0 4.45 1.25 4.475 0 4.475 1.25 5.025 0 5.025 1.25 5.05 0 5.05 1.25 5.1 0 5.1 1.25 5.125 0 5.125 1.25 -0.025 0 -0.025 1.25 2.225 0 2.225 1.25 0 0 0 1.25 2.25 0 2.25 1.25 2.85 0 2.85 1.25 3.2645 0 3.2645 1.25 2.875 0 2.875 1.25 3.2895 0 3.2895 1.25 3.7145 0 3.7145 1.25 4.1 0 4.1 1.25 3.7395 0 3.7395 1.25 4.125 0 4.125 1.25 3.2395 1.05 3.2395 1.25 3.7395 1.05 3.7395 1.25 3.2645 1.05 3.2645 1.25 3.7645 1.05 3.7645 1.25 4.05 0 4.05 1.25 4.2905 0 4.2905 1.25 4.075 0 4.075 1.25 4.3155 0 4.3155 1.25 4.7405 0 4.7405 1.25 4.95 0 4.95 1.25 4.7655 0 4.7655 1.25 4.975 0 4.975 1.25 4.2655 1.05 4.2655 1.25 4.7655 1.05 4.7655 1.25 4.2905 1.05 4.2905 1.25 4.7905 1.05 4.7905 1.25 4.9 0 4.9 1.25 5.1 0 5.1 1.25 4.925 0 4.925 1.25 5.125 0 5.125 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102"/>
    <mesh name="struct/room1/walls" vertex="-0.05 4.4 0 -0.05 4.4 2.5 -0.05 4.45 0 -0.05 4.45 2.5 0.3 4.4 0 0.3 4.4 2.5 0.3 4.45 0 0.3 4.45 2.5 4.15 4.4 0 4.15 4.4 2.5 4.15 4.45 0 4.15 4.45 2.5 4.5 4.4 0 4.5 4.4 2.5 4.5 4.45 0 4.5 4.45 2.5 -0.05 7.15 0 -0.05 7.15 2.5 -0.05 7.2 0 -0.05 7.2 2.5 4.5 7.15 0 4.5 7.15 2.5 4.5 7.2 0 4.5 7.2 2.5 0 4.35 0 0 4.35 2.5 0 7.25 0 0 7.25 2.5 0.05 4.35 0 0.05 4.35 2.5 0.05 7.25 0 0.05 7.25 2.5 4.4 4.35 0 4.4 4.35 2.5 4.4 5.866 0 4.4 5.866 2.5 4.45 4.35 0 4.45 4.35 2.5 4.45 5.866 0 4.45 5.866 2.5 4.4 6.766 0 4.4 6.766 2.5 4.4 7.25 0 4.4 7.25 2.5 4.45 6.766 0 4.45 6.766 2.5 4.45 7.25 0 4.45 7.25 2.5 4.4 5.816 2.1 4.4 5.816 2.5 4.4 6.816 2.1 4.4 6.816 2.5 4.45 5.816 2.1 4.45 5.816 2.5 4.45 6.816 2.1 4.45 6.816 2.5" texcoord="2.175 0 2.175 1.25 2.2 0 2.2 1.25 2.35 0 2.35 1.25 2.375 0 2.375 1.25 4.275 0 4.275 1.25 4.3 0 4.3 1.25 4.45 0 4.45 1.25 4.475 0 4.475 1.25 3.55 0 3.55 1.25 3.575 0 3.575 1.25 5.825 0 5.825 1.25 5.85 0 5.85 1.25 2.175 0 2.175 1.25 3.625 0 3.625 1.25 2.2 0 2.2 1.25 3.65 0 3.65 1.25 4.375 0 4.375 1.25 5.133 0 5.133 1.25 4.4 0 4.4 1.25 5.158 0 5.158 1.25 5.583 0 5.583 1.25 5.825 0 5.825 1.25 5.608 0 5.608 1.25 5.85 0 5.85 1.25 5.108 1.05 5.108 1.25 5.608 1.05 5.608 1.25 5.133 1.05 5.133 1.25 5.633 1.05 5.633 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room2/walls" vertex="-0.05 7.2 0 -0.05 7.2 2.5 -0.05 7.25 0 -0.05 7.25 2.5 4.5 7.2 0 4.5 7.2 2.5 4.5 7.25 0 4.5 7.25 2.5 -0.05 9.65 0 -0.05 9.65 2.5 -0.05 9.7 0 -0.05 9.7 2.5 4.5 9.65 0 4.5 9.65 2.5 4.5 9.7 0 4.5 9.7 2.5 0 7.15 0 0 7.15 2.5 0 9.75 0 0 9.75 2.5 0.05 7.15 0 0.05 7.15 2.5 0.05 9.75 0 0.05 9.75 2.5 4.4 7.15 0 4.4 7.15 2.5 4.4 7.575 0 4.4 7.575 2.5 4.45 7.15 0 4.45 7.15 2.5 4.45 7.575 0 4.45 7.575 2.5 4.4 8.475 0 4.4 8.475 2.5 4.4 9.75 0 4.4 9.75 2.5 4.45 8.475 0 4.45 8.475 2.5 4.45 9.75 0 4.45 9.75 2.5 4.4 7.525 2.1 4.4 7.525 2.5 4.4 8.525 2.1 4.4 8.525 2.5 4.45 7.525 2.1 4.45 7.525 2.5 4.45 8.525 2.1 4.45 8.525 2.5" texcoord="3.575 0 3.575 1.25 3.6 0 3.6 1.25 5.85 0 5.85 1.25 5.875 0 5.875 1.25 4.8 0 4.8 1.25 4.825 0 4.825 1.25 7.075 0 7.075 1.25 7.1 0 7.1 1.25 3.575 0 3.575 1.25 4.875 0 4.875 1.25 3.6 0 3.6 1.25 4.9 0 4.9 1.25 5.775 0 5.775 1.25 5.9875 0 5.9875 1.25 5.8 0 5.8 1.25 6.0125 0 6.0125 1.25 6.4375 0 6.4375 1.25 7.075 0 7.075 1.25 6.4625 0 6.4625 1.25 7.1 0 7.1 1.25 5.9625 1.05 5.9625 1.25 6.4625 1.05 6.4625 1.25 5.9875 1.05 5.9875 1.25 6.4875 1.05 6.4875 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="5.75 0 0 5.75 0 2.5 5.75 0.05 0 5.75 0.05 2.5 9.65 0 0 9.65 0 2.5 9.65 0.05 0 9.65 0.05 2.5 5.75 2.35 0 5.75 2.35 2.5 5.75 2.4 0 5.75 2.4 2.5 9.65 2.35 0 9.65 2.35 2.5 9.65 2.4 0 9.65 2.4 2.5 5.8 -0.05 0 5.8 -0.05 2.5 5.8 0.779 0 5.8 0.779 2.5 5.85 -0.05 0 5.85 -0.05 2.5 5.85 0.779 0 5.85 0.779 2.5 5.8 1.679 0 5.8 1.679 2.5 5.8 2.45 0 5.8 2.45 2.5 5.85 1.679 0 5.85 1.679 2.5 5.85 2.45 0 5.85 2.45 2.5 5.8 0.729 2.1 5.8 0.729 2.5 5.8 1.729 2.1 5.8 1.729 2.5 5.85 0.729 2.1 5.85 0.729 2.5 5.85 1.729 2.1 5.85 1.729 2.5 9.55 -0.05 0 9.55 -0.05 2.5 9.55 2.45 0 9.55 2.45 2.5 9.6 -0.05 0 9.6 -0.05 2.5 9.6 2.45 0 9.6 2.45 2.5" texcoord="2.875 0 2.875 1.25 2.9 0 2.9 1.25 4.825 0 4.825 1.25 4.85 0 4.85 1.25 4.05 0 4.05 1.25 4.075 0 4.075 1.25 6 0 6 1.25 6.025 0 6.025 1.25 2.875 0 2.875 1.25 3.2895 0 3.2895 1.25 2.9 0 2.9 1.25 3.3145 0 3.3145 1.25 3.7395 0 3.7395 1.25 4.125 0 4.125 1.25 3.7645 0 3.7645 1.25 4.15 0 4.15 1.25 3.2645 1.05 3.2645 1.25 3.7645 1.05 3.7645 1.25 3.2895 1.05 3.2895 1.25 3.7895 1.05 3.7895 1.25 4.75 0 4.75 1.25 6 0 6 1.25 4.775 0 4.775 1.25 6.025 0 6.025 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room4/walls" vertex="5.75 2.4 0 5.75 2.4 2.5 5.75 2.45 0 5.75 2.45 2.5 9.65 2.4 0 9.65 2.4 2.5 9.65 2.45 0 9.65 2.45 2.5 5.75 4.05 0 5.75 4.05 2.5 5.75 4.1 0 5.75 4.1 2.5 9.65 4.05 0 9.65 4.05 2.5 9.65 4.1 0 9.65 4.1 2.5 5.8 2.35 0 5.8 2.35 2.5 5.8 2.831 0 5.8 2.831 2.5 5.85 2.35 0 5.85 2.35 2.5 5.85 2.831 0 5.85 2.831 2.5 5.8 3.731 0 5.8 3.731 2.5 5.8 4.15 0 5.8 4.15 2.5 5.85 3.731 0 5.85 3.731 2.5 5.85 4.15 0 5.85 4.15 2.5 5.8 2.781 2.1 5.8 2.781 2.5 5.8 3.781 2.1 5.8 3.781 2.5 5.85 2.781 2.1 5.85 2.781 2.5 5.85 3.781 2.1 5.85 3.781 2.5 9.55 2.35 0 9.55 2.35 2.5 9.55 4.15 0 9.55 4.15 2.5 9.6 2.35 0 9.6 2.35 2.5 9.6 4.15 0 9.6 4.15 2.5" texcoord="13.5833 0 13.5833 4.1667 13.6667 0 13.6667 4.1667 20.0833 0 20.0833 4.1667 20.1667 0 20.1667 4.1667 16.3333 0 16.3333 4.1667 16.4167 0 16.4167 4.1667 22.8333 0 22.8333 4.1667 22.9167 0 22.9167 4.1667 13.5833 0 13.5833 4.1667 14.385 0 14.385 4.1667 13.6667 0 13.6667 4.1667 14.4683 0 14.4683 4.1667 15.885 0 15.885 4.1667 16.5833 0 16.5833 4.1667 15.9683 0 15.9683 4.1667 16.6667 0 16.6667 4.1667 14.3017 3.5 14.3017 4.1667 15.9683 3.5 15.9683 4.1667 14.385 3.5 14.385 4.1667 16.0517 3.5 16.0517 4.1667 19.8333 0 19.8333 4.1667 22.8333 0 22.8333 4.1667 19.9167 0 19.9167 4.1667 22.9167 0 22.9167 4.1667" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room5/walls" vertex="5.75 4.1 0 5.75 4.1 2.5 5.75 4.15 0 5.75 4.15 2.5 9.65 4.1 0 9.65 4.1 2.5 9.65 4.15 0 9.65 4.15 2.5 5.75 6.85 0 5.75 6.85 2.5 5.75 6.9 0 5.75 6.9 2.5 9.65 6.85 0 9.65 6.85 2.5 9.65 6.9 0 9.65 6.9 2.5 5.8 4.05 0 5.8 4.05 2.5 5.8 4.45 0 5.8 4.45 2.5 5.85 4.05 0 5.85 4.05 2.5 5.85 4.45 0 5.85 4.45 2.5 5.8 4.35 0 5.8 4.35 2.5 5.8 4.909 0 5.8 4.909 2.5 5.85 4.35 0 5.85 4.35 2.5 5.85 4.909 0 5.85 4.909 2.5 5.8 5.809 0 5.8 5.809 2.5 5.8 6.95 0 5.8 6.95 2.5 5.85 5.809 0 5.85 5.809 2.5 5.85 6.95 0 5.85 6.95 2.5 5.8 4.859 2.1 5.8 4.859 2.5 5.8 5.859 2.1 5.8 5.859 2.5 5.85 4.859 2.1 5.85 4.859 2.5 5.85 5.859 2.1 5.85 5.859 2.5 9.55 4.05 0 9.55 4.05 2.5 9.55 6.95 0 9.55 6.95 2.5 9.6 4.05 0 9.6 4.05 2.5 9.6 6.95 0 9.6 6.95 2.5" texcoord="4.925 0 4.925 1.25 4.95 0 4.95 1.25 6.875 0 6.875 1.25 6.9 0 6.9 1.25 6.3 0 6.3 1.25 6.325 0 6.325 1.25 8.25 0 8.25 1.25 8.275 0 8.275 1.25 4.925 0 4.925 1.25 5.125 0 5.125 1.25 4.95 0 4.95 1.25 5.15 0 5.15 1.25 5.075 0 5.075 1.25 5.3545 0 5.3545 1.25 5.1 0 5.1 1.25 5.3795 0 5.3795 1.25 5.8045 0 5.8045 1.25 6.375 0 6.375 1.25 5.8295 0 5.8295 1.25 6.4 0 6.4 1.25 5.3295 1.05 5.3295 1.25 5.8295 1.05 5.8295 1.25 5.3545 1.05 5.3545 1.25 5.8545 1.05 5.8545 1.25 6.8 0 6.8 1.25 8.25 0 8.25 1.25 6.825 0 6.825 1.25 8.275 0 8.275 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room6/walls" vertex="5.75 6.9 0 5.75 6.9 2.5 5.75 6.95 0 5.75 6.95 2.5 9.65 6.9 0 9.65 6.9 2.5 9.65 6.95 0 9.65 6.95 2.5 5.75 9.65 0 5.75 9.65 2.5 5.75 9.7 0 5.75 9.7 2.5 9.65 9.65 0 9.65 9.65 2.5 9.65 9.7 0 9.65 9.7 2.5 5.8 6.85 0 5.8 6.85 2.5 5.8 7.848 0 5.8 7.848 2.5 5.85 6.85 0 5.85 6.85 2.5 5.85 7.848 0 5.85 7.848 2.5 5.8 8.748 0 5.8 8.748 2.5 5.8 9.75 0 5.8 9.75 2.5 5.85 8.748 0 5.85 8.748 2.5 5.85 9.75 0 5.85 9.75 2.5 5.8 7.798 2.1 5.8 7.798 2.5 5.8 8.798 2.1 5.8 8.798 2.5 5.85 7.798 2.1 5.85 7.798 2.5 5.85 8.798 2.1 5.85 8.798 2.5 9.55 6.85 0 9.55 6.85 2.5 9.55 9.75 0 9.55 9.75 2.5 9.6 6.85 0 9.6 6.85 2.5 9.6 9.75 0 9.6 9.75 2.5" texcoord="6.325 0 6.325 1.25 6.35 0 6.35 1.25 8.275 0 8.275 1.25 8.3 0 8.3 1.25 7.7 0 7.7 1.25 7.725 0 7.725 1.25 9.65 0 9.65 1.25 9.675 0 9.675 1.25 6.325 0 6.325 1.25 6.824 0 6.824 1.25 6.35 0 6.35 1.25 6.849 0 6.849 1.25 7.274 0 7.274 1.25 7.775 0 7.775 1.25 7.299 0 7.299 1.25 7.8 0 7.8 1.25 6.799 1.05 6.799 1.25 7.299 1.05 7.299 1.25 6.824 1.05 6.824 1.25 7.324 1.05 7.324 1.25 8.2 0 8.2 1.25 9.65 0 9.65 1.25 8.225 0 8.225 1.25 9.675 0 9.675 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room7/walls" vertex="4.4 4.4 0 4.4 4.4 2.5 4.4 4.45 0 4.4 4.45 2.5 4.55 4.4 0 4.55 4.4 2.5 4.55 4.45 0 4.55 4.45 2.5 5.7 4.4 0 5.7 4.4 2.5 5.7 4.45 0 5.7 4.45 2.5 5.85 4.4 0 5.85 4.4 2.5 5.85 4.45 0 5.85 4.45 2.5 4.4 9.65 0 4.4 9.65 2.5 4.4 9.7 0 4.4 9.7 2.5 5.85 9.65 0 5.85 9.65 2.5 5.85 9.7 0 5.85 9.7 2.5 4.45 4.35 0 4.45 4.35 2.5 4.45 5.866 0 4.45 5.866 2.5 4.5 4.35 0 4.5 4.35 2.5 4.5 5.866 0 4.5 5.866 2.5 4.45 6.766 0 4.45 6.766 2.5 4.45 7.25 0 4.45 7.25 2.5 4.5 6.766 0 4.5 6.766 2.5 4.5 7.25 0 4.5 7.25 2.5 4.45 5.816 2.1 4.45 5.816 2.5 4.45 6.816 2.1 4.45 6.816 2.5 4.5 5.816 2.1 4.5 5.816 2.5 4.5 6.816 2.1 4.5 6.816 2.5 4.45 7.15 0 4.45 7.15 2.5 4.45 7.575 0 4.45 7.575 2.5 4.5 7.15 0 4.5 7.15 2.5 4.5 7.575 0 4.5 7.575 2.5 4.45 8.475 0 4.45 8.475 2.5 4.45 9.75 0 4.45 9.75 2.5 4.5 8.475 0 4.5 8.475 2.5 4.5 9.75 0 4.5 9.75 2.5 4.45 7.525 2.1 4.45 7.525 2.5 4.45 8.525 2.1 4.45 8.525 2.5 4.5 7.525 2.1 4.5 7.525 2.5 4.5 8.525 2.1 4.5 8.525 2.5 5.75 4.35 0 5.75 4.35 2.5 5.75 4.909 0 5.75 4.909 2.5 5.8 4.35 0 5.8 4.35 2.5 5.8 4.909 0 5.8 4.909 2.5 5.75 5.809 0 5.75 5.809 2.5 5.75 6.95 0 5.75 6.95 2.5 5.8 5.809 0 5.8 5.809 2.5 5.8 6.95 0 5.8 6.95 2.5 5.75 4.859 2.1 5.75 4.859 2.5 5.75 5.859 2.1 5.75 5.859 2.5 5.8 4.859 2.1 5.8 4.859 2.5 5.8 5.859 2.1 5.8 5.859 2.5 5.75 6.85 0 5.75 6.85 2.5 5.75 7.848 0 5.75 7.848 2.5 5.8 6.85 0 5.8 6.85 2.5 5.8 7.848 0 5.8 7.848 2.5 5.75 8.748 0 5.75 8.748 2.5 5.75 9.75 0 5.75 9.75 2.5 5.8 8.748 0 5.8 8.748 2.5 5.8 9.75 0 5.8 9.75 2.5 5.75 7.798 2.1 5.75 7.798 2.5 5.75 8.798 2.1 5.75 8.798 2.5 5.8 7.798 2.1 5.8 7.798 2.5 5.8 8.798 2.1 5.8 8.798 2.5" texcoord="4.4 0 4.4 1.25 4.425 0 4.425 1.25 4.475 0 4.475 1.25 4.5 0 4.5 1.25 5.05 0 5.05 1.25 5.075 0 5.075 1.25 5.125 0 5.125 1.25 5.15 0 5.15 1.25 7.025 0 7.025 1.25 7.05 0 7.05 1.25 7.75 0 7.75 1.25 7.775 0 7.775 1.25 4.4 0 4.4 1.25 5.158 0 5.158 1.25 4.425 0 4.425 1.25 5.183 0 5.183 1.25 5.608 0 5.608 1.25 5.85 0 5.85 1.25 5.633 0 5.633 1.25 5.875 0 5.875 1.25 5.133 1.05 5.133 1.25 5.633 1.05 5.633 1.25 5.158 1.05 5.158 1.25 5.658 1.05 5.658 1.25 5.8 0 5.8 1.25 6.0125 0 6.0125 1.25 5.825 0 5.825 1.25 6.0375 0 6.0375 1.25 6.4625 0 6.4625 1.25 7.1 0 7.1 1.25 6.4875 0 6.4875 1.25 7.125 0 7.125 1.25 5.9875 1.05 5.9875 1.25 6.4875 1.05 6.4875 1.25 6.0125 1.05 6.0125 1.25 6.5125 1.05 6.5125 1.25 5.05 0 5.05 1.25 5.3295 0 5.3295 1.25 5.075 0 5.075 1.25 5.3545 0 5.3545 1.25 5.7795 0 5.7795 1.25 6.35 0 6.35 1.25 5.8045 0 5.8045 1.25 6.375 0 6.375 1.25 5.3045 1.05 5.3045 1.25 5.8045 1.05 5.8045 1.25 5.3295 1.05 5.3295 1.25 5.8295 1.05 5.8295 1.25 6.3 0 6.3 1.25 6.799 0 6.799 1.25 6.325 0 6.325 1.25 6.824 0 6.824 1.25 7.249 0 7.249 1.25 7.75 0 7.75 1.25 7.274 0 7.274 1.25 7.775 0 7.775 1.25 6.774 1.05 6.774 1.25 7.274 1.05 7.274 1.25 6.799 1.05 6.799 1.25 7.299 1.05 7.299 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102 105 107 104 108 105 104 104 107 106 106 108 104 105 111 107 109 105 108 109 111 105 107 111 106 110 108 106 106 111 110 110 109 108 111 109 110 113 115 112 116 113 112 112 115 114 114 116 112 113 119 115 117 113 116 117 119 113 115 119 114 118 116 114 114 119 118 118 117 116 119 117 118"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 5.85 -0.05 0 5.85 -0.05 2.5 5.85 0 0 5.85 0 2.5 5.75 -0.05 0 5.75 -0.05 2.5 5.75 0 0 5.75 0 2.5 9.65 -0.05 0 9.65 -0.05 2.5 9.65 0 0 9.65 0 2.5 -0.05 9.7 0 -0.05 9.7 2.5 -0.05 9.75 0 -0.05 9.75 2.5 4.5 9.7 0 4.5 9.7 2.5 4.5 9.75 0 4.5 9.75 2.5 4.4 9.7 0 4.4 9.7 2.5 4.4 9.75 0 4.4 9.75 2.5 5.85 9.7 0 5.85 9.7 2.5 5.85 9.75 0 5.85 9.75 2.5 5.75 9.7 0 5.75 9.7 2.5 5.75 9.75 0 5.75 9.75 2.5 9.65 9.7 0 9.65 9.7 2.5 9.65 9.75 0 9.65 9.75 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 4.45 0 -0.05 4.45 2.5 0 -0.05 0 0 -0.05 2.5 0 4.45 0 0 4.45 2.5 -0.05 4.35 0 -0.05 4.35 2.5 -0.05 7.25 0 -0.05 7.25 2.5 0 4.35 0 0 4.35 2.5 0 7.25 0 0 7.25 2.5 -0.05 7.15 0 -0.05 7.15 2.5 -0.05 9.75 0 -0.05 9.75 2.5 0 7.15 0 0 7.15 2.5 0 9.75 0 0 9.75 2.5 9.6 -0.05 0 9.6 -0.05 2.5 9.6 2.45 0 9.6 2.45 2.5 9.65 -0.05 0 9.65 -0.05 2.5 9.65 2.45 0 9.65 2.45 2.5 9.6 2.35 0 9.6 2.35 2.5 9.6 4.15 0 9.6 4.15 2.5 9.65 2.35 0 9.65 2.35 2.5 9.65 4.15 0 9.65 4.15 2.5 9.6 4.05 0 9.6 4.05 2.5 9.6 6.95 0 9.6 6.95 2.5 9.65 4.05 0 9.65 4.05 2.5 9.65 6.95 0 9.65 6.95 2.5 9.6 6.85 0 9.6 6.85 2.5 9.6 9.75 0 9.6 9.75 2.5 9.65 6.85 0 9.65 6.85 2.5 9.65 9.75 0 9.65 9.75 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="clutter/coffee_table/0/visual0" content_type="model/obj" file="meshes/coffee_table_0_visual0.obj"/>
    <mesh name="clutter/coffee_table/0/visual1" content_type="model/obj" file="meshes/coffee_table_0_visual1.obj"/>
    <mesh name="clutter/rug/0/visual0" content_type="model/obj" file="meshes/rug_1_visual0.obj"/>
    <mesh name="clutter/rug/0/visual1" content_type="model/obj" file="meshes/rug_1_visual1.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_1_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_1_visual1.obj"/>
    <mesh name="clutter/side_table/1/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/1/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="clutter/bookshelf/0/visual0" content_type="model/obj" file="meshes/bookshelf_0_visual0.obj"/>
    <mesh name="clutter/bookshelf/0/visual1" content_type="model/obj" file="meshes/bookshelf_0_visual1.obj"/>
    <mesh name="clutter/floor_lamp/0/visual0" content_type="model/obj" file="meshes/floor_lamp_0_visual0.obj"/>
    <mesh name="clutter/floor_lamp/0/visual1" content_type="model/obj" file="meshes/floor_lamp_0_visual1.obj"/>
    <mesh name="obj/dining_table/0/visual0" content_type="model/obj" file="meshes/dining_table_1_visual0.obj"/>
    <mesh name="obj/dining_table/0/visual1" content_type="model/obj" file="meshes/dining_table_1_visual1.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/1/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="obj/chair/2/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/2/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/2/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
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
    <mesh name="clutter/desk/0/visual0" content_type="model/obj" file="meshes/desk_0_visual0.obj"/>
    <mesh name="clutter/desk/0/visual1" content_type="model/obj" file="meshes/desk_0_visual1.obj"/>
    <mesh name="clutter/desk/0/visual2" content_type="model/obj" file="meshes/desk_0_visual2.obj"/>
    <mesh name="obj/chair/3/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/3/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/3/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="clutter/bookshelf/1/visual0" content_type="model/obj" file="meshes/bookshelf_0_visual0.obj"/>
    <mesh name="clutter/bookshelf/1/visual1" content_type="model/obj" file="meshes/bookshelf_0_visual1.obj"/>
    <mesh name="clutter/shelf/0/visual0" content_type="model/obj" file="meshes/shelf_0_visual0.obj"/>
    <mesh name="clutter/shelf/0/visual1" content_type="model/obj" file="meshes/shelf_0_visual1.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/1/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/1/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/side_table/2/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/2/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/rug/1/visual0" content_type="model/obj" file="meshes/rug_0_visual0.obj"/>
    <mesh name="clutter/rug/1/visual1" content_type="model/obj" file="meshes/rug_0_visual1.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="clutter/rug/2/visual0" content_type="model/obj" file="meshes/rug_0_visual0.obj"/>
    <mesh name="clutter/rug/2/visual1" content_type="model/obj" file="meshes/rug_0_visual1.obj"/>
    <mesh name="clutter/dresser/0/visual0" content_type="model/obj" file="meshes/dresser_0_visual0.obj"/>
    <mesh name="clutter/dresser/0/visual1" content_type="model/obj" file="meshes/dresser_0_visual1.obj"/>
    <mesh name="obj/tv/1/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/1/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/1/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/potted_plant/3/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/3/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/potted_plant/4/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/4/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/clock/0/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/0/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/book/1/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/1/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/2/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/2/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/bottle/1/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/1/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/1/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="clutter/table_lamp/0/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/0/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/potted_plant/5/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/5/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/clock/1/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/1/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/1/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/clock/2/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/2/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/2/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/book/3/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/3/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/vase/1/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/1/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/book/4/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/4/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/4/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/5/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/5/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/6/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/6/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/7/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/7/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/clock/3/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/3/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/3/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="clutter/table_lamp/1/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/1/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/1/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/book/8/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/8/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="5.8 5.85 0.1" pos="4.8 4.85 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="4.85 4.9 0.025" pos="4.8 4.85 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="2.95 0.05 1.25" pos="2.9 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.95 0.05 1.25" pos="7.7 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="1.95 0.05 1.25" pos="7.7 2.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="1.95 0.05 1.25" pos="7.7 4.1 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.175 0.05 1.25" pos="0.125 4.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.175 0.05 1.25" pos="4.325 4.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.075 0.05 1.25" pos="4.475 4.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.075 0.05 1.25" pos="5.775 4.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="1.95 0.05 1.25" pos="7.7 6.9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="2.275 0.05 1.25" pos="2.225 7.2 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="2.275 0.05 1.25" pos="2.225 9.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.725 0.05 1.25" pos="5.125 9.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="1.95 0.05 1.25" pos="7.7 9.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 2.25 1.25" pos="0 2.2 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 1.45 1.25" pos="0 5.8 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 1.3 1.25" pos="0 8.45 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 0.758 1.25" pos="4.45 5.108 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 0.242 1.25" pos="4.45 7.008 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 0.2125 1.25" pos="4.45 7.3625 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 0.6375 1.25" pos="4.45 9.1125 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 0.4145 1.25" pos="5.8 0.3645 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="0.05 0.3855 1.25" pos="5.8 2.0645 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 0.2405 1.25" pos="5.8 2.5905 1.25" type="box" group="3"/>
    <geom name="struct/wall/col23" size="0.05 0.2095 1.25" pos="5.8 3.9405 1.25" type="box" group="3"/>
    <geom name="struct/wall/col24" size="0.05 0.2 1.25" pos="5.8 4.25 1.25" type="box" group="3"/>
    <geom name="struct/wall/col25" size="0.05 0.2795 1.25" pos="5.8 4.6295 1.25" type="box" group="3"/>
    <geom name="struct/wall/col26" size="0.05 0.5705 1.25" pos="5.8 6.3795 1.25" type="box" group="3"/>
    <geom name="struct/wall/col27" size="0.05 0.499 1.25" pos="5.8 7.349 1.25" type="box" group="3"/>
    <geom name="struct/wall/col28" size="0.05 0.501 1.25" pos="5.8 9.249 1.25" type="box" group="3"/>
    <geom name="struct/wall/col29" size="0.05 1.25 1.25" pos="9.6 1.2 1.25" type="box" group="3"/>
    <geom name="struct/wall/col30" size="0.05 0.9 1.25" pos="9.6 3.25 1.25" type="box" group="3"/>
    <geom name="struct/wall/col31" size="0.05 1.45 1.25" pos="9.6 5.5 1.25" type="box" group="3"/>
    <geom name="struct/wall/col32" size="0.05 1.45 1.25" pos="9.6 8.3 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="2.9 2.2 0.005" pos="2.9 2.2 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-2.22045e-14 -1.42109e-14 -1.02141e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.936 0.917 0.893 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="2.225 1.4 0.005" pos="2.225 5.8 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-2.04281e-14 -5.9508e-14 -1.24345e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.985 0.989 0.968 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="2.225 1.25 0.005" pos="2.225 8.45 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-1.95399e-14 -7.81597e-14 -1.17684e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.921 0.815 0.711 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="1.9 1.2 0.005" pos="7.7 1.2 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-6.92779e-14 -1.06581e-14 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.887 0.863 0.94 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="1.9 0.85 0.005" pos="7.7 3.25 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room4/floor"/>
    <geom name="struct/room4/walls" pos="-4.52971e-14 -1.86517e-14 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.688 0.725 0.739 1" material="struct/room4/walls" mesh="struct/room4/walls"/>
    <geom name="struct/room5/floor" size="1.9 1.4 0.005" pos="7.7 5.5 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room5/floor"/>
    <geom name="struct/room5/walls" pos="-6.92779e-14 -4.88498e-14 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.913 0.89 0.824 1" material="struct/room5/walls" mesh="struct/room5/walls"/>
    <geom name="struct/room6/floor" size="1.9 1.4 0.005" pos="7.7 8.3 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room6/floor"/>
    <geom name="struct/room6/walls" pos="-6.57252e-14 -6.92779e-14 -1.06581e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.835 0.879 0.921 1" material="struct/room6/walls" mesh="struct/room6/walls"/>
    <geom name="struct/room7/floor" size="0.675 2.65 0.005" pos="5.125 7.05 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room7/floor"/>
    <geom name="struct/room7/walls" pos="-1.59872e-14 -2.39808e-14 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.696 0.747 0.829 1" material="struct/room7/walls" mesh="struct/room7/walls"/>
    <geom name="struct/exterior/walls" pos="-2.57572e-14 -2.57572e-14 -7.10543e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="4.8 4.85 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.508 0.508 0.508" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="4.8 4.85 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.508 0.508 0.508" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="0.527 2.1493 0">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="4.02456e-16 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.468 0.488 0.524 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="1.51788e-17 0 -2.88658e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.515 0.536 0.564 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="0 0 -2.63678e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.798 0.694 0.543 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.457 1.0234 0.26" pos="0 0 0.26" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.175 0.8434 0.158" pos="-0.282 0 0.678" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.457 0.09 0.055" pos="0 -0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.457 0.09 0.055" pos="0 0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.7923 2.1493 0">
      <body name="clutter/coffee_table/0/root">
        <geom name="clutter/coffee_table/0/visual0" pos="0 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.608 0.438 0.286 1" mesh="clutter/coffee_table/0/visual0"/>
        <geom name="clutter/coffee_table/0/visual1" pos="0 0 -1.02696e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.861 0.876 0.896 1" mesh="clutter/coffee_table/0/visual1"/>
        <geom name="clutter/coffee_table/0/col0" size="0.3083 0.5578 0.015" pos="0 0 0.4006" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col1" size="0.2683 0.5178 0.01" pos="0 0 0.11" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col2" size="0.0225 0.0225 0.1928" pos="-0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col3" size="0.0225 0.0225 0.1928" pos="-0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col4" size="0.0225 0.0225 0.1928" pos="0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col5" size="0.0225 0.0225 0.1928" pos="0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.234 2.8711 0">
      <body name="clutter/rug/0/root">
        <geom name="clutter/rug/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.261 0.341 0.494 1" mesh="clutter/rug/0/visual0"/>
        <geom name="clutter/rug/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.584 0.527 0.433 1" mesh="clutter/rug/0/visual1"/>
      </body>
    </frame>
    <frame pos="0.3259 0.82 0">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" pos="0 0 -2.77556e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.462 0.291 0.175 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.744 0.767 0.776 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.2559 0.0125" pos="0 0 0.5208" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.02 0.2441" pos="0 0 0.2641" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.18 0.01" pos="0 0 0.01" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2638 3.4348 0">
      <body name="clutter/side_table/1/root">
        <geom name="clutter/side_table/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.653 0.479 0.303 1" mesh="clutter/side_table/1/visual0"/>
        <geom name="clutter/side_table/1/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.315 0.311 0.331 1" mesh="clutter/side_table/1/visual1"/>
        <geom name="clutter/side_table/1/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.4896 0.27 0" quat="0.707107 0 0 0.707107">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.662 0.521 0.287 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.544 0.547 0.566 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.099 0.109 0.146 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.1677 0.227 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/bookshelf/0/root">
        <geom name="clutter/bookshelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.752 0.596 0.411 1" mesh="clutter/bookshelf/0/visual0"/>
        <geom name="clutter/bookshelf/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.736 0.689 0.595 1" mesh="clutter/bookshelf/0/visual1"/>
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
    <frame pos="5.555 2.2572 0" quat="0 0 0 1">
      <body name="clutter/floor_lamp/0/root">
        <geom name="clutter/floor_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.864 0.883 0.9 1" mesh="clutter/floor_lamp/0/visual0"/>
        <geom name="clutter/floor_lamp/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.818 0.847 0.872 1" mesh="clutter/floor_lamp/0/visual1"/>
        <geom name="clutter/floor_lamp/0/col0" size="0.14 0.015" pos="0 0 0.015" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/floor_lamp/0/col1" size="0.015 0.6224" pos="0 0 0.6524" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.9938 6.0972 0">
      <body name="obj/dining_table/0/root">
        <geom name="obj/dining_table/0/visual0" pos="0 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.825 0.699 0.549 1" mesh="obj/dining_table/0/visual0"/>
        <geom name="obj/dining_table/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.3 0.299 0.325 1" mesh="obj/dining_table/0/visual1"/>
        <geom name="obj/dining_table/0/col0" size="0.4945 0.0325" pos="0 0 0.727" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col1" size="0.06 0.2722" pos="0 0 0.4222" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col2" size="0.28 0.075" pos="0 0 0.075" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.1871 6.0972 0">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.575 0.254 0.21 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.873 0.888 0.872 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/visual2" pos="-1.38778e-16 0 -6.66134e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.705 0.731 0.741 1" mesh="obj/chair/0/visual2"/>
        <geom name="obj/chair/0/col0" size="0.2449 0.055" pos="0.0243 0 0.055" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.03 0.1477" pos="0.0243 0 0.2577" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.23 0.24 0.04" pos="0.0243 0 0.4454" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.03 0.22 0.2639" pos="-0.1957 0 0.7493" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col4" size="0.125 0.03 0.115" pos="-0.0007 -0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col5" size="0.125 0.03 0.115" pos="-0.0007 0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.8005 6.0972 0" quat="0 0 0 -1">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.604 0.525 0.44 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.233 0.231 0.253 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/visual2" pos="-1.38778e-16 0 -6.66134e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.704 0.55 0.308 1" mesh="obj/chair/1/visual2"/>
        <geom name="obj/chair/1/col0" size="0.2449 0.055" pos="0.0243 0 0.055" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.03 0.1477" pos="0.0243 0 0.2577" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.23 0.24 0.04" pos="0.0243 0 0.4454" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.03 0.22 0.2639" pos="-0.1957 0 0.7493" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col4" size="0.125 0.03 0.115" pos="-0.0007 -0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col5" size="0.125 0.03 0.115" pos="-0.0007 0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.9938 5.2905 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/2/root">
        <geom name="obj/chair/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.698 0.644 0.548 1" mesh="obj/chair/2/visual0"/>
        <geom name="obj/chair/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.209 0.227 1" mesh="obj/chair/2/visual1"/>
        <geom name="obj/chair/2/visual2" pos="-1.38778e-16 0 -6.66134e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.31 0.305 0.326 1" mesh="obj/chair/2/visual2"/>
        <geom name="obj/chair/2/col0" size="0.2449 0.055" pos="0.0243 0 0.055" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col1" size="0.03 0.1477" pos="0.0243 0 0.2577" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col2" size="0.23 0.24 0.04" pos="0.0243 0 0.4454" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col3" size="0.03 0.22 0.2639" pos="-0.1957 0 0.7493" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col4" size="0.125 0.03 0.115" pos="-0.0007 -0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col5" size="0.125 0.03 0.115" pos="-0.0007 0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2538 6.9462 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.592 0.248 0.201 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.225 0.458 0.184 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2238 5.9293 0">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.211 0.371 0.625 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.17 0.353 0.156 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.7156 9.2985 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.9 0.863 0.832 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.06 0.059 0.07 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.6871 9.32 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.567 0.646 0.537 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.407 0.394 0.372 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.834 0.843 0.86 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.5819 9.309 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/oven/0/root">
        <geom name="obj/oven/0/visual0" pos="-3.98986e-17 8.47033e-21 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.909 0.888 0.821 1" mesh="obj/oven/0/visual0"/>
        <geom name="obj/oven/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.554 0.566 0.58 1" mesh="obj/oven/0/visual1"/>
        <geom name="obj/oven/0/col0" size="0.31 0.2962 0.4583" pos="-0.011 0 0.4583" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.2862 9.32 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.595 0.618 0.631 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.574 0.557 0.546 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.077 0.078 0.086 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.2214 1.6218 0" quat="0 0 0 1">
      <body name="clutter/desk/0/root">
        <geom name="clutter/desk/0/visual0" pos="1.249e-16 5.0307e-17 -1.66533e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.337 0.227 0.142 1" mesh="clutter/desk/0/visual0"/>
        <geom name="clutter/desk/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.297 0.325 0.355 1" mesh="clutter/desk/0/visual1"/>
        <geom name="clutter/desk/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.713 0.744 0.754 1" mesh="clutter/desk/0/visual2"/>
        <geom name="clutter/desk/0/col0" size="0.3086 0.6539 0.015" pos="0 0 0.7495" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/desk/0/col1" size="0.2986 0.21 0.3673" pos="-0.01 0.4439 0.3673" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/desk/0/col2" size="0.2836 0.015 0.3673" pos="-0.005 -0.6389 0.3673" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/desk/0/col3" size="0.01 0.6539 0.1923" pos="-0.2786 0 0.5423" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.7506 1.6218 0">
      <body name="obj/chair/3/root">
        <geom name="obj/chair/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.46 0.475 0.514 1" mesh="obj/chair/3/visual0"/>
        <geom name="obj/chair/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.221 0.224 0.244 1" mesh="obj/chair/3/visual1"/>
        <geom name="obj/chair/3/visual2" pos="-1.38778e-16 0 -6.66134e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.295 0.298 0.322 1" mesh="obj/chair/3/visual2"/>
        <geom name="obj/chair/3/col0" size="0.2449 0.055" pos="0.0243 0 0.055" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col1" size="0.03 0.1477" pos="0.0243 0 0.2577" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col2" size="0.23 0.24 0.04" pos="0.0243 0 0.4454" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col3" size="0.03 0.22 0.2639" pos="-0.1957 0 0.7493" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col4" size="0.125 0.03 0.115" pos="-0.0007 -0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col5" size="0.125 0.03 0.115" pos="-0.0007 0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.9581 0.227 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/bookshelf/1/root">
        <geom name="clutter/bookshelf/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.448 0.272 0.167 1" mesh="clutter/bookshelf/1/visual0"/>
        <geom name="clutter/bookshelf/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.896 0.897 0.871 1" mesh="clutter/bookshelf/1/visual1"/>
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
    <frame pos="6.5822 0.2238 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/shelf/0/root">
        <geom name="clutter/shelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.866 0.861 0.797 1" mesh="clutter/shelf/0/visual0"/>
        <geom name="clutter/shelf/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.737 0.587 0.412 1" mesh="clutter/shelf/0/visual1"/>
        <geom name="clutter/shelf/0/col0" size="0.1538 0.0125 0.6658" pos="0 -0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col1" size="0.1538 0.0125 0.6658" pos="0 0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col2" size="0.1538 0.4876 0.05" pos="0 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col3" size="0.1538 0.4626 0.0125" pos="0 0 0.4897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col4" size="0.1538 0.4626 0.0125" pos="0 0 0.8918" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col5" size="0.1538 0.4626 0.0125" pos="0 0 1.319" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.3162 2.1762 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.583 0.242 0.191 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.427 0.3 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.6403 3.7262 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.933 0.926 0.911 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.935 0.928 0.858 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.675 0.537 0.297 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.22 3.2525 0" quat="0 0 0 1">
      <body name="obj/sink/1/root">
        <geom name="obj/sink/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.757 0.7 0.612 1" mesh="obj/sink/1/visual0"/>
        <geom name="obj/sink/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.578 0.578 0.553 1" mesh="obj/sink/1/visual1"/>
        <geom name="obj/sink/1/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.279 0.288 0.299 1" mesh="obj/sink/1/visual2"/>
        <geom name="obj/sink/1/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/1/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.7 5.818 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.729 0.579 0.411 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.852 0.804 0.731 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.585 0.489 0.245 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.7679 6.6362 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/2/root">
        <geom name="clutter/side_table/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.313 0.206 0.133 1" mesh="clutter/side_table/2/visual0"/>
        <geom name="clutter/side_table/2/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.844 0.87 0.884 1" mesh="clutter/side_table/2/visual1"/>
        <geom name="clutter/side_table/2/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.7 5.818 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/rug/1/root">
        <geom name="clutter/rug/1/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.562 0.25 0.207 1" mesh="clutter/rug/1/visual0"/>
        <geom name="clutter/rug/1/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.258 0.332 0.489 1" mesh="clutter/rug/1/visual1"/>
      </body>
    </frame>
    <frame pos="7.2067 8.6497 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.448 0.282 0.168 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.969 0.966 0.942 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.674 0.607 0.528 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.2067 8.6497 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/rug/2/root">
        <geom name="clutter/rug/2/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.651 0.608 0.517 1" mesh="clutter/rug/2/visual0"/>
        <geom name="clutter/rug/2/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.705 0.645 0.555 1" mesh="clutter/rug/2/visual1"/>
      </body>
    </frame>
    <frame pos="9.3038 8.0908 0" quat="0 0 0 1">
      <body name="clutter/dresser/0/root">
        <geom name="clutter/dresser/0/visual0" pos="-2.77556e-17 -1.15805e-23 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.53 0.352 0.209 1" mesh="clutter/dresser/0/visual0"/>
        <geom name="clutter/dresser/0/visual1" pos="-5.82867e-16 0 -1.27676e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.704 0.562 0.302 1" mesh="clutter/dresser/0/visual1"/>
        <geom name="clutter/dresser/0/col0" size="0.2137 0.5157 0.4409" pos="-0.0125 0 0.4409" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.7426 9.43 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/tv/1/root">
        <geom name="obj/tv/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.739 0.752 0.765 1" mesh="obj/tv/1/visual0"/>
        <geom name="obj/tv/1/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.562 0.572 0.584 1" mesh="obj/tv/1/visual1"/>
        <geom name="obj/tv/1/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.066 0.077 0.097 1" mesh="obj/tv/1/visual2"/>
        <geom name="obj/tv/1/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/1/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/1/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.7888 9.3723 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/potted_plant/3/root">
        <geom name="obj/potted_plant/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.629 0.264 0.212 1" mesh="obj/potted_plant/3/visual0"/>
        <geom name="obj/potted_plant/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.305 0.517 0.224 1" mesh="obj/potted_plant/3/visual1"/>
        <geom name="obj/potted_plant/3/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/3/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.3763 0.2387 0.5194" quat="0.707105 0 0 0.707108">
      <body name="obj/potted_plant/4/root">
        <geom name="obj/potted_plant/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.289 0.424 0.366 1" mesh="obj/potted_plant/4/visual0"/>
        <geom name="obj/potted_plant/4/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.316 0.536 0.233 1" mesh="obj/potted_plant/4/visual1"/>
        <geom name="obj/potted_plant/4/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/4/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.4215 0.2185 0.07" quat="0.707105 0 0 0.707108">
      <body name="obj/clock/0/root">
        <geom name="obj/clock/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.478 0.292 0.177 1" mesh="obj/clock/0/visual0"/>
        <geom name="obj/clock/0/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.927 0.936 0.88 1" mesh="obj/clock/0/visual1"/>
        <geom name="obj/clock/0/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.684 0.694 0.72 1" mesh="obj/clock/0/visual2"/>
        <geom name="obj/clock/0/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.1394 0.2633 0.07" quat="0.707105 0 0 0.707108">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.692 0.374 0.238 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.35 0.199 0.099 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.0705 0.2297 1.8874" quat="0.0311913 0 0 -0.999513">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.077 0.067 0.067 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.942 0.928 0.834 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.9914 0.2604 0.5194" quat="0.707105 0 0 0.707108">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.204 0.357 0.608 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.9719 5.81 0.7595" quat="0.140678 0 0 0.990055">
      <body name="obj/book/1/root">
        <geom name="obj/book/1/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.157 0.374 0.21 1" mesh="obj/book/1/visual0"/>
        <geom name="obj/book/1/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.902 0.857 0.776 1" mesh="obj/book/1/visual1"/>
        <geom name="obj/book/1/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.3034 6.0756 0.7595" quat="0.933927 0 0 -0.357463">
      <body name="obj/book/2/root">
        <geom name="obj/book/2/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.708 0.561 0.417 1" mesh="obj/book/2/visual0"/>
        <geom name="obj/book/2/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.939 0.934 0.822 1" mesh="obj/book/2/visual1"/>
        <geom name="obj/book/2/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.1921 9.2515 0.8879" quat="0.98815 0 0 0.153491">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.743 0.803 0.806 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.952 0.95 0.92 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.801 0.804 0.828 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.9522 9.1117 0.8879" quat="0.854115 0 0 0.520085">
      <body name="obj/bottle/1/root">
        <geom name="obj/bottle/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.374 0.207 0.076 1" mesh="obj/bottle/1/visual0"/>
        <geom name="obj/bottle/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.971 0.932 0.855 1" mesh="obj/bottle/1/visual1"/>
        <geom name="obj/bottle/1/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.079 0.09 1" mesh="obj/bottle/1/visual2"/>
        <geom name="obj/bottle/1/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.2014 1.679 0.7645" quat="0.886718 0 0 0.462311">
      <body name="clutter/table_lamp/0/root">
        <geom name="clutter/table_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.603 0.253 0.201 1" mesh="clutter/table_lamp/0/visual0"/>
        <geom name="clutter/table_lamp/0/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.942 0.941 0.92 1" mesh="clutter/table_lamp/0/visual1"/>
        <geom name="clutter/table_lamp/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.724 0.739 0.766 1" mesh="clutter/table_lamp/0/visual2"/>
        <geom name="clutter/table_lamp/0/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/0/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.1461 0.2373 0.5194" quat="0.707105 0 0 0.707108">
      <body name="obj/potted_plant/5/root">
        <geom name="obj/potted_plant/5/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.806 0.784 0.712 1" mesh="obj/potted_plant/5/visual0"/>
        <geom name="obj/potted_plant/5/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.161 0.341 0.153 1" mesh="obj/potted_plant/5/visual1"/>
        <geom name="obj/potted_plant/5/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/5/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.8975 0.2539 0.5194" quat="0.707105 0 0 0.707108">
      <body name="obj/clock/1/root">
        <geom name="obj/clock/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.428 0.261 0.161 1" mesh="obj/clock/1/visual0"/>
        <geom name="obj/clock/1/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.956 0.932 0.853 1" mesh="obj/clock/1/visual1"/>
        <geom name="obj/clock/1/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.676 0.527 0.287 1" mesh="obj/clock/1/visual2"/>
        <geom name="obj/clock/1/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.8416 0.1501 1.4181" quat="0.707105 0 0 -0.707108">
      <body name="obj/clock/2/root">
        <geom name="obj/clock/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.754 0.605 0.414 1" mesh="obj/clock/2/visual0"/>
        <geom name="obj/clock/2/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.891 0.852 0.765 1" mesh="obj/clock/2/visual1"/>
        <geom name="obj/clock/2/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.807 0.807 0.845 1" mesh="obj/clock/2/visual2"/>
        <geom name="obj/clock/2/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.8307 0.2495 0.07" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/3/root">
        <geom name="obj/book/3/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.149 0.349 0.2 1" mesh="obj/book/3/visual0"/>
        <geom name="obj/book/3/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.954 0.961 0.911 1" mesh="obj/book/3/visual1"/>
        <geom name="obj/book/3/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.8937 0.1841 0.9687" quat="0.707105 0 0 0.707108">
      <body name="obj/vase/1/root">
        <geom name="obj/vase/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.307 0.463 0.39 1" mesh="obj/vase/1/visual0"/>
        <geom name="obj/vase/1/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.191 0.383 0.264 1" mesh="obj/vase/1/visual1"/>
        <geom name="obj/vase/1/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.6387 0.2182 0.9687" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/4/root">
        <geom name="obj/book/4/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.682 0.549 0.397 1" mesh="obj/book/4/visual0"/>
        <geom name="obj/book/4/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.407 0.122 0.102 1" mesh="obj/book/4/visual1"/>
        <geom name="obj/book/4/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.921 0.913 0.875 1" mesh="obj/book/4/visual2"/>
        <geom name="obj/book/4/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.9698 0.2266 1.8874" quat="0.586634 0 0 0.809852">
      <body name="obj/book/5/root">
        <geom name="obj/book/5/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.07 0.071 1" mesh="obj/book/5/visual0"/>
        <geom name="obj/book/5/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.921 0.903 0.874 1" mesh="obj/book/5/visual1"/>
        <geom name="obj/book/5/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.1664 0.1928 0.07" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/6/root">
        <geom name="obj/book/6/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.545 0.325 0.178 1" mesh="obj/book/6/visual0"/>
        <geom name="obj/book/6/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.913 0.867 0.772 1" mesh="obj/book/6/visual1"/>
        <geom name="obj/book/6/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.3984 0.2226 0.9043" quat="0.707105 0 0 0.707108">
      <body name="obj/book/7/root">
        <geom name="obj/book/7/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.586 0.098 0.099 1" mesh="obj/book/7/visual0"/>
        <geom name="obj/book/7/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.993 0.968 0.868 1" mesh="obj/book/7/visual1"/>
        <geom name="obj/book/7/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.3339 0.2472 0.5022" quat="0.707105 0 0 0.707108">
      <body name="obj/clock/3/root">
        <geom name="obj/clock/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.774 0.679 0.523 1" mesh="obj/clock/3/visual0"/>
        <geom name="obj/clock/3/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.915 0.865 0.788 1" mesh="obj/clock/3/visual1"/>
        <geom name="obj/clock/3/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.868 0.873 0.883 1" mesh="obj/clock/3/visual2"/>
        <geom name="obj/clock/3/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.7594 6.6357 0.5462" quat="0.783014 0 0 -0.622004">
      <body name="clutter/table_lamp/1/root">
        <geom name="clutter/table_lamp/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.733 0.401 0.253 1" mesh="clutter/table_lamp/1/visual0"/>
        <geom name="clutter/table_lamp/1/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.851 0.83 0.742 1" mesh="clutter/table_lamp/1/visual1"/>
        <geom name="clutter/table_lamp/1/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.694 0.704 0.721 1" mesh="clutter/table_lamp/1/visual2"/>
        <geom name="clutter/table_lamp/1/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/1/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.8288 6.6481 0.1" quat="0.707105 0 0 0.707108">
      <body name="obj/book/8/root">
        <geom name="obj/book/8/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.152 0.357 0.201 1" mesh="obj/book/8/visual0"/>
        <geom name="obj/book/8/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.902 0.877 0.774 1" mesh="obj/book/8/visual1"/>
        <geom name="obj/book/8/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
