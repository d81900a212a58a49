<mujoco model="Norbury">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.386 0.386 0.386" diffuse="0.376 0.376 0.376" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="clutter/coffee_table/0/main"/>
    <default class="clutter/rug/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/oven/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/dining_table/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="obj/chair/2/main"/>
    <default class="obj/chair/3/main"/>
    <default class="obj/chair/4/main"/>
    <default class="clutter/cabinet/0/main"/>
    <default class="clutter/floor_lamp/0/main"/>
    <default class="clutter/washing_machine/0/main"/>
    <default class="clutter/shelf/0/main"/>
    <default class="obj/sink/1/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/2/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/1/main"/>
    <default class="clutter/bookshelf/0/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="clutter/shelf/1/main"/>
    <default class="obj/potted_plant/3/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/vase/1/main"/>
    <default class="clutter/table_lamp/0/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/book/1/main"/>
    <default class="obj/book/2/main"/>
    <default class="obj/book/3/main"/>
    <default class="obj/book/4/main"/>
    <default class="obj/book/5/main"/>
    <default class="obj/vase/2/main"/>
    <default class="obj/cup/1/main"/>
    <default class="obj/book/6/main"/>
    <default class="obj/potted_plant/4/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="obj/cup/2/main"/>
    <default class="obj/book/7/main"/>
    <default class="obj/book/8/main"/>
    <default class="obj/cup/3/main"/>
    <default class="obj/bottle/1/main"/>
    <default class="obj/cup/4/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="carpet_0" file="carpet_0.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_0" file="tiles_0.png"/>
    <texture type="2d" colorspace="linear" name="wood_1" file="wood_1.png"/>
    <texture type="2d" colorspace="linear" name="tiles_1" file="tiles_1.png"/>
    <texture type="2d" colorspace="linear" name="wood_0" file="wood_0.png"/>
    <material name="struct/room0/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.512 0.579 0.473 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.79 0.824 0.846 1"/>
    <material name="struct/room1/floor" texture="tiles_0" texrepeat="0.833333 0.833333" texuniform="true" specular="0.1" shininess="0.2" rgba="0.725 0.7 0.756 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.949 0.938 0.888 1"/>
    <material name="struct/room2/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.755 0.506 0.348 1"/>
    <material name="struct/room2/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.702 0.75 0.855 1"/>
    <material name="struct/room3/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.978 0.961 0.894 1"/>
    <material name="struct/room3/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.987 0.965 0.95 1"/>
    <material name="struct/room4/floor" texture="tiles_0" texrepeat="0.833333 0.833333" texuniform="true" specular="0.1" shininess="0.2" rgba="0.684 0.735 0.713 1"/>
    <material name="struct/room4/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.892 0.867 0.914 1"/>
    <material name="struct/room5/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.521 0.577 0.49 1"/>
    <material name="struct/room5/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.89 0.826 0.826 1"/>
    <material name="struct/room6/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.506 0.371 0.264 1"/>
    <material name="struct/room6/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.811 0.88 0.915 1"/>
    <mesh name="struct/room0/walls" vertex="3.75 0 0 3.75 0 2.5 3.75 0.05 0 3.75 0.05 2.5 9.25 0 0 9.25 0 2.5 9.25 0.05 0 9.25 0.05 2.5 3.75 4.4 0 3.75 4.4 2.5 3.75 4.45 0 3.75 4.45 2.5 3.9 4.4 0 3.9 4.4 2.5 3.9 4.45 0 3.9 4.45 2.5 5.15 4.4 0 5.15 4.4 2.5 5.15 4.45 0 5.15 4.45 2.5 5.3 4.4 0 5.3 4.4 2.5 5.3 4.45 0 5.3 4.45 2.5 5.2 4.4 0 5.2 4.4 2.5 5.2 4.45 0 5.2 4.45 2.5 5.55 4.4 0 5.55 4.4 2.5 5.55 4.45 0 5.55 4.45 2.5 8.9 4.4 0 8.9 4.4 2.5 8.9 4.45 0 8.9 4.45 2.5 9.25 4.4 0 9.25 4.4 2.5 9.25 4.45 0 9.25 4.45 2.5 3.8 -0.05 0 3.8 -0.05 2.5 3.8 0.438 0 3.8 0.438 2.5 3.85 -0.05 0 3.85 -0.05 2.5 3.85 0.438 0 3.85 0.438 2.5 3.8 1.338 0 3.8 1.338 2.5 3.8 1.75 0 3.8 1.75 2.5 3.85 1.338 0 3.85 1.338 2.5 3.85 1.75 0 3.85 1.75 2.5 3.8 0.388 2.1 3.8 0.388 2.5 3.8 1.388 2.1 3.8 1.388 2.5 3.85 0.388 2.1 3.85 0.388 2.5 3.85 1.388 2.1 3.85 1.388 2.5 3.8 1.65 0 3.8 1.65 2.5 3.8 2.063 0 3.8 2.063 2.5 3.85 1.65 0 3.85 1.65 2.5 3.85 2.063 0 3.85 2.063 2.5 3.8 2.963 0 3.8 2.963 2.5 3.8 3.45 0 3.8 3.45 2.5 3.85 2.963 0 3.85 2.963 2.5 3.85 3.45 0 3.85 3.45 2.5 3.8 2.013 2.1 3.8 2.013 2.5 3.8 3.013 2.1 3.8 3.013 2.5 3.85 2.013 2.1 3.85 2.013 2.5 3.85 3.013 2.1 3.85 3.013 2.5 3.8 3.35 0 3.8 3.35 2.5 3.8 4.5 0 3.8 4.5 2.5 3.85 3.35 0 3.85 3.35 2.5 3.85 4.5 0 3.85 4.5 2.5 9.15 -0.05 0 9.15 -0.05 2.5 9.15 4.5 0 9.15 4.5 2.5 9.2 -0.05 0 9.2 -0.05 2.5 9.2 4.5 0 9.2 4.5 2.5" texcoord="1.875 0 1.875 1.25 1.9 0 1.9 1.25 4.625 0 4.625 1.25 4.65 0 4.65 1.25 4.075 0 4.075 1.25 4.1 0 4.1 1.25 4.15 0 4.15 1.25 4.175 0 4.175 1.25 4.775 0 4.775 1.25 4.8 0 4.8 1.25 4.85 0 4.85 1.25 4.875 0 4.875 1.25 4.8 0 4.8 1.25 4.825 0 4.825 1.25 4.975 0 4.975 1.25 5 0 5 1.25 6.65 0 6.65 1.25 6.675 0 6.675 1.25 6.825 0 6.825 1.25 6.85 0 6.85 1.25 1.875 0 1.875 1.25 2.119 0 2.119 1.25 1.9 0 1.9 1.25 2.144 0 2.144 1.25 2.569 0 2.569 1.25 2.775 0 2.775 1.25 2.594 0 2.594 1.25 2.8 0 2.8 1.25 2.094 1.05 2.094 1.25 2.594 1.05 2.594 1.25 2.119 1.05 2.119 1.25 2.619 1.05 2.619 1.25 2.725 0 2.725 1.25 2.9315 0 2.9315 1.25 2.75 0 2.75 1.25 2.9565 0 2.9565 1.25 3.3815 0 3.3815 1.25 3.625 0 3.625 1.25 3.4065 0 3.4065 1.25 3.65 0 3.65 1.25 2.9065 1.05 2.9065 1.25 3.4065 1.05 3.4065 1.25 2.9315 1.05 2.9315 1.25 3.4315 1.05 3.4315 1.25 3.575 0 3.575 1.25 4.15 0 4.15 1.25 3.6 0 3.6 1.25 4.175 0 4.175 1.25 4.55 0 4.55 1.25 6.825 0 6.825 1.25 4.575 0 4.575 1.25 6.85 0 6.85 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102"/>
    <mesh name="struct/room1/walls" vertex="5.2 4.45 0 5.2 4.45 2.5 5.2 4.5 0 5.2 4.5 2.5 5.55 4.45 0 5.55 4.45 2.5 5.55 4.5 0 5.55 4.5 2.5 8.9 4.45 0 8.9 4.45 2.5 8.9 4.5 0 8.9 4.5 2.5 9.25 4.45 0 9.25 4.45 2.5 9.25 4.5 0 9.25 4.5 2.5 5.2 7.3 0 5.2 7.3 2.5 5.2 7.35 0 5.2 7.35 2.5 9.25 7.3 0 9.25 7.3 2.5 9.25 7.35 0 9.25 7.35 2.5 5.25 4.4 0 5.25 4.4 2.5 5.25 7.4 0 5.25 7.4 2.5 5.3 4.4 0 5.3 4.4 2.5 5.3 7.4 0 5.3 7.4 2.5 9.15 4.4 0 9.15 4.4 2.5 9.15 7.4 0 9.15 7.4 2.5 9.2 4.4 0 9.2 4.4 2.5 9.2 7.4 0 9.2 7.4 2.5" texcoord="4.825 0 4.825 1.25 4.85 0 4.85 1.25 5 0 5 1.25 5.025 0 5.025 1.25 6.675 0 6.675 1.25 6.7 0 6.7 1.25 6.85 0 6.85 1.25 6.875 0 6.875 1.25 6.25 0 6.25 1.25 6.275 0 6.275 1.25 8.275 0 8.275 1.25 8.3 0 8.3 1.25 4.825 0 4.825 1.25 6.325 0 6.325 1.25 4.85 0 4.85 1.25 6.35 0 6.35 1.25 6.775 0 6.775 1.25 8.275 0 8.275 1.25 6.8 0 6.8 1.25 8.3 0 8.3 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38"/>
    <mesh name="struct/room2/walls" vertex="5.2 9.7 0 5.2 9.7 2.5 5.2 9.75 0 5.2 9.75 2.5 9.25 9.7 0 9.25 9.7 2.5 9.25 9.75 0 9.25 9.75 2.5 5.2 12.5 0 5.2 12.5 2.5 5.2 12.55 0 5.2 12.55 2.5 9.25 12.5 0 9.25 12.5 2.5 9.25 12.55 0 9.25 12.55 2.5 5.25 9.65 0 5.25 9.65 2.5 5.25 10.684 0 5.25 10.684 2.5 5.3 9.65 0 5.3 9.65 2.5 5.3 10.684 0 5.3 10.684 2.5 5.25 11.584 0 5.25 11.584 2.5 5.25 12.6 0 5.25 12.6 2.5 5.3 11.584 0 5.3 11.584 2.5 5.3 12.6 0 5.3 12.6 2.5 5.25 10.634 2.1 5.25 10.634 2.5 5.25 11.634 2.1 5.25 11.634 2.5 5.3 10.634 2.1 5.3 10.634 2.5 5.3 11.634 2.1 5.3 11.634 2.5 9.15 9.65 0 9.15 9.65 2.5 9.15 12.6 0 9.15 12.6 2.5 9.2 9.65 0 9.2 9.65 2.5 9.2 12.6 0 9.2 12.6 2.5" texcoord="7.45 0 7.45 1.25 7.475 0 7.475 1.25 9.475 0 9.475 1.25 9.5 0 9.5 1.25 8.85 0 8.85 1.25 8.875 0 8.875 1.25 10.875 0 10.875 1.25 10.9 0 10.9 1.25 7.45 0 7.45 1.25 7.967 0 7.967 1.25 7.475 0 7.475 1.25 7.992 0 7.992 1.25 8.417 0 8.417 1.25 8.925 0 8.925 1.25 8.442 0 8.442 1.25 8.95 0 8.95 1.25 7.942 1.05 7.942 1.25 8.442 1.05 8.442 1.25 7.967 1.05 7.967 1.25 8.467 1.05 8.467 1.25 9.4 0 9.4 1.25 10.875 0 10.875 1.25 9.425 0 9.425 1.25 10.9 0 10.9 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 3.85 0 0 3.85 0 2.5 3.85 0.05 0 3.85 0.05 2.5 -0.05 1.65 0 -0.05 1.65 2.5 -0.05 1.7 0 -0.05 1.7 2.5 3.85 1.65 0 3.85 1.65 2.5 3.85 1.7 0 3.85 1.7 2.5 0 -0.05 0 0 -0.05 2.5 0 1.75 0 0 1.75 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 1.75 0 0.05 1.75 2.5 3.75 -0.05 0 3.75 -0.05 2.5 3.75 0.438 0 3.75 0.438 2.5 3.8 -0.05 0 3.8 -0.05 2.5 3.8 0.438 0 3.8 0.438 2.5 3.75 1.338 0 3.75 1.338 2.5 3.75 1.75 0 3.75 1.75 2.5 3.8 1.338 0 3.8 1.338 2.5 3.8 1.75 0 3.8 1.75 2.5 3.75 0.388 2.1 3.75 0.388 2.5 3.75 1.388 2.1 3.75 1.388 2.5 3.8 0.388 2.1 3.8 0.388 2.5 3.8 1.388 2.1 3.8 1.388 2.5" texcoord="-0.025 0 -0.025 1.25 0 0 0 1.25 1.925 0 1.925 1.25 1.95 0 1.95 1.25 0.8 0 0.8 1.25 0.825 0 0.825 1.25 2.75 0 2.75 1.25 2.775 0 2.775 1.25 -0.025 0 -0.025 1.25 0.875 0 0.875 1.25 0 0 0 1.25 0.9 0 0.9 1.25 1.85 0 1.85 1.25 2.094 0 2.094 1.25 1.875 0 1.875 1.25 2.119 0 2.119 1.25 2.544 0 2.544 1.25 2.75 0 2.75 1.25 2.569 0 2.569 1.25 2.775 0 2.775 1.25 2.069 1.05 2.069 1.25 2.569 1.05 2.569 1.25 2.094 1.05 2.094 1.25 2.594 1.05 2.594 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room4/walls" vertex="-0.05 1.7 0 -0.05 1.7 2.5 -0.05 1.75 0 -0.05 1.75 2.5 3.85 1.7 0 3.85 1.7 2.5 3.85 1.75 0 3.85 1.75 2.5 -0.05 3.35 0 -0.05 3.35 2.5 -0.05 3.4 0 -0.05 3.4 2.5 3.85 3.35 0 3.85 3.35 2.5 3.85 3.4 0 3.85 3.4 2.5 0 1.65 0 0 1.65 2.5 0 3.45 0 0 3.45 2.5 0.05 1.65 0 0.05 1.65 2.5 0.05 3.45 0 0.05 3.45 2.5 3.75 1.65 0 3.75 1.65 2.5 3.75 2.063 0 3.75 2.063 2.5 3.8 1.65 0 3.8 1.65 2.5 3.8 2.063 0 3.8 2.063 2.5 3.75 2.963 0 3.75 2.963 2.5 3.75 3.45 0 3.75 3.45 2.5 3.8 2.963 0 3.8 2.963 2.5 3.8 3.45 0 3.8 3.45 2.5 3.75 2.013 2.1 3.75 2.013 2.5 3.75 3.013 2.1 3.75 3.013 2.5 3.8 2.013 2.1 3.8 2.013 2.5 3.8 3.013 2.1 3.8 3.013 2.5" texcoord="0.825 0 0.825 1.25 0.85 0 0.85 1.25 2.775 0 2.775 1.25 2.8 0 2.8 1.25 1.65 0 1.65 1.25 1.675 0 1.675 1.25 3.6 0 3.6 1.25 3.625 0 3.625 1.25 0.825 0 0.825 1.25 1.725 0 1.725 1.25 0.85 0 0.85 1.25 1.75 0 1.75 1.25 2.7 0 2.7 1.25 2.9065 0 2.9065 1.25 2.725 0 2.725 1.25 2.9315 0 2.9315 1.25 3.3565 0 3.3565 1.25 3.6 0 3.6 1.25 3.3815 0 3.3815 1.25 3.625 0 3.625 1.25 2.8815 1.05 2.8815 1.25 3.3815 1.05 3.3815 1.25 2.9065 1.05 2.9065 1.25 3.4065 1.05 3.4065 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room5/walls" vertex="-0.05 3.4 0 -0.05 3.4 2.5 -0.05 3.45 0 -0.05 3.45 2.5 3.85 3.4 0 3.85 3.4 2.5 3.85 3.45 0 3.85 3.45 2.5 -0.05 6.65 0 -0.05 6.65 2.5 -0.05 6.7 0 -0.05 6.7 2.5 3.85 6.65 0 3.85 6.65 2.5 3.85 6.7 0 3.85 6.7 2.5 0 3.35 0 0 3.35 2.5 0 6.75 0 0 6.75 2.5 0.05 3.35 0 0.05 3.35 2.5 0.05 6.75 0 0.05 6.75 2.5 3.75 3.35 0 3.75 3.35 2.5 3.75 4.5 0 3.75 4.5 2.5 3.8 3.35 0 3.8 3.35 2.5 3.8 4.5 0 3.8 4.5 2.5 3.75 4.4 0 3.75 4.4 2.5 3.75 5.285 0 3.75 5.285 2.5 3.8 4.4 0 3.8 4.4 2.5 3.8 5.285 0 3.8 5.285 2.5 3.75 6.185 0 3.75 6.185 2.5 3.75 6.75 0 3.75 6.75 2.5 3.8 6.185 0 3.8 6.185 2.5 3.8 6.75 0 3.8 6.75 2.5 3.75 5.235 2.1 3.75 5.235 2.5 3.75 6.235 2.1 3.75 6.235 2.5 3.8 5.235 2.1 3.8 5.235 2.5 3.8 6.235 2.1 3.8 6.235 2.5" texcoord="1.675 0 1.675 1.25 1.7 0 1.7 1.25 3.625 0 3.625 1.25 3.65 0 3.65 1.25 3.3 0 3.3 1.25 3.325 0 3.325 1.25 5.25 0 5.25 1.25 5.275 0 5.275 1.25 1.675 0 1.675 1.25 3.375 0 3.375 1.25 1.7 0 1.7 1.25 3.4 0 3.4 1.25 3.55 0 3.55 1.25 4.125 0 4.125 1.25 3.575 0 3.575 1.25 4.15 0 4.15 1.25 4.075 0 4.075 1.25 4.5175 0 4.5175 1.25 4.1 0 4.1 1.25 4.5425 0 4.5425 1.25 4.9675 0 4.9675 1.25 5.25 0 5.25 1.25 4.9925 0 4.9925 1.25 5.275 0 5.275 1.25 4.4925 1.05 4.4925 1.25 4.9925 1.05 4.9925 1.25 4.5175 1.05 4.5175 1.25 5.0175 1.05 5.0175 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room6/walls" vertex="3.75 4.45 0 3.75 4.45 2.5 3.75 4.5 0 3.75 4.5 2.5 3.9 4.45 0 3.9 4.45 2.5 3.9 4.5 0 3.9 4.5 2.5 5.15 4.45 0 5.15 4.45 2.5 5.15 4.5 0 5.15 4.5 2.5 5.3 4.45 0 5.3 4.45 2.5 5.3 4.5 0 5.3 4.5 2.5 3.75 12.5 0 3.75 12.5 2.5 3.75 12.55 0 3.75 12.55 2.5 5.3 12.5 0 5.3 12.5 2.5 5.3 12.55 0 5.3 12.55 2.5 3.8 4.4 0 3.8 4.4 2.5 3.8 5.285 0 3.8 5.285 2.5 3.85 4.4 0 3.85 4.4 2.5 3.85 5.285 0 3.85 5.285 2.5 3.8 6.185 0 3.8 6.185 2.5 3.8 6.75 0 3.8 6.75 2.5 3.85 6.185 0 3.85 6.185 2.5 3.85 6.75 0 3.85 6.75 2.5 3.8 5.235 2.1 3.8 5.235 2.5 3.8 6.235 2.1 3.8 6.235 2.5 3.85 5.235 2.1 3.85 5.235 2.5 3.85 6.235 2.1 3.85 6.235 2.5 3.8 6.65 0 3.8 6.65 2.5 3.8 12.6 0 3.8 12.6 2.5 3.85 6.65 0 3.85 6.65 2.5 3.85 12.6 0 3.85 12.6 2.5 5.2 4.4 0 5.2 4.4 2.5 5.2 7.4 0 5.2 7.4 2.5 5.25 4.4 0 5.25 4.4 2.5 5.25 7.4 0 5.25 7.4 2.5 5.2 7.3 0 5.2 7.3 2.5 5.2 9.75 0 5.2 9.75 2.5 5.25 7.3 0 5.25 7.3 2.5 5.25 9.75 0 5.25 9.75 2.5 5.2 9.65 0 5.2 9.65 2.5 5.2 10.684 0 5.2 10.684 2.5 5.25 9.65 0 5.25 9.65 2.5 5.25 10.684 0 5.25 10.684 2.5 5.2 11.584 0 5.2 11.584 2.5 5.2 12.6 0 5.2 12.6 2.5 5.25 11.584 0 5.25 11.584 2.5 5.25 12.6 0 5.25 12.6 2.5 5.2 10.634 2.1 5.2 10.634 2.5 5.2 11.634 2.1 5.2 11.634 2.5 5.25 10.634 2.1 5.25 10.634 2.5 5.25 11.634 2.1 5.25 11.634 2.5" texcoord="4.1 0 4.1 1.25 4.125 0 4.125 1.25 4.175 0 4.175 1.25 4.2 0 4.2 1.25 4.8 0 4.8 1.25 4.825 0 4.825 1.25 4.875 0 4.875 1.25 4.9 0 4.9 1.25 8.125 0 8.125 1.25 8.15 0 8.15 1.25 8.9 0 8.9 1.25 8.925 0 8.925 1.25 4.1 0 4.1 1.25 4.5425 0 4.5425 1.25 4.125 0 4.125 1.25 4.5675 0 4.5675 1.25 4.9925 0 4.9925 1.25 5.275 0 5.275 1.25 5.0175 0 5.0175 1.25 5.3 0 5.3 1.25 4.5175 1.05 4.5175 1.25 5.0175 1.05 5.0175 1.25 4.5425 1.05 4.5425 1.25 5.0425 1.05 5.0425 1.25 5.225 0 5.225 1.25 8.2 0 8.2 1.25 5.25 0 5.25 1.25 8.225 0 8.225 1.25 4.8 0 4.8 1.25 6.3 0 6.3 1.25 4.825 0 4.825 1.25 6.325 0 6.325 1.25 6.25 0 6.25 1.25 7.475 0 7.475 1.25 6.275 0 6.275 1.25 7.5 0 7.5 1.25 7.425 0 7.425 1.25 7.942 0 7.942 1.25 7.45 0 7.45 1.25 7.967 0 7.967 1.25 8.392 0 8.392 1.25 8.9 0 8.9 1.25 8.417 0 8.417 1.25 8.925 0 8.925 1.25 7.917 1.05 7.917 1.25 8.417 1.05 8.417 1.25 7.942 1.05 7.942 1.25 8.442 1.05 8.442 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 3.85 -0.05 0 3.85 -0.05 2.5 3.85 0 0 3.85 0 2.5 3.75 -0.05 0 3.75 -0.05 2.5 3.75 0 0 3.75 0 2.5 9.25 -0.05 0 9.25 -0.05 2.5 9.25 0 0 9.25 0 2.5 -0.05 6.7 0 -0.05 6.7 2.5 -0.05 6.75 0 -0.05 6.75 2.5 3.85 6.7 0 3.85 6.7 2.5 3.85 6.75 0 3.85 6.75 2.5 5.2 7.35 0 5.2 7.35 2.5 5.2 7.4 0 5.2 7.4 2.5 9.25 7.35 0 9.25 7.35 2.5 9.25 7.4 0 9.25 7.4 2.5 5.2 9.65 0 5.2 9.65 2.5 5.2 9.7 0 5.2 9.7 2.5 9.25 9.65 0 9.25 9.65 2.5 9.25 9.7 0 9.25 9.7 2.5 3.75 12.55 0 3.75 12.55 2.5 3.75 12.6 0 3.75 12.6 2.5 5.3 12.55 0 5.3 12.55 2.5 5.3 12.6 0 5.3 12.6 2.5 5.2 12.55 0 5.2 12.55 2.5 5.2 12.6 0 5.2 12.6 2.5 9.25 12.55 0 9.25 12.55 2.5 9.25 12.6 0 9.25 12.6 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 1.75 0 -0.05 1.75 2.5 0 -0.05 0 0 -0.05 2.5 0 1.75 0 0 1.75 2.5 -0.05 1.65 0 -0.05 1.65 2.5 -0.05 3.45 0 -0.05 3.45 2.5 0 1.65 0 0 1.65 2.5 0 3.45 0 0 3.45 2.5 -0.05 3.35 0 -0.05 3.35 2.5 -0.05 6.75 0 -0.05 6.75 2.5 0 3.35 0 0 3.35 2.5 0 6.75 0 0 6.75 2.5 3.75 6.65 0 3.75 6.65 2.5 3.75 12.6 0 3.75 12.6 2.5 3.8 6.65 0 3.8 6.65 2.5 3.8 12.6 0 3.8 12.6 2.5 5.25 7.3 0 5.25 7.3 2.5 5.25 9.75 0 5.25 9.75 2.5 5.3 7.3 0 5.3 7.3 2.5 5.3 9.75 0 5.3 9.75 2.5 9.2 -0.05 0 9.2 -0.05 2.5 9.2 4.5 0 9.2 4.5 2.5 9.25 -0.05 0 9.25 -0.05 2.5 9.25 4.5 0 9.25 4.5 2.5 9.2 4.4 0 9.2 4.4 2.5 9.2 7.4 0 9.2 7.4 2.5 9.25 4.4 0 9.25 4.4 2.5 9.25 7.4 0 9.25 7.4 2.5 9.2 9.65 0 9.2 9.65 2.5 9.2 12.6 0 9.2 12.6 2.5 9.25 9.65 0 9.25 9.65 2.5 9.25 12.6 0 9.25 12.6 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102 105 107 104 108 105 104 104 107 106 106 108 104 105 111 107 109 105 108 109 111 105 107 111 106 110 108 106 106 111 110 110 109 108 111 109 110 113 115 112 116 113 112 112 115 114 114 116 112 113 119 115 117 113 116 117 119 113 115 119 114 118 116 114 114 119 118 118 117 116 119 117 118"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="clutter/coffee_table/0/visual0" content_type="model/obj" file="meshes/coffee_table_0_visual0.obj"/>
    <mesh name="clutter/coffee_table/0/visual1" content_type="model/obj" file="meshes/coffee_table_0_visual1.obj"/>
    <mesh name="clutter/rug/0/visual0" content_type="model/obj" file="meshes/rug_0_visual0.obj"/>
    <mesh name="clutter/rug/0/visual1" content_type="model/obj" file="meshes/rug_0_visual1.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_1_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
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
    <mesh name="obj/dining_table/0/visual0" content_type="model/obj" file="meshes/dining_table_0_visual0.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/2/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/2/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/3/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/3/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/4/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/4/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="clutter/cabinet/0/visual0" content_type="model/obj" file="meshes/cabinet_0_visual0.obj"/>
    <mesh name="clutter/cabinet/0/visual1" content_type="model/obj" file="meshes/cabinet_0_visual1.obj"/>
    <mesh name="clutter/cabinet/0/visual2" content_type="model/obj" file="meshes/cabinet_0_visual2.obj"/>
    <mesh name="clutter/floor_lamp/0/visual0" content_type="model/obj" file="meshes/floor_lamp_0_visual0.obj"/>
    <mesh name="clutter/floor_lamp/0/visual1" content_type="model/obj" file="meshes/floor_lamp_0_visual1.obj"/>
    <mesh name="clutter/washing_machine/0/visual0" content_type="model/obj" file="meshes/washing_machine_0_visual0.obj"/>
    <mesh name="clutter/washing_machine/0/visual1" content_type="model/obj" file="meshes/washing_machine_0_visual1.obj"/>
    <mesh name="clutter/washing_machine/0/visual2" content_type="model/obj" file="meshes/washing_machine_0_visual2.obj"/>
    <mesh name="clutter/shelf/0/visual0" content_type="model/obj" file="meshes/shelf_0_visual0.obj"/>
    <mesh name="clutter/shelf/0/visual1" content_type="model/obj" file="meshes/shelf_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/1/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_0_visual1.obj"/>
    <mesh name="obj/sink/2/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/2/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/2/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="clutter/side_table/1/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/1/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/bookshelf/0/visual0" content_type="model/obj" file="meshes/bookshelf_0_visual0.obj"/>
    <mesh name="clutter/bookshelf/0/visual1" content_type="model/obj" file="meshes/bookshelf_0_visual1.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="clutter/shelf/1/visual0" content_type="model/obj" file="meshes/shelf_0_visual0.obj"/>
    <mesh name="clutter/shelf/1/visual1" content_type="model/obj" file="meshes/shelf_0_visual1.obj"/>
    <mesh name="obj/potted_plant/3/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/3/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/0/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/vase/1/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/1/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/0/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/book/1/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/1/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/2/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/2/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/3/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/3/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/3/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/4/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/4/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/5/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/5/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/5/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/vase/2/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/2/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/cup/1/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/1/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/book/6/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/6/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/6/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/potted_plant/4/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/4/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/cup/2/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/2/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/book/7/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/7/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/8/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/8/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/cup/3/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/3/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/bottle/1/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/1/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/1/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/cup/4/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/4/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="5.6 7.275 0.1" pos="4.6 6.275 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="4.65 6.325 0.025" pos="4.6 6.275 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.95 0.05 1.25" pos="1.9 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="2.75 0.05 1.25" pos="6.5 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="1.95 0.05 1.25" pos="1.9 1.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="1.95 0.05 1.25" pos="1.9 3.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.075 0.05 1.25" pos="3.825 4.45 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.075 0.05 1.25" pos="5.225 4.45 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.175 0.05 1.25" pos="5.375 4.45 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.175 0.05 1.25" pos="9.075 4.45 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="1.95 0.05 1.25" pos="1.9 6.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="2.025 0.05 1.25" pos="7.225 7.35 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="2.025 0.05 1.25" pos="7.225 9.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.775 0.05 1.25" pos="4.525 12.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="2.025 0.05 1.25" pos="7.225 12.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 0.9 1.25" pos="0 0.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 0.9 1.25" pos="0 2.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 1.7 1.25" pos="0 5.05 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 0.244 1.25" pos="3.8 0.194 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 0.206 1.25" pos="3.8 1.544 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 0.2065 1.25" pos="3.8 1.8565 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 0.2435 1.25" pos="3.8 3.2065 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 0.575 1.25" pos="3.8 3.925 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="0.05 0.4425 1.25" pos="3.8 4.8425 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 0.2825 1.25" pos="3.8 6.4675 1.25" type="box" group="3"/>
    <geom name="struct/wall/col23" size="0.05 2.975 1.25" pos="3.8 9.625 1.25" type="box" group="3"/>
    <geom name="struct/wall/col24" size="0.05 1.5 1.25" pos="5.25 5.9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col25" size="0.05 1.225 1.25" pos="5.25 8.525 1.25" type="box" group="3"/>
    <geom name="struct/wall/col26" size="0.05 0.517 1.25" pos="5.25 10.167 1.25" type="box" group="3"/>
    <geom name="struct/wall/col27" size="0.05 0.508 1.25" pos="5.25 12.092 1.25" type="box" group="3"/>
    <geom name="struct/wall/col28" size="0.05 2.275 1.25" pos="9.2 2.225 1.25" type="box" group="3"/>
    <geom name="struct/wall/col29" size="0.05 1.5 1.25" pos="9.2 5.9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col30" size="0.05 1.475 1.25" pos="9.2 11.125 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="2.7 2.225 0.005" pos="6.5 2.225 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-5.86198e-14 -1.64313e-14 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.79 0.824 0.846 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.975 1.45 0.005" pos="7.225 5.9 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-5.77316e-14 -4.9738e-14 -9.99201e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.949 0.938 0.888 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.975 1.425 0.005" pos="7.225 11.125 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-5.86198e-14 -8.88178e-14 -1.02141e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.702 0.75 0.855 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="1.9 0.85 0.005" pos="1.9 0.85 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-1.17684e-14 -5.66214e-15 -8.43769e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.987 0.965 0.95 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="1.9 0.85 0.005" pos="1.9 2.55 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room4/floor"/>
    <geom name="struct/room4/walls" pos="-1.24345e-14 -1.82077e-14 -9.10383e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.892 0.867 0.914 1" material="struct/room4/walls" mesh="struct/room4/walls"/>
    <geom name="struct/room5/floor" size="1.9 1.65 0.005" pos="1.9 5.05 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room5/floor"/>
    <geom name="struct/room5/walls" pos="-1.22125e-14 -3.37508e-14 -8.43769e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.89 0.826 0.826 1" material="struct/room5/walls" mesh="struct/room5/walls"/>
    <geom name="struct/room6/floor" size="0.725 4.05 0.005" pos="4.525 8.5 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room6/floor"/>
    <geom name="struct/room6/walls" pos="-9.76996e-15 -2.13163e-14 -2.88658e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.811 0.88 0.915 1" material="struct/room6/walls" mesh="struct/room6/walls"/>
    <geom name="struct/exterior/walls" pos="-2.75335e-14 -2.93099e-14 -6.66134e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="4.6 6.275 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.38 0.38 0.38" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="4.6 6.275 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.38 0.38 0.38" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="8.7025 3.1404 0" quat="0 0 0 1">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="3.05311e-16 0 -2.16493e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.533 0.236 0.193 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="-1.94289e-16 0 -3.21965e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.294 0.411 0.315 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="4.26205e-18 0 -4.02456e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.666 0.526 0.287 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.4275 0.7364 0.265" pos="0 0 0.265" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.09 0.5764 0.1447" pos="-0.3375 0 0.6747" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.4275 0.08 0.055" pos="0 -0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.4275 0.08 0.055" pos="0 0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.4667 3.1404 0" quat="0 0 0 -1">
      <body name="clutter/coffee_table/0/root">
        <geom name="clutter/coffee_table/0/visual0" pos="0 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.742 0.597 0.408 1" mesh="clutter/coffee_table/0/visual0"/>
        <geom name="clutter/coffee_table/0/visual1" pos="0 0 -1.02696e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.311 0.309 0.326 1" mesh="clutter/coffee_table/0/visual1"/>
        <geom name="clutter/coffee_table/0/col0" size="0.3083 0.5578 0.015" pos="0 0 0.4006" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col1" size="0.2683 0.5178 0.01" pos="0 0 0.11" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col2" size="0.0225 0.0225 0.1928" pos="-0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col3" size="0.0225 0.0225 0.1928" pos="-0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col4" size="0.0225 0.0225 0.1928" pos="0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col5" size="0.0225 0.0225 0.1928" pos="0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.1377 1.4985 0">
      <body name="clutter/rug/0/root">
        <geom name="clutter/rug/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.606 0.517 0.253 1" mesh="clutter/rug/0/visual0"/>
        <geom name="clutter/rug/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.254 0.337 0.481 1" mesh="clutter/rug/0/visual1"/>
      </body>
    </frame>
    <frame pos="8.8741 2.0981 0" quat="0 0 0 -1">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" pos="0 0 -2.77556e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.539 0.367 0.217 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.685 0.542 0.291 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.2559 0.0125" pos="0 0 0.5208" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.02 0.2441" pos="0 0 0.2641" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.18 0.01" pos="0 0 0.01" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.7653 0.2863 0" quat="0.707107 0 0 0.707107">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.647 0.476 0.298 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.062 0.061 0.072 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.096 0.103 0.141 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.7509 0.7537 0" quat="0 0 0 1">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.313 0.44 0.331 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.319 0.447 0.337 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.321 0.212 0.135 1" mesh="obj/chair/0/visual2"/>
        <geom name="obj/chair/0/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.0238 3.4729 0">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.309 0.466 0.4 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.314 0.521 0.232 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.8504 6.9485 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.674 0.687 0.711 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.914 0.9 0.908 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.8219 6.97 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.822 0.762 0.658 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.561 0.553 0.539 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.692 0.703 0.721 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.7167 6.959 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/oven/0/root">
        <geom name="obj/oven/0/visual0" pos="-3.98986e-17 8.47033e-21 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.829 0.826 0.772 1" mesh="obj/oven/0/visual0"/>
        <geom name="obj/oven/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.234 0.232 0.248 1" mesh="obj/oven/0/visual1"/>
        <geom name="obj/oven/0/col0" size="0.31 0.2962 0.4583" pos="-0.011 0 0.4583" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.421 6.97 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.773 0.705 0.606 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.198 0.195 0.207 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.078 0.089 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.9487 11.1003 0">
      <body name="obj/dining_table/0/root">
        <geom name="obj/dining_table/0/visual0" pos="0 0 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.341 0.229 0.145 1" mesh="obj/dining_table/0/visual0"/>
        <geom name="obj/dining_table/0/col0" size="0.4399 0.6821 0.0575" pos="0 0 0.6732" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col1" size="0.03 0.03 0.3078" pos="-0.3699 -0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col2" size="0.03 0.03 0.3078" pos="-0.3699 0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col3" size="0.03 0.03 0.3078" pos="0.3699 -0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col4" size="0.03 0.03 0.3078" pos="0.3699 0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.257 10.7593 0">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.787 0.613 0.434 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.247 0.322 0.47 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.6404 11.4413 0" quat="0 0 0 -1">
      <body name="obj/chair/2/root">
        <geom name="obj/chair/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.318 0.209 0.132 1" mesh="obj/chair/2/visual0"/>
        <geom name="obj/chair/2/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.247 0.327 0.473 1" mesh="obj/chair/2/visual1"/>
        <geom name="obj/chair/2/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.257 11.4413 0">
      <body name="obj/chair/3/root">
        <geom name="obj/chair/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.823 0.718 0.562 1" mesh="obj/chair/3/visual0"/>
        <geom name="obj/chair/3/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.58 0.253 0.208 1" mesh="obj/chair/3/visual1"/>
        <geom name="obj/chair/3/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.6404 10.7593 0" quat="0 0 0 -1">
      <body name="obj/chair/4/root">
        <geom name="obj/chair/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.85 0.729 0.574 1" mesh="obj/chair/4/visual0"/>
        <geom name="obj/chair/4/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.626 0.529 0.261 1" mesh="obj/chair/4/visual1"/>
        <geom name="obj/chair/4/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.9032 11.4843 0" quat="0 0 0 1">
      <body name="clutter/cabinet/0/root">
        <geom name="clutter/cabinet/0/visual0" pos="4.51028e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.308 0.21 0.131 1" mesh="clutter/cabinet/0/visual0"/>
        <geom name="clutter/cabinet/0/visual1" pos="-5.27356e-16 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.587 0.619 0.625 1" mesh="clutter/cabinet/0/visual1"/>
        <geom name="clutter/cabinet/0/visual2" pos="-1.59595e-16 4.3944e-25 -6.10623e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.703 0.7 0.735 1" mesh="clutter/cabinet/0/visual2"/>
        <geom name="clutter/cabinet/0/col0" size="0.2193 0.837 0.3458" pos="-0.0075 0 0.3458" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.925 9.975 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/floor_lamp/0/root">
        <geom name="clutter/floor_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.308 0.313 0.337 1" mesh="clutter/floor_lamp/0/visual0"/>
        <geom name="clutter/floor_lamp/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.898 0.887 0.856 1" mesh="clutter/floor_lamp/0/visual1"/>
        <geom name="clutter/floor_lamp/0/col0" size="0.14 0.015" pos="0 0 0.015" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/floor_lamp/0/col1" size="0.015 0.6224" pos="0 0 0.6524" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.8512 0.3715 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/washing_machine/0/root">
        <geom name="clutter/washing_machine/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.89 0.881 0.862 1" mesh="clutter/washing_machine/0/visual0"/>
        <geom name="clutter/washing_machine/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.063 0.062 0.072 1" mesh="clutter/washing_machine/0/visual1"/>
        <geom name="clutter/washing_machine/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.771 0.834 0.822 1" mesh="clutter/washing_machine/0/visual2"/>
        <geom name="clutter/washing_machine/0/col0" size="0.2765 0.3047 0.4194" pos="-0.025 0 0.4194" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.2615 1.4762 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/shelf/0/root">
        <geom name="clutter/shelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.909 0.872 0.818 1" mesh="clutter/shelf/0/visual0"/>
        <geom name="clutter/shelf/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.612 0.45 0.287 1" mesh="clutter/shelf/0/visual1"/>
        <geom name="clutter/shelf/0/col0" size="0.1538 0.0125 0.6658" pos="0 -0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col1" size="0.1538 0.0125 0.6658" pos="0 0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col2" size="0.1538 0.4876 0.05" pos="0 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col3" size="0.1538 0.4626 0.0125" pos="0 0 0.4897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col4" size="0.1538 0.4626 0.0125" pos="0 0 0.8918" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col5" size="0.1538 0.4626 0.0125" pos="0 0 1.319" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.5814 0.38 0" quat="0.707107 0 0 0.707107">
      <body name="obj/sink/1/root">
        <geom name="obj/sink/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.578 0.652 0.539 1" mesh="obj/sink/1/visual0"/>
        <geom name="obj/sink/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.414 0.396 0.374 1" mesh="obj/sink/1/visual1"/>
        <geom name="obj/sink/1/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.699 0.543 0.296 1" mesh="obj/sink/1/visual2"/>
        <geom name="obj/sink/1/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/1/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.4132 2.2507 0">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="2.77556e-16 1.13659e-17 -1.16573e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.926 0.921 0.907 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" pos="-4.23273e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.913 0.933 0.912 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/col0" size="0.2483 0.1839 0.22" pos="0.09 0 0.22" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.0975 0.205 0.2041" pos="-0.2458 0 0.5841" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.2202 3.02 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/sink/2/root">
        <geom name="obj/sink/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.932 0.913 0.86 1" mesh="obj/sink/2/visual0"/>
        <geom name="obj/sink/2/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.387 0.368 0.35 1" mesh="obj/sink/2/visual1"/>
        <geom name="obj/sink/2/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.862 0.868 0.89 1" mesh="obj/sink/2/visual2"/>
        <geom name="obj/sink/2/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/2/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2538 3.1462 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.705 0.388 0.244 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.314 0.513 0.226 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.0503 6.1474 0">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.338 0.222 0.142 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.811 0.826 0.845 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.719 0.66 0.569 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2638 5.3993 0">
      <body name="clutter/side_table/1/root">
        <geom name="clutter/side_table/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.651 0.478 0.301 1" mesh="clutter/side_table/1/visual0"/>
        <geom name="clutter/side_table/1/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.793 0.8 0.806 1" mesh="clutter/side_table/1/visual1"/>
        <geom name="clutter/side_table/1/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.227 4.2536 0">
      <body name="clutter/bookshelf/0/root">
        <geom name="clutter/bookshelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.442 0.275 0.168 1" mesh="clutter/bookshelf/0/visual0"/>
        <geom name="clutter/bookshelf/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.291 0.313 0.339 1" mesh="clutter/bookshelf/0/visual1"/>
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
    <frame pos="1.1651 3.6238 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.961 0.967 0.929 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.288 0.479 0.212 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.4774 12.3262 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/shelf/1/root">
        <geom name="clutter/shelf/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.305 0.341 0.369 1" mesh="clutter/shelf/1/visual0"/>
        <geom name="clutter/shelf/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.743 0.575 0.409 1" mesh="clutter/shelf/1/visual1"/>
        <geom name="clutter/shelf/1/col0" size="0.1538 0.0125 0.6658" pos="0 -0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/1/col1" size="0.1538 0.0125 0.6658" pos="0 0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/1/col2" size="0.1538 0.4876 0.05" pos="0 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/1/col3" size="0.1538 0.4626 0.0125" pos="0 0 0.4897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/1/col4" size="0.1538 0.4626 0.0125" pos="0 0 0.8918" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/1/col5" size="0.1538 0.4626 0.0125" pos="0 0 1.319" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.0238 8.679 0">
      <body name="obj/potted_plant/3/root">
        <geom name="obj/potted_plant/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.911 0.903 1" mesh="obj/potted_plant/3/visual0"/>
        <geom name="obj/potted_plant/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.303 0.509 0.221 1" mesh="obj/potted_plant/3/visual1"/>
        <geom name="obj/potted_plant/3/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/3/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.3876 3.2698 0.4156" quat="0.872403 0 0 -0.488788">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.887 0.839 0.782 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.424 0.292 1" mesh="obj/vase/0/visual1"/>
        <geom name="obj/vase/0/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.5543 2.9924 0.4156" quat="0.334568 0 0 -0.942372">
      <body name="obj/vase/1/root">
        <geom name="obj/vase/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.671 0.37 0.228 1" mesh="obj/vase/1/visual0"/>
        <geom name="obj/vase/1/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.161 0.346 0.153 1" mesh="obj/vase/1/visual1"/>
        <geom name="obj/vase/1/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.9256 2.065 0.5333" quat="0.610345 0 0 0.792136">
      <body name="clutter/table_lamp/0/root">
        <geom name="clutter/table_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.708 0.388 0.24 1" mesh="clutter/table_lamp/0/visual0"/>
        <geom name="clutter/table_lamp/0/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.857 0.824 0.743 1" mesh="clutter/table_lamp/0/visual1"/>
        <geom name="clutter/table_lamp/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.309 0.309 0.328 1" mesh="clutter/table_lamp/0/visual2"/>
        <geom name="clutter/table_lamp/0/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/0/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.7471 10.7455 0.7307" quat="0.996461 0 0 -0.0840507">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.413 0.124 0.105 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.959 0.956 0.909 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.1864 11.0348 0.7307" quat="0.554861 0 0 -0.831943">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.885 0.894 0.889 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.261 0.142 0.071 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.8495 11.0681 0.6916" quat="0.200723 0 0 0.979648">
      <body name="obj/book/1/root">
        <geom name="obj/book/1/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.408 0.122 0.104 1" mesh="obj/book/1/visual0"/>
        <geom name="obj/book/1/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.959 0.915 0.843 1" mesh="obj/book/1/visual1"/>
        <geom name="obj/book/1/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.4129 1.4969 1.3315" quat="0.667128 0 0 -0.744943">
      <body name="obj/book/2/root">
        <geom name="obj/book/2/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.541 0.327 0.177 1" mesh="obj/book/2/visual0"/>
        <geom name="obj/book/2/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.911 0.893 0.865 1" mesh="obj/book/2/visual1"/>
        <geom name="obj/book/2/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2142 4.021 1.4181" quat="-3.67321e-06 0 0 -1">
      <body name="obj/book/3/root">
        <geom name="obj/book/3/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.717 0.58 0.415 1" mesh="obj/book/3/visual0"/>
        <geom name="obj/book/3/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.541 0.324 0.177 1" mesh="obj/book/3/visual1"/>
        <geom name="obj/book/3/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.971 0.968 0.926 1" mesh="obj/book/3/visual2"/>
        <geom name="obj/book/3/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2163 4.4478 0.5194">
      <body name="obj/book/4/root">
        <geom name="obj/book/4/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.075 0.066 0.065 1" mesh="obj/book/4/visual0"/>
        <geom name="obj/book/4/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.889 0.848 0.765 1" mesh="obj/book/4/visual1"/>
        <geom name="obj/book/4/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2315 3.9738 0.9687">
      <body name="obj/book/5/root">
        <geom name="obj/book/5/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.079 0.069 0.069 1" mesh="obj/book/5/visual0"/>
        <geom name="obj/book/5/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.082 0.072 0.072 1" mesh="obj/book/5/visual1"/>
        <geom name="obj/book/5/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.926 0.897 0.806 1" mesh="obj/book/5/visual2"/>
        <geom name="obj/book/5/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2386 4.531 1.8874" quat="0.91736 0 0 0.398059">
      <body name="obj/vase/2/root">
        <geom name="obj/vase/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.932 0.909 1" mesh="obj/vase/2/visual0"/>
        <geom name="obj/vase/2/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.205 0.425 0.168 1" mesh="obj/vase/2/visual1"/>
        <geom name="obj/vase/2/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2264 4.2416 0.5194" quat="-3.67321e-06 0 0 -1">
      <body name="obj/cup/1/root">
        <geom name="obj/cup/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.314 0.466 0.396 1" mesh="obj/cup/1/visual0"/>
        <geom name="obj/cup/1/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.329 0.188 0.096 1" mesh="obj/cup/1/visual1"/>
        <geom name="obj/cup/1/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2532 4.4737 0.9687" quat="-3.67321e-06 0 0 -1">
      <body name="obj/book/6/root">
        <geom name="obj/book/6/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.084 0.072 0.072 1" mesh="obj/book/6/visual0"/>
        <geom name="obj/book/6/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.579 0.351 0.19 1" mesh="obj/book/6/visual1"/>
        <geom name="obj/book/6/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.952 0.944 0.908 1" mesh="obj/book/6/visual2"/>
        <geom name="obj/book/6/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2215 4.0164 0.5194" quat="-3.67321e-06 0 0 -1">
      <body name="obj/potted_plant/4/root">
        <geom name="obj/potted_plant/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.849 0.806 0.752 1" mesh="obj/potted_plant/4/visual0"/>
        <geom name="obj/potted_plant/4/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.214 0.434 0.174 1" mesh="obj/potted_plant/4/visual1"/>
        <geom name="obj/potted_plant/4/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/4/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2809 4.0704 1.8874" quat="0.379769 0 0 -0.925081">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.393 0.22 0.078 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.906 0.892 0.797 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.839 0.829 0.865 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2691 4.2668 0.9687">
      <body name="obj/cup/2/root">
        <geom name="obj/cup/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.197 0.347 0.585 1" mesh="obj/cup/2/visual0"/>
        <geom name="obj/cup/2/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.244 0.133 0.068 1" mesh="obj/cup/2/visual1"/>
        <geom name="obj/cup/2/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.6604 12.3597 0.1" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/7/root">
        <geom name="obj/book/7/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.697 0.552 0.4 1" mesh="obj/book/7/visual0"/>
        <geom name="obj/book/7/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.912 0.869 0.799 1" mesh="obj/book/7/visual1"/>
        <geom name="obj/book/7/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.2627 12.2996 0.5022" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/8/root">
        <geom name="obj/book/8/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.762 0.613 0.439 1" mesh="obj/book/8/visual0"/>
        <geom name="obj/book/8/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.939 0.904 0.82 1" mesh="obj/book/8/visual1"/>
        <geom name="obj/book/8/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.2132 12.3313 1.3315" quat="0.987685 0 0 -0.156455">
      <body name="obj/cup/3/root">
        <geom name="obj/cup/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.964 0.984 0.949 1" mesh="obj/cup/3/visual0"/>
        <geom name="obj/cup/3/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.175 0.095 0.048 1" mesh="obj/cup/3/visual1"/>
        <geom name="obj/cup/3/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.795 12.381 0.5022" quat="0.707105 0 0 0.707108">
      <body name="obj/bottle/1/root">
        <geom name="obj/bottle/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.152 0.249 0.451 1" mesh="obj/bottle/1/visual0"/>
        <geom name="obj/bottle/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.939 0.89 0.781 1" mesh="obj/bottle/1/visual1"/>
        <geom name="obj/bottle/1/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.076 0.075 0.084 1" mesh="obj/bottle/1/visual2"/>
        <geom name="obj/bottle/1/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.864 12.3831 0.9043" quat="0.707105 0 0 -0.707108">
      <body name="obj/cup/4/root">
        <geom name="obj/cup/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.963 0.959 0.93 1" mesh="obj/cup/4/visual0"/>
        <geom name="obj/cup/4/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.189 0.107 0.053 1" mesh="obj/cup/4/visual1"/>
        <geom name="obj/cup/4/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
