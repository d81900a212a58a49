<mujoco model="Langley">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.284 0.275 0.261" diffuse="0.375 0.375 0.375" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="clutter/coffee_table/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/dining_table/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/oven/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/1/main"/>
    <default class="clutter/desk/0/main"/>
    <default class="obj/chair/2/main"/>
    <default class="clutter/bookshelf/0/main"/>
    <default class="clutter/cabinet/0/main"/>
    <default class="clutter/floor_lamp/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/1/main"/>
    <default class="clutter/rug/0/main"/>
    <default class="clutter/wardrobe/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="clutter/shelf/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="obj/clock/0/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="clutter/table_lamp/0/main"/>
    <default class="obj/book/1/main"/>
    <default class="obj/book/2/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/book/3/main"/>
    <default class="obj/book/4/main"/>
    <default class="obj/book/5/main"/>
    <default class="obj/book/6/main"/>
    <default class="obj/cup/1/main"/>
    <default class="obj/vase/1/main"/>
    <default class="obj/vase/2/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="wood_0" file="wood_0.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="wood_1" file="wood_1.png"/>
    <texture type="2d" colorspace="linear" name="tiles_1" file="tiles_1.png"/>
    <material name="struct/room0/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.628 0.449 0.29 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.912 0.79 0.713 1"/>
    <material name="struct/room1/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.626 0.447 0.298 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.926 0.883 0.83 1"/>
    <material name="struct/room2/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.98 0.912 0.963 1"/>
    <material name="struct/room2/walls" texture="tiles_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.71 0.721 0.752 1"/>
    <material name="struct/room3/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.732 0.526 0.363 1"/>
    <material name="struct/room3/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.847 0.922 0.854 1"/>
    <material name="struct/room4/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.944 0.845 0.643 1"/>
    <material name="struct/room4/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.903 0.838 0.835 1"/>
    <material name="struct/room5/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.627 0.45 0.293 1"/>
    <material name="struct/room5/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.96 0.915 0.89 1"/>
    <mesh name="struct/room0/walls" vertex="3.75 0 0 3.75 0 2.5 3.75 0.05 0 3.75 0.05 2.5 10 0 0 10 0 2.5 10 0.05 0 10 0.05 2.5 3.75 3.15 0 3.75 3.15 2.5 3.75 3.2 0 3.75 3.2 2.5 3.9 3.15 0 3.9 3.15 2.5 3.9 3.2 0 3.9 3.2 2.5 5.05 3.15 0 5.05 3.15 2.5 5.05 3.2 0 5.05 3.2 2.5 5.2 3.15 0 5.2 3.15 2.5 5.2 3.2 0 5.2 3.2 2.5 5.1 3.15 0 5.1 3.15 2.5 5.1 3.2 0 5.1 3.2 2.5 5.45 3.15 0 5.45 3.15 2.5 5.45 3.2 0 5.45 3.2 2.5 9.65 3.15 0 9.65 3.15 2.5 9.65 3.2 0 9.65 3.2 2.5 10 3.15 0 10 3.15 2.5 10 3.2 0 10 3.2 2.5 3.8 -0.05 0 3.8 -0.05 2.5 3.8 0.398 0 3.8 0.398 2.5 3.85 -0.05 0 3.85 -0.05 2.5 3.85 0.398 0 3.85 0.398 2.5 3.8 1.298 0 3.8 1.298 2.5 3.8 1.75 0 3.8 1.75 2.5 3.85 1.298 0 3.85 1.298 2.5 3.85 1.75 0 3.85 1.75 2.5 3.8 0.348 2.1 3.8 0.348 2.5 3.8 1.348 2.1 3.8 1.348 2.5 3.85 0.348 2.1 3.85 0.348 2.5 3.85 1.348 2.1 3.85 1.348 2.5 3.8 1.65 0 3.8 1.65 2.5 3.8 2 0 3.8 2 2.5 3.85 1.65 0 3.85 1.65 2.5 3.85 2 0 3.85 2 2.5 3.8 2.9 0 3.8 2.9 2.5 3.8 3.25 0 3.8 3.25 2.5 3.85 2.9 0 3.85 2.9 2.5 3.85 3.25 0 3.85 3.25 2.5 3.8 1.95 2.1 3.8 1.95 2.5 3.8 2.95 2.1 3.8 2.95 2.5 3.85 1.95 2.1 3.85 1.95 2.5 3.85 2.95 2.1 3.85 2.95 2.5 9.9 -0.05 0 9.9 -0.05 2.5 9.9 3.25 0 9.9 3.25 2.5 9.95 -0.05 0 9.95 -0.05 2.5 9.95 3.25 0 9.95 3.25 2.5" texcoord="1.875 0 1.875 1.25 1.9 0 1.9 1.25 5 0 5 1.25 5.025 0 5.025 1.25 3.45 0 3.45 1.25 3.475 0 3.475 1.25 3.525 0 3.525 1.25 3.55 0 3.55 1.25 4.1 0 4.1 1.25 4.125 0 4.125 1.25 4.175 0 4.175 1.25 4.2 0 4.2 1.25 4.125 0 4.125 1.25 4.15 0 4.15 1.25 4.3 0 4.3 1.25 4.325 0 4.325 1.25 6.4 0 6.4 1.25 6.425 0 6.425 1.25 6.575 0 6.575 1.25 6.6 0 6.6 1.25 1.875 0 1.875 1.25 2.099 0 2.099 1.25 1.9 0 1.9 1.25 2.124 0 2.124 1.25 2.549 0 2.549 1.25 2.775 0 2.775 1.25 2.574 0 2.574 1.25 2.8 0 2.8 1.25 2.074 1.05 2.074 1.25 2.574 1.05 2.574 1.25 2.099 1.05 2.099 1.25 2.599 1.05 2.599 1.25 2.725 0 2.725 1.25 2.9 0 2.9 1.25 2.75 0 2.75 1.25 2.925 0 2.925 1.25 3.35 0 3.35 1.25 3.525 0 3.525 1.25 3.375 0 3.375 1.25 3.55 0 3.55 1.25 2.875 1.05 2.875 1.25 3.375 1.05 3.375 1.25 2.9 1.05 2.9 1.25 3.4 1.05 3.4 1.25 4.925 0 4.925 1.25 6.575 0 6.575 1.25 4.95 0 4.95 1.25 6.6 0 6.6 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94"/>
    <mesh name="struct/room1/walls" vertex="5.1 3.2 0 5.1 3.2 2.5 5.1 3.25 0 5.1 3.25 2.5 5.45 3.2 0 5.45 3.2 2.5 5.45 3.25 0 5.45 3.25 2.5 9.65 3.2 0 9.65 3.2 2.5 9.65 3.25 0 9.65 3.25 2.5 10 3.2 0 10 3.2 2.5 10 3.25 0 10 3.25 2.5 5.1 6.85 0 5.1 6.85 2.5 5.1 6.9 0 5.1 6.9 2.5 10 6.85 0 10 6.85 2.5 10 6.9 0 10 6.9 2.5 5.15 3.15 0 5.15 3.15 2.5 5.15 4.882 0 5.15 4.882 2.5 5.2 3.15 0 5.2 3.15 2.5 5.2 4.882 0 5.2 4.882 2.5 5.15 5.782 0 5.15 5.782 2.5 5.15 6.95 0 5.15 6.95 2.5 5.2 5.782 0 5.2 5.782 2.5 5.2 6.95 0 5.2 6.95 2.5 5.15 4.832 2.1 5.15 4.832 2.5 5.15 5.832 2.1 5.15 5.832 2.5 5.2 4.832 2.1 5.2 4.832 2.5 5.2 5.832 2.1 5.2 5.832 2.5 9.9 3.15 0 9.9 3.15 2.5 9.9 6.95 0 9.9 6.95 2.5 9.95 3.15 0 9.95 3.15 2.5 9.95 6.95 0 9.95 6.95 2.5" texcoord="4.15 0 4.15 1.25 4.175 0 4.175 1.25 4.325 0 4.325 1.25 4.35 0 4.35 1.25 6.425 0 6.425 1.25 6.45 0 6.45 1.25 6.6 0 6.6 1.25 6.625 0 6.625 1.25 5.975 0 5.975 1.25 6 0 6 1.25 8.425 0 8.425 1.25 8.45 0 8.45 1.25 4.15 0 4.15 1.25 5.016 0 5.016 1.25 4.175 0 4.175 1.25 5.041 0 5.041 1.25 5.466 0 5.466 1.25 6.05 0 6.05 1.25 5.491 0 5.491 1.25 6.075 0 6.075 1.25 4.991 1.05 4.991 1.25 5.491 1.05 5.491 1.25 5.016 1.05 5.016 1.25 5.516 1.05 5.516 1.25 6.525 0 6.525 1.25 8.425 0 8.425 1.25 6.55 0 6.55 1.25 8.45 0 8.45 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room2/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 3.85 0 0 3.85 0 2.5 3.85 0.05 0 3.85 0.05 2.5 -0.05 1.65 0 -0.05 1.65 2.5 -0.05 1.7 0 -0.05 1.7 2.5 3.85 1.65 0 3.85 1.65 2.5 3.85 1.7 0 3.85 1.7 2.5 0 -0.05 0 0 -0.05 2.5 0 1.75 0 0 1.75 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 1.75 0 0.05 1.75 2.5 3.75 -0.05 0 3.75 -0.05 2.5 3.75 0.398 0 3.75 0.398 2.5 3.8 -0.05 0 3.8 -0.05 2.5 3.8 0.398 0 3.8 0.398 2.5 3.75 1.298 0 3.75 1.298 2.5 3.75 1.75 0 3.75 1.75 2.5 3.8 1.298 0 3.8 1.298 2.5 3.8 1.75 0 3.8 1.75 2.5 3.75 0.348 2.1 3.75 0.348 2.5 3.75 1.348 2.1 3.75 1.348 2.5 3.8 0.348 2.1 3.8 0.348 2.5 3.8 1.348 2.1 3.8 1.348 2.5" texcoord="-0.0833 0 -0.0833 4.1667 0 0 0 4.1667 6.4167 0 6.4167 4.1667 6.5 0 6.5 4.1667 2.6667 0 2.6667 4.1667 2.75 0 2.75 4.1667 9.1667 0 9.1667 4.1667 9.25 0 9.25 4.1667 -0.0833 0 -0.0833 4.1667 2.9167 0 2.9167 4.1667 0 0 0 4.1667 3 0 3 4.1667 6.1667 0 6.1667 4.1667 6.9133 0 6.9133 4.1667 6.25 0 6.25 4.1667 6.9967 0 6.9967 4.1667 8.4133 0 8.4133 4.1667 9.1667 0 9.1667 4.1667 8.4967 0 8.4967 4.1667 9.25 0 9.25 4.1667 6.83 3.5 6.83 4.1667 8.4967 3.5 8.4967 4.1667 6.9133 3.5 6.9133 4.1667 8.58 3.5 8.58 4.1667" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="-0.05 1.7 0 -0.05 1.7 2.5 -0.05 1.75 0 -0.05 1.75 2.5 3.85 1.7 0 3.85 1.7 2.5 3.85 1.75 0 3.85 1.75 2.5 -0.05 4.05 0 -0.05 4.05 2.5 -0.05 4.1 0 -0.05 4.1 2.5 3.85 4.05 0 3.85 4.05 2.5 3.85 4.1 0 3.85 4.1 2.5 0 1.65 0 0 1.65 2.5 0 4.15 0 0 4.15 2.5 0.05 1.65 0 0.05 1.65 2.5 0.05 4.15 0 0.05 4.15 2.5 3.75 1.65 0 3.75 1.65 2.5 3.75 2 0 3.75 2 2.5 3.8 1.65 0 3.8 1.65 2.5 3.8 2 0 3.8 2 2.5 3.75 2.9 0 3.75 2.9 2.5 3.75 3.25 0 3.75 3.25 2.5 3.8 2.9 0 3.8 2.9 2.5 3.8 3.25 0 3.8 3.25 2.5 3.75 1.95 2.1 3.75 1.95 2.5 3.75 2.95 2.1 3.75 2.95 2.5 3.8 1.95 2.1 3.8 1.95 2.5 3.8 2.95 2.1 3.8 2.95 2.5 3.75 3.15 0 3.75 3.15 2.5 3.75 4.15 0 3.75 4.15 2.5 3.8 3.15 0 3.8 3.15 2.5 3.8 4.15 0 3.8 4.15 2.5" texcoord="0.825 0 0.825 1.25 0.85 0 0.85 1.25 2.775 0 2.775 1.25 2.8 0 2.8 1.25 2 0 2 1.25 2.025 0 2.025 1.25 3.95 0 3.95 1.25 3.975 0 3.975 1.25 0.825 0 0.825 1.25 2.075 0 2.075 1.25 0.85 0 0.85 1.25 2.1 0 2.1 1.25 2.7 0 2.7 1.25 2.875 0 2.875 1.25 2.725 0 2.725 1.25 2.9 0 2.9 1.25 3.325 0 3.325 1.25 3.5 0 3.5 1.25 3.35 0 3.35 1.25 3.525 0 3.525 1.25 2.85 1.05 2.85 1.25 3.35 1.05 3.35 1.25 2.875 1.05 2.875 1.25 3.375 1.05 3.375 1.25 3.45 0 3.45 1.25 3.95 0 3.95 1.25 3.475 0 3.475 1.25 3.975 0 3.975 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room4/walls" vertex="-0.05 4.1 0 -0.05 4.1 2.5 -0.05 4.15 0 -0.05 4.15 2.5 3.85 4.1 0 3.85 4.1 2.5 3.85 4.15 0 3.85 4.15 2.5 -0.05 6.85 0 -0.05 6.85 2.5 -0.05 6.9 0 -0.05 6.9 2.5 3.85 6.85 0 3.85 6.85 2.5 3.85 6.9 0 3.85 6.9 2.5 0 4.05 0 0 4.05 2.5 0 6.95 0 0 6.95 2.5 0.05 4.05 0 0.05 4.05 2.5 0.05 6.95 0 0.05 6.95 2.5 3.75 4.05 0 3.75 4.05 2.5 3.75 5.204 0 3.75 5.204 2.5 3.8 4.05 0 3.8 4.05 2.5 3.8 5.204 0 3.8 5.204 2.5 3.75 6.104 0 3.75 6.104 2.5 3.75 6.95 0 3.75 6.95 2.5 3.8 6.104 0 3.8 6.104 2.5 3.8 6.95 0 3.8 6.95 2.5 3.75 5.154 2.1 3.75 5.154 2.5 3.75 6.154 2.1 3.75 6.154 2.5 3.8 5.154 2.1 3.8 5.154 2.5 3.8 6.154 2.1 3.8 6.154 2.5" texcoord="2.025 0 2.025 1.25 2.05 0 2.05 1.25 3.975 0 3.975 1.25 4 0 4 1.25 3.4 0 3.4 1.25 3.425 0 3.425 1.25 5.35 0 5.35 1.25 5.375 0 5.375 1.25 2.025 0 2.025 1.25 3.475 0 3.475 1.25 2.05 0 2.05 1.25 3.5 0 3.5 1.25 3.9 0 3.9 1.25 4.477 0 4.477 1.25 3.925 0 3.925 1.25 4.502 0 4.502 1.25 4.927 0 4.927 1.25 5.35 0 5.35 1.25 4.952 0 4.952 1.25 5.375 0 5.375 1.25 4.452 1.05 4.452 1.25 4.952 1.05 4.952 1.25 4.477 1.05 4.477 1.25 4.977 1.05 4.977 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room5/walls" vertex="3.75 3.2 0 3.75 3.2 2.5 3.75 3.25 0 3.75 3.25 2.5 3.9 3.2 0 3.9 3.2 2.5 3.9 3.25 0 3.9 3.25 2.5 5.05 3.2 0 5.05 3.2 2.5 5.05 3.25 0 5.05 3.25 2.5 5.2 3.2 0 5.2 3.2 2.5 5.2 3.25 0 5.2 3.25 2.5 3.75 6.85 0 3.75 6.85 2.5 3.75 6.9 0 3.75 6.9 2.5 5.2 6.85 0 5.2 6.85 2.5 5.2 6.9 0 5.2 6.9 2.5 3.8 3.15 0 3.8 3.15 2.5 3.8 4.15 0 3.8 4.15 2.5 3.85 3.15 0 3.85 3.15 2.5 3.85 4.15 0 3.85 4.15 2.5 3.8 4.05 0 3.8 4.05 2.5 3.8 5.204 0 3.8 5.204 2.5 3.85 4.05 0 3.85 4.05 2.5 3.85 5.204 0 3.85 5.204 2.5 3.8 6.104 0 3.8 6.104 2.5 3.8 6.95 0 3.8 6.95 2.5 3.85 6.104 0 3.85 6.104 2.5 3.85 6.95 0 3.85 6.95 2.5 3.8 5.154 2.1 3.8 5.154 2.5 3.8 6.154 2.1 3.8 6.154 2.5 3.85 5.154 2.1 3.85 5.154 2.5 3.85 6.154 2.1 3.85 6.154 2.5 5.1 3.15 0 5.1 3.15 2.5 5.1 4.882 0 5.1 4.882 2.5 5.15 3.15 0 5.15 3.15 2.5 5.15 4.882 0 5.15 4.882 2.5 5.1 5.782 0 5.1 5.782 2.5 5.1 6.95 0 5.1 6.95 2.5 5.15 5.782 0 5.15 5.782 2.5 5.15 6.95 0 5.15 6.95 2.5 5.1 4.832 2.1 5.1 4.832 2.5 5.1 5.832 2.1 5.1 5.832 2.5 5.15 4.832 2.1 5.15 4.832 2.5 5.15 5.832 2.1 5.15 5.832 2.5" texcoord="3.475 0 3.475 1.25 3.5 0 3.5 1.25 3.55 0 3.55 1.25 3.575 0 3.575 1.25 4.125 0 4.125 1.25 4.15 0 4.15 1.25 4.2 0 4.2 1.25 4.225 0 4.225 1.25 5.3 0 5.3 1.25 5.325 0 5.325 1.25 6.025 0 6.025 1.25 6.05 0 6.05 1.25 3.475 0 3.475 1.25 3.975 0 3.975 1.25 3.5 0 3.5 1.25 4 0 4 1.25 3.925 0 3.925 1.25 4.502 0 4.502 1.25 3.95 0 3.95 1.25 4.527 0 4.527 1.25 4.952 0 4.952 1.25 5.375 0 5.375 1.25 4.977 0 4.977 1.25 5.4 0 5.4 1.25 4.477 1.05 4.477 1.25 4.977 1.05 4.977 1.25 4.502 1.05 4.502 1.25 5.002 1.05 5.002 1.25 4.125 0 4.125 1.25 4.991 0 4.991 1.25 4.15 0 4.15 1.25 5.016 0 5.016 1.25 5.441 0 5.441 1.25 6.025 0 6.025 1.25 5.466 0 5.466 1.25 6.05 0 6.05 1.25 4.966 1.05 4.966 1.25 5.466 1.05 5.466 1.25 4.991 1.05 4.991 1.25 5.491 1.05 5.491 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 3.85 -0.05 0 3.85 -0.05 2.5 3.85 0 0 3.85 0 2.5 3.75 -0.05 0 3.75 -0.05 2.5 3.75 0 0 3.75 0 2.5 10 -0.05 0 10 -0.05 2.5 10 0 0 10 0 2.5 -0.05 6.9 0 -0.05 6.9 2.5 -0.05 6.95 0 -0.05 6.95 2.5 3.85 6.9 0 3.85 6.9 2.5 3.85 6.95 0 3.85 6.95 2.5 3.75 6.9 0 3.75 6.9 2.5 3.75 6.95 0 3.75 6.95 2.5 5.2 6.9 0 5.2 6.9 2.5 5.2 6.95 0 5.2 6.95 2.5 5.1 6.9 0 5.1 6.9 2.5 5.1 6.95 0 5.1 6.95 2.5 10 6.9 0 10 6.9 2.5 10 6.95 0 10 6.95 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 1.75 0 -0.05 1.75 2.5 0 -0.05 0 0 -0.05 2.5 0 1.75 0 0 1.75 2.5 -0.05 1.65 0 -0.05 1.65 2.5 -0.05 4.15 0 -0.05 4.15 2.5 0 1.65 0 0 1.65 2.5 0 4.15 0 0 4.15 2.5 -0.05 4.05 0 -0.05 4.05 2.5 -0.05 6.95 0 -0.05 6.95 2.5 0 4.05 0 0 4.05 2.5 0 6.95 0 0 6.95 2.5 9.95 -0.05 0 9.95 -0.05 2.5 9.95 3.25 0 9.95 3.25 2.5 10 -0.05 0 10 -0.05 2.5 10 3.25 0 10 3.25 2.5 9.95 3.15 0 9.95 3.15 2.5 9.95 6.95 0 9.95 6.95 2.5 10 3.15 0 10 3.15 2.5 10 6.95 0 10 6.95 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="clutter/coffee_table/0/visual0" content_type="model/obj" file="meshes/coffee_table_0_visual0.obj"/>
    <mesh name="clutter/coffee_table/0/visual1" content_type="model/obj" file="meshes/coffee_table_0_visual1.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="obj/dining_table/0/visual0" content_type="model/obj" file="meshes/dining_table_1_visual0.obj"/>
    <mesh name="obj/dining_table/0/visual1" content_type="model/obj" file="meshes/dining_table_1_visual1.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/1/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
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
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/1/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="clutter/desk/0/visual0" content_type="model/obj" file="meshes/desk_0_visual0.obj"/>
    <mesh name="clutter/desk/0/visual1" content_type="model/obj" file="meshes/desk_0_visual1.obj"/>
    <mesh name="clutter/desk/0/visual2" content_type="model/obj" file="meshes/desk_0_visual2.obj"/>
    <mesh name="obj/chair/2/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/2/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/2/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="clutter/bookshelf/0/visual0" content_type="model/obj" file="meshes/bookshelf_0_visual0.obj"/>
    <mesh name="clutter/bookshelf/0/visual1" content_type="model/obj" file="meshes/bookshelf_0_visual1.obj"/>
    <mesh name="clutter/cabinet/0/visual0" content_type="model/obj" file="meshes/cabinet_0_visual0.obj"/>
    <mesh name="clutter/cabinet/0/visual1" content_type="model/obj" file="meshes/cabinet_0_visual1.obj"/>
    <mesh name="clutter/cabinet/0/visual2" content_type="model/obj" file="meshes/cabinet_0_visual2.obj"/>
    <mesh name="clutter/floor_lamp/0/visual0" content_type="model/obj" file="meshes/floor_lamp_0_visual0.obj"/>
    <mesh name="clutter/floor_lamp/0/visual1" content_type="model/obj" file="meshes/floor_lamp_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="clutter/side_table/1/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/1/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/rug/0/visual0" content_type="model/obj" file="meshes/rug_1_visual0.obj"/>
    <mesh name="clutter/rug/0/visual1" content_type="model/obj" file="meshes/rug_1_visual1.obj"/>
    <mesh name="clutter/wardrobe/0/visual0" content_type="model/obj" file="meshes/wardrobe_0_visual0.obj"/>
    <mesh name="clutter/wardrobe/0/visual1" content_type="model/obj" file="meshes/wardrobe_0_visual1.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="clutter/shelf/0/visual0" content_type="model/obj" file="meshes/shelf_0_visual0.obj"/>
    <mesh name="clutter/shelf/0/visual1" content_type="model/obj" file="meshes/shelf_0_visual1.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/0/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/clock/0/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/0/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="clutter/table_lamp/0/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/0/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/book/1/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/1/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/1/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/2/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/2/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/2/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/0/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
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
    <mesh name="obj/cup/1/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/1/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/vase/1/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/vase/2/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="5.975 4.45 0.1" pos="4.975 3.45 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="5.025 3.5 0.025" pos="4.975 3.45 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.95 0.05 1.25" pos="1.9 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="3.125 0.05 1.25" pos="6.875 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="1.95 0.05 1.25" pos="1.9 1.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="0.075 0.05 1.25" pos="3.825 3.2 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.075 0.05 1.25" pos="5.125 3.2 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.175 0.05 1.25" pos="5.275 3.2 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.175 0.05 1.25" pos="9.825 3.2 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="1.95 0.05 1.25" pos="1.9 4.1 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="1.95 0.05 1.25" pos="1.9 6.9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.725 0.05 1.25" pos="4.475 6.9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="2.45 0.05 1.25" pos="7.55 6.9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.05 0.9 1.25" pos="0 0.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 1.25 1.25" pos="0 2.9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 1.45 1.25" pos="0 5.5 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 0.224 1.25" pos="3.8 0.174 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 0.226 1.25" pos="3.8 1.524 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 0.175 1.25" pos="3.8 1.825 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 0.175 1.25" pos="3.8 3.075 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 0.5 1.25" pos="3.8 3.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 0.577 1.25" pos="3.8 4.627 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 0.423 1.25" pos="3.8 6.527 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="0.05 0.866 1.25" pos="5.15 4.016 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 0.584 1.25" pos="5.15 6.366 1.25" type="box" group="3"/>
    <geom name="struct/wall/col23" size="0.05 1.65 1.25" pos="9.95 1.6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col24" size="0.05 1.9 1.25" pos="9.95 5.05 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="3.075 1.6 0.005" pos="6.875 1.6 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-7.01661e-14 -1.24345e-14 -1.26565e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.912 0.79 0.713 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="2.4 1.85 0.005" pos="7.55 5.05 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-7.10543e-14 -5.06262e-14 -1.17684e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.926 0.883 0.83 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.9 0.85 0.005" pos="1.9 0.85 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-1.08802e-14 -5.55112e-15 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.71 0.721 0.752 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="1.9 1.2 0.005" pos="1.9 2.9 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-1.28786e-14 -2.08722e-14 -9.10383e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.847 0.922 0.854 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="1.9 1.4 0.005" pos="1.9 5.5 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room4/floor"/>
    <geom name="struct/room4/walls" pos="-1.44329e-14 -4.35207e-14 -1.02141e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.838 0.835 1" material="struct/room4/walls" mesh="struct/room4/walls"/>
    <geom name="struct/room5/floor" size="0.675 1.85 0.005" pos="4.475 5.05 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room5/floor"/>
    <geom name="struct/room5/walls" pos="-1.15463e-14 -1.42109e-14 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.96 0.915 0.89 1" material="struct/room5/walls" mesh="struct/room5/walls"/>
    <geom name="struct/exterior/walls" pos="-4.17444e-14 -2.93099e-14 -1.04361e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="4.975 3.45 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.389 0.377 0.358" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="4.975 3.45 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.389 0.377 0.358" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="5.7563 0.4975 0" quat="0.707107 0 0 0.707107">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="3.05311e-16 0 -2.16493e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.471 0.487 0.528 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="-1.94289e-16 0 -3.21965e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.297 0.411 0.314 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="4.26205e-18 0 -4.02456e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.083 0.084 0.096 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.4275 0.7364 0.265" pos="0 0 0.265" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.09 0.5764 0.1447" pos="-0.3375 0 0.6747" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.4275 0.08 0.055" pos="0 -0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.4275 0.08 0.055" pos="0 0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.7563 1.7333 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/coffee_table/0/root">
        <geom name="clutter/coffee_table/0/visual0" pos="0 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.438 0.272 0.168 1" mesh="clutter/coffee_table/0/visual0"/>
        <geom name="clutter/coffee_table/0/visual1" pos="0 0 -1.02696e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.308 0.306 0.321 1" mesh="clutter/coffee_table/0/visual1"/>
        <geom name="clutter/coffee_table/0/col0" size="0.3083 0.5578 0.015" pos="0 0 0.4006" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col1" size="0.2683 0.5178 0.01" pos="0 0 0.11" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col2" size="0.0225 0.0225 0.1928" pos="-0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col3" size="0.0225 0.0225 0.1928" pos="-0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col4" size="0.0225 0.0225 0.1928" pos="0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col5" size="0.0225 0.0225 0.1928" pos="0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.7548 0.2638 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.475 0.294 0.178 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.078 0.077 0.087 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.68 1.9073 0" quat="0 0 0 1">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.081 0.082 0.092 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.221 0.223 0.236 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.067 0.077 0.094 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.2595 0.4491 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.258 0.339 0.496 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.282 0.364 0.531 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.649 0.477 0.31 1" mesh="obj/chair/0/visual2"/>
        <geom name="obj/chair/0/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.0564 1.9295 0">
      <body name="obj/dining_table/0/root">
        <geom name="obj/dining_table/0/visual0" pos="0 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.338 0.226 0.142 1" mesh="obj/dining_table/0/visual0"/>
        <geom name="obj/dining_table/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.68 0.693 0.7 1" mesh="obj/dining_table/0/visual1"/>
        <geom name="obj/dining_table/0/col0" size="0.4945 0.0325" pos="0 0 0.727" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col1" size="0.06 0.2722" pos="0 0 0.4222" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col2" size="0.28 0.075" pos="0 0 0.075" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.1528 1.9295 0">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.629 0.565 0.455 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.668 0.592 0.485 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.861 0.731 0.58 1" mesh="obj/chair/1/visual2"/>
        <geom name="obj/chair/1/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.1919 6.4985 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.89 0.854 0.802 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.1634 6.52 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.207 0.28 0.41 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.843 0.839 0.793 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.674 0.525 0.287 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.0582 6.509 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/oven/0/root">
        <geom name="obj/oven/0/visual0" pos="-3.98986e-17 8.47033e-21 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.94 0.953 0.919 1" mesh="obj/oven/0/visual0"/>
        <geom name="obj/oven/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.217 0.214 0.233 1" mesh="obj/oven/0/visual1"/>
        <geom name="obj/oven/0/col0" size="0.31 0.2962 0.4583" pos="-0.011 0 0.4583" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.7625 6.52 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.197 0.263 0.398 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.74 0.694 0.634 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.082 0.082 0.092 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.589 0.4132 0" quat="0.707107 0 0 0.707107">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="2.77556e-16 1.13659e-17 -1.16573e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.852 0.871 0.871 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" pos="-4.23273e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.948 0.974 0.979 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/col0" size="0.2483 0.1839 0.22" pos="0.09 0 0.22" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.0975 0.205 0.2041" pos="-0.2458 0 0.5841" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.2723 0.38 0" quat="0.707107 0 0 0.707107">
      <body name="obj/sink/1/root">
        <geom name="obj/sink/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.791 0.737 0.636 1" mesh="obj/sink/1/visual0"/>
        <geom name="obj/sink/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.663 0.643 0.579 1" mesh="obj/sink/1/visual1"/>
        <geom name="obj/sink/1/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.076 0.077 0.086 1" mesh="obj/sink/1/visual2"/>
        <geom name="obj/sink/1/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/1/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.3786 2.4152 0">
      <body name="clutter/desk/0/root">
        <geom name="clutter/desk/0/visual0" pos="1.249e-16 5.0307e-17 -1.66533e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.564 0.378 0.227 1" mesh="clutter/desk/0/visual0"/>
        <geom name="clutter/desk/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.194 0.259 0.386 1" mesh="clutter/desk/0/visual1"/>
        <geom name="clutter/desk/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.077 0.076 0.085 1" mesh="clutter/desk/0/visual2"/>
        <geom name="clutter/desk/0/col0" size="0.3086 0.6539 0.015" pos="0 0 0.7495" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/desk/0/col1" size="0.2986 0.21 0.3673" pos="-0.01 0.4439 0.3673" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/desk/0/col2" size="0.2836 0.015 0.3673" pos="-0.005 -0.6389 0.3673" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/desk/0/col3" size="0.01 0.6539 0.1923" pos="-0.2786 0 0.5423" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.8494 2.4152 0" quat="0 0 0 -1">
      <body name="obj/chair/2/root">
        <geom name="obj/chair/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.575 0.249 0.209 1" mesh="obj/chair/2/visual0"/>
        <geom name="obj/chair/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.584 0.595 0.619 1" mesh="obj/chair/2/visual1"/>
        <geom name="obj/chair/2/visual2" pos="-1.38778e-16 0 -6.66134e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.294 0.295 0.312 1" mesh="obj/chair/2/visual2"/>
        <geom name="obj/chair/2/col0" size="0.2449 0.055" pos="0.0243 0 0.055" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col1" size="0.03 0.1477" pos="0.0243 0 0.2577" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col2" size="0.23 0.24 0.04" pos="0.0243 0 0.4454" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col3" size="0.03 0.22 0.2639" pos="-0.1957 0 0.7493" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col4" size="0.125 0.03 0.115" pos="-0.0007 -0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col5" size="0.125 0.03 0.115" pos="-0.0007 0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.0542 1.927 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/bookshelf/0/root">
        <geom name="clutter/bookshelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.654 0.48 0.301 1" mesh="clutter/bookshelf/0/visual0"/>
        <geom name="clutter/bookshelf/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.907 0.884 0.818 1" mesh="clutter/bookshelf/0/visual1"/>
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
    <frame pos="1.7688 3.8032 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/cabinet/0/root">
        <geom name="clutter/cabinet/0/visual0" pos="4.51028e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.84 0.712 0.574 1" mesh="clutter/cabinet/0/visual0"/>
        <geom name="clutter/cabinet/0/visual1" pos="-5.27356e-16 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.603 0.621 0.62 1" mesh="clutter/cabinet/0/visual1"/>
        <geom name="clutter/cabinet/0/visual2" pos="-1.59595e-16 4.3944e-25 -6.10623e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.717 0.736 0.756 1" mesh="clutter/cabinet/0/visual2"/>
        <geom name="clutter/cabinet/0/col0" size="0.2193 0.837 0.3458" pos="-0.0075 0 0.3458" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.275 3.825 0">
      <body name="clutter/floor_lamp/0/root">
        <geom name="clutter/floor_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.745 0.741 0.77 1" mesh="clutter/floor_lamp/0/visual0"/>
        <geom name="clutter/floor_lamp/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.881 0.849 1" mesh="clutter/floor_lamp/0/visual1"/>
        <geom name="clutter/floor_lamp/0/col0" size="0.14 0.015" pos="0 0 0.015" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/floor_lamp/0/col1" size="0.015 0.6224" pos="0 0 0.6524" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.9 5.8497 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.744 0.588 0.411 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.898 0.869 0.847 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.571 0.249 0.212 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.1519 6.6362 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/1/root">
        <geom name="clutter/side_table/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.331 0.221 0.138 1" mesh="clutter/side_table/1/visual0"/>
        <geom name="clutter/side_table/1/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.298 0.298 0.323 1" mesh="clutter/side_table/1/visual1"/>
        <geom name="clutter/side_table/1/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.9 5.8497 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/rug/0/root">
        <geom name="clutter/rug/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.654 0.577 0.472 1" mesh="clutter/rug/0/visual0"/>
        <geom name="clutter/rug/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.612 0.539 0.447 1" mesh="clutter/rug/0/visual1"/>
      </body>
    </frame>
    <frame pos="0.3687 5.1161 0">
      <body name="clutter/wardrobe/0/root">
        <geom name="clutter/wardrobe/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.673 0.492 0.308 1" mesh="clutter/wardrobe/0/visual0"/>
        <geom name="clutter/wardrobe/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.858 0.856 0.876 1" mesh="clutter/wardrobe/0/visual1"/>
        <geom name="clutter/wardrobe/0/col0" size="0.2912 0.5148 1.0424" pos="-0.0075 0 1.0424" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.5462 6.6462 0">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.586 0.245 0.191 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.315 0.515 0.229 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.0238 4.2645 0">
      <body name="clutter/shelf/0/root">
        <geom name="clutter/shelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.646 0.663 0.672 1" mesh="clutter/shelf/0/visual0"/>
        <geom name="clutter/shelf/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.774 0.599 0.424 1" mesh="clutter/shelf/0/visual1"/>
        <geom name="clutter/shelf/0/col0" size="0.1538 0.0125 0.6658" pos="0 -0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col1" size="0.1538 0.0125 0.6658" pos="0 0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col2" size="0.1538 0.4876 0.05" pos="0 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col3" size="0.1538 0.4626 0.0125" pos="0 0 0.4897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col4" size="0.1538 0.4626 0.0125" pos="0 0 0.8918" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col5" size="0.1538 0.4626 0.0125" pos="0 0 1.319" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.8224 6.5612 0">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.195 0.333 0.585 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.19 0.386 0.27 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.4185 1.7128 0.4156" quat="0.0458802 0 0 -0.998947">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.573 0.093 0.094 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.41 0.124 0.102 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.954 0.955 0.929 1" mesh="obj/book/0/visual2"/>
        <geom name="obj/book/0/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.0261 1.688 0.7595" quat="0.716133 0 0 0.697964">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.175 0.173 0.194 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.164 0.354 0.156 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.3516 1.991 0.7595" quat="0.385589 0 0 0.922671">
      <body name="obj/clock/0/root">
        <geom name="obj/clock/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.429 0.268 0.162 1" mesh="obj/clock/0/visual0"/>
        <geom name="obj/clock/0/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.967 0.95 0.912 1" mesh="obj/clock/0/visual1"/>
        <geom name="obj/clock/0/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.083 0.081 0.092 1" mesh="obj/clock/0/visual2"/>
        <geom name="obj/clock/0/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.7913 1.9541 0.7595" quat="0.896607 0 0 -0.442828">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.904 0.905 0.875 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.239 0.132 0.066 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.1793 6.6193 0.8879" quat="0.876213 0 0 0.481925">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.146 0.382 0.193 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.849 0.823 0.727 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.715 0.555 0.303 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.3396 2.7487 0.7645" quat="0.621375 0 0 0.783513">
      <body name="clutter/table_lamp/0/root">
        <geom name="clutter/table_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.193 0.335 0.582 1" mesh="clutter/table_lamp/0/visual0"/>
        <geom name="clutter/table_lamp/0/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.869 0.786 1" mesh="clutter/table_lamp/0/visual1"/>
        <geom name="clutter/table_lamp/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.083 0.085 0.093 1" mesh="clutter/table_lamp/0/visual2"/>
        <geom name="clutter/table_lamp/0/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/0/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.817 1.9476 1.4181" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/1/root">
        <geom name="obj/book/1/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.519 0.312 0.171 1" mesh="obj/book/1/visual0"/>
        <geom name="obj/book/1/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.407 0.125 0.104 1" mesh="obj/book/1/visual1"/>
        <geom name="obj/book/1/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.931 0.898 0.797 1" mesh="obj/book/1/visual2"/>
        <geom name="obj/book/1/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.0037 1.9203 1.8874" quat="0.536173 0 0 0.844108">
      <body name="obj/book/2/root">
        <geom name="obj/book/2/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.537 0.324 0.173 1" mesh="obj/book/2/visual0"/>
        <geom name="obj/book/2/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.152 0.351 0.204 1" mesh="obj/book/2/visual1"/>
        <geom name="obj/book/2/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.884 0.856 0.753 1" mesh="obj/book/2/visual2"/>
        <geom name="obj/book/2/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.041 1.9137 1.4181" quat="0.707105 0 0 -0.707108">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.675 0.363 0.234 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.308 0.521 0.225 1" mesh="obj/vase/0/visual1"/>
        <geom name="obj/vase/0/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.3084 1.9182 1.4181" quat="0.707105 0 0 0.707108">
      <body name="obj/book/3/root">
        <geom name="obj/book/3/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.145 0.191 0.305 1" mesh="obj/book/3/visual0"/>
        <geom name="obj/book/3/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.958 0.914 0.823 1" mesh="obj/book/3/visual1"/>
        <geom name="obj/book/3/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.2578 1.9323 0.07" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/4/root">
        <geom name="obj/book/4/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.302 0.169 0.101 1" mesh="obj/book/4/visual0"/>
        <geom name="obj/book/4/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.152 0.356 0.2 1" mesh="obj/book/4/visual1"/>
        <geom name="obj/book/4/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="1 1 0.968 1" mesh="obj/book/4/visual2"/>
        <geom name="obj/book/4/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.2879 1.9353 0.9687" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/5/root">
        <geom name="obj/book/5/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.732 0.587 0.426 1" mesh="obj/book/5/visual0"/>
        <geom name="obj/book/5/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.703 0.577 0.412 1" mesh="obj/book/5/visual1"/>
        <geom name="obj/book/5/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.981 0.968 0.935 1" mesh="obj/book/5/visual2"/>
        <geom name="obj/book/5/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.9313 1.9026 0.07" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/6/root">
        <geom name="obj/book/6/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.142 0.188 0.302 1" mesh="obj/book/6/visual0"/>
        <geom name="obj/book/6/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.987 0.947 0.857 1" mesh="obj/book/6/visual1"/>
        <geom name="obj/book/6/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.0605 4.04 0.1" quat="-3.67321e-06 0 0 -1">
      <body name="obj/cup/1/root">
        <geom name="obj/cup/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.957 0.961 0.926 1" mesh="obj/cup/1/visual0"/>
        <geom name="obj/cup/1/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.173 0.097 0.048 1" mesh="obj/cup/1/visual1"/>
        <geom name="obj/cup/1/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.0558 4.4969 0.9043">
      <body name="obj/vase/1/root">
        <geom name="obj/vase/1/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.311 0.466 0.391 1" mesh="obj/vase/1/visual0"/>
        <geom name="obj/vase/1/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.0245 4.2287 0.9043" quat="-3.67321e-06 0 0 -1">
      <body name="obj/vase/2/root">
        <geom name="obj/vase/2/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.301 0.458 0.38 1" mesh="obj/vase/2/visual0"/>
        <geom name="obj/vase/2/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
