<mujoco model="Carrow">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.358 0.358 0.358" diffuse="0.309 0.309 0.309" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="clutter/rug/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/oven/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/counter/1/main"/>
    <default class="clutter/cabinet/0/main"/>
    <default class="obj/dining_table/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="obj/chair/2/main"/>
    <default class="obj/chair/3/main"/>
    <default class="obj/chair/4/main"/>
    <default class="obj/chair/5/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/1/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/1/main"/>
    <default class="clutter/side_table/2/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/bed/1/main"/>
    <default class="clutter/side_table/3/main"/>
    <default class="clutter/side_table/4/main"/>
    <default class="clutter/shelf/0/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="obj/bottle/1/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/bottle/2/main"/>
    <default class="obj/cup/1/main"/>
    <default class="obj/bottle/3/main"/>
    <default class="clutter/table_lamp/0/main"/>
    <default class="obj/book/0/main"/>
    <default class="clutter/table_lamp/1/main"/>
    <default class="obj/book/1/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/cup/2/main"/>
    <default class="obj/book/2/main"/>
    <default class="obj/book/3/main"/>
    <default class="obj/book/4/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="carpet_0" file="carpet_0.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_0" file="tiles_0.png"/>
    <texture type="2d" colorspace="linear" name="wood_1" file="wood_1.png"/>
    <texture type="2d" colorspace="linear" name="tiles_1" file="tiles_1.png"/>
    <material name="struct/room0/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.799 0.764 0.707 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.714 0.767 0.845 1"/>
    <material name="struct/room1/floor" texture="tiles_0" texrepeat="0.833333 0.833333" texuniform="true" specular="0.1" shininess="0.2" rgba="0.416 0.433 0.466 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.928 0.808 0.71 1"/>
    <material name="struct/room2/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.494 0.37 0.262 1"/>
    <material name="struct/room2/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.963 0.971 0.942 1"/>
    <material name="struct/room3/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.429 0.428 0.454 1"/>
    <material name="struct/room3/walls" texture="tiles_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.875 0.843 0.757 1"/>
    <material name="struct/room4/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.641 0.444 0.3 1"/>
    <material name="struct/room4/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.863 0.841 0.94 1"/>
    <material name="struct/room5/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.812 0.749 0.702 1"/>
    <material name="struct/room5/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.804 0.891 0.932 1"/>
    <material name="struct/room6/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.836 0.704 0.467 1"/>
    <material name="struct/room6/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.916 0.868 0.765 1"/>
    <mesh name="struct/room0/walls" vertex="-0.05 6.8 0 -0.05 6.8 2.5 -0.05 6.85 0 -0.05 6.85 2.5 1.395 6.8 0 1.395 6.8 2.5 1.395 6.85 0 1.395 6.85 2.5 2.295 6.8 0 2.295 6.8 2.5 2.295 6.85 0 2.295 6.85 2.5 3.7 6.8 0 3.7 6.8 2.5 3.7 6.85 0 3.7 6.85 2.5 1.345 6.8 2.1 1.345 6.8 2.5 1.345 6.85 2.1 1.345 6.85 2.5 2.345 6.8 2.1 2.345 6.8 2.5 2.345 6.85 2.1 2.345 6.85 2.5 3.6 6.8 0 3.6 6.8 2.5 3.6 6.85 0 3.6 6.85 2.5 3.75 6.8 0 3.75 6.8 2.5 3.75 6.85 0 3.75 6.85 2.5 4.95 6.8 0 4.95 6.8 2.5 4.95 6.85 0 4.95 6.85 2.5 5.1 6.8 0 5.1 6.8 2.5 5.1 6.85 0 5.1 6.85 2.5 -0.05 10.2 0 -0.05 10.2 2.5 -0.05 10.25 0 -0.05 10.25 2.5 5.1 10.2 0 5.1 10.2 2.5 5.1 10.25 0 5.1 10.25 2.5 0 6.75 0 0 6.75 2.5 0 10.3 0 0 10.3 2.5 0.05 6.75 0 0.05 6.75 2.5 0.05 10.3 0 0.05 10.3 2.5 5 6.75 0 5 6.75 2.5 5 7.288 0 5 7.288 2.5 5.05 6.75 0 5.05 6.75 2.5 5.05 7.288 0 5.05 7.288 2.5 5 8.188 0 5 8.188 2.5 5 8.6 0 5 8.6 2.5 5.05 8.188 0 5.05 8.188 2.5 5.05 8.6 0 5.05 8.6 2.5 5 7.238 2.1 5 7.238 2.5 5 8.238 2.1 5 8.238 2.5 5.05 7.238 2.1 5.05 7.238 2.5 5.05 8.238 2.1 5.05 8.238 2.5 5 8.5 0 5 8.5 2.5 5 8.905 0 5 8.905 2.5 5.05 8.5 0 5.05 8.5 2.5 5.05 8.905 0 5.05 8.905 2.5 5 9.805 0 5 9.805 2.5 5 10.3 0 5 10.3 2.5 5.05 9.805 0 5.05 9.805 2.5 5.05 10.3 0 5.05 10.3 2.5 5 8.855 2.1 5 8.855 2.5 5 9.855 2.1 5 9.855 2.5 5.05 8.855 2.1 5.05 8.855 2.5 5.05 9.855 2.1 5.05 9.855 2.5" texcoord="3.375 0 3.375 1.25 3.4 0 3.4 1.25 4.0975 0 4.0975 1.25 4.1225 0 4.1225 1.25 4.5475 0 4.5475 1.25 4.5725 0 4.5725 1.25 5.25 0 5.25 1.25 5.275 0 5.275 1.25 4.0725 1.05 4.0725 1.25 4.0975 1.05 4.0975 1.25 4.5725 1.05 4.5725 1.25 4.5975 1.05 4.5975 1.25 5.2 0 5.2 1.25 5.225 0 5.225 1.25 5.275 0 5.275 1.25 5.3 0 5.3 1.25 5.875 0 5.875 1.25 5.9 0 5.9 1.25 5.95 0 5.95 1.25 5.975 0 5.975 1.25 5.075 0 5.075 1.25 5.1 0 5.1 1.25 7.65 0 7.65 1.25 7.675 0 7.675 1.25 3.375 0 3.375 1.25 5.15 0 5.15 1.25 3.4 0 3.4 1.25 5.175 0 5.175 1.25 5.875 0 5.875 1.25 6.144 0 6.144 1.25 5.9 0 5.9 1.25 6.169 0 6.169 1.25 6.594 0 6.594 1.25 6.8 0 6.8 1.25 6.619 0 6.619 1.25 6.825 0 6.825 1.25 6.119 1.05 6.119 1.25 6.619 1.05 6.619 1.25 6.144 1.05 6.144 1.25 6.644 1.05 6.644 1.25 6.75 0 6.75 1.25 6.9525 0 6.9525 1.25 6.775 0 6.775 1.25 6.9775 0 6.9775 1.25 7.4025 0 7.4025 1.25 7.65 0 7.65 1.25 7.4275 0 7.4275 1.25 7.675 0 7.675 1.25 6.9275 1.05 6.9275 1.25 7.4275 1.05 7.4275 1.25 6.9525 1.05 6.9525 1.25 7.4525 1.05 7.4525 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102"/>
    <mesh name="struct/room1/walls" vertex="-0.05 3.3 0 -0.05 3.3 2.5 -0.05 3.35 0 -0.05 3.35 2.5 3.7 3.3 0 3.7 3.3 2.5 3.7 3.35 0 3.7 3.35 2.5 -0.05 6.75 0 -0.05 6.75 2.5 -0.05 6.8 0 -0.05 6.8 2.5 1.395 6.75 0 1.395 6.75 2.5 1.395 6.8 0 1.395 6.8 2.5 2.295 6.75 0 2.295 6.75 2.5 2.295 6.8 0 2.295 6.8 2.5 3.7 6.75 0 3.7 6.75 2.5 3.7 6.8 0 3.7 6.8 2.5 1.345 6.75 2.1 1.345 6.75 2.5 1.345 6.8 2.1 1.345 6.8 2.5 2.345 6.75 2.1 2.345 6.75 2.5 2.345 6.8 2.1 2.345 6.8 2.5 0 3.25 0 0 3.25 2.5 0 6.85 0 0 6.85 2.5 0.05 3.25 0 0.05 3.25 2.5 0.05 6.85 0 0.05 6.85 2.5 3.6 3.25 0 3.6 3.25 2.5 3.6 3.965 0 3.6 3.965 2.5 3.65 3.25 0 3.65 3.25 2.5 3.65 3.965 0 3.65 3.965 2.5 3.6 4.865 0 3.6 4.865 2.5 3.6 6.85 0 3.6 6.85 2.5 3.65 4.865 0 3.65 4.865 2.5 3.65 6.85 0 3.65 6.85 2.5 3.6 3.915 2.1 3.6 3.915 2.5 3.6 4.915 2.1 3.6 4.915 2.5 3.65 3.915 2.1 3.65 3.915 2.5 3.65 4.915 2.1 3.65 4.915 2.5" texcoord="1.625 0 1.625 1.25 1.65 0 1.65 1.25 3.5 0 3.5 1.25 3.525 0 3.525 1.25 3.35 0 3.35 1.25 3.375 0 3.375 1.25 4.0725 0 4.0725 1.25 4.0975 0 4.0975 1.25 4.5225 0 4.5225 1.25 4.5475 0 4.5475 1.25 5.225 0 5.225 1.25 5.25 0 5.25 1.25 4.0475 1.05 4.0475 1.25 4.0725 1.05 4.0725 1.25 4.5475 1.05 4.5475 1.25 4.5725 1.05 4.5725 1.25 1.625 0 1.625 1.25 3.425 0 3.425 1.25 1.65 0 1.65 1.25 3.45 0 3.45 1.25 3.425 0 3.425 1.25 3.7825 0 3.7825 1.25 3.45 0 3.45 1.25 3.8075 0 3.8075 1.25 4.2325 0 4.2325 1.25 5.225 0 5.225 1.25 4.2575 0 4.2575 1.25 5.25 0 5.25 1.25 3.7575 1.05 3.7575 1.25 4.2575 1.05 4.2575 1.25 3.7825 1.05 3.7825 1.25 4.2825 1.05 4.2825 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room2/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 3.7 0 0 3.7 0 2.5 3.7 0.05 0 3.7 0.05 2.5 -0.05 3.25 0 -0.05 3.25 2.5 -0.05 3.3 0 -0.05 3.3 2.5 3.7 3.25 0 3.7 3.25 2.5 3.7 3.3 0 3.7 3.3 2.5 0 -0.05 0 0 -0.05 2.5 0 3.35 0 0 3.35 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 3.35 0 0.05 3.35 2.5 3.6 -0.05 0 3.6 -0.05 2.5 3.6 0.624 0 3.6 0.624 2.5 3.65 -0.05 0 3.65 -0.05 2.5 3.65 0.624 0 3.65 0.624 2.5 3.6 1.524 0 3.6 1.524 2.5 3.6 3.35 0 3.6 3.35 2.5 3.65 1.524 0 3.65 1.524 2.5 3.65 3.35 0 3.65 3.35 2.5 3.6 0.574 2.1 3.6 0.574 2.5 3.6 1.574 2.1 3.6 1.574 2.5 3.65 0.574 2.1 3.65 0.574 2.5 3.65 1.574 2.1 3.65 1.574 2.5" texcoord="-0.025 0 -0.025 1.25 0 0 0 1.25 1.85 0 1.85 1.25 1.875 0 1.875 1.25 1.6 0 1.6 1.25 1.625 0 1.625 1.25 3.475 0 3.475 1.25 3.5 0 3.5 1.25 -0.025 0 -0.025 1.25 1.675 0 1.675 1.25 0 0 0 1.25 1.7 0 1.7 1.25 1.775 0 1.775 1.25 2.112 0 2.112 1.25 1.8 0 1.8 1.25 2.137 0 2.137 1.25 2.562 0 2.562 1.25 3.475 0 3.475 1.25 2.587 0 2.587 1.25 3.5 0 3.5 1.25 2.087 1.05 2.087 1.25 2.587 1.05 2.587 1.25 2.112 1.05 2.112 1.25 2.612 1.05 2.612 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="5 8.55 0 5 8.55 2.5 5 8.6 0 5 8.6 2.5 8.65 8.55 0 8.65 8.55 2.5 8.65 8.6 0 8.65 8.6 2.5 5 10.2 0 5 10.2 2.5 5 10.25 0 5 10.25 2.5 8.65 10.2 0 8.65 10.2 2.5 8.65 10.25 0 8.65 10.25 2.5 5.05 8.5 0 5.05 8.5 2.5 5.05 8.905 0 5.05 8.905 2.5 5.1 8.5 0 5.1 8.5 2.5 5.1 8.905 0 5.1 8.905 2.5 5.05 9.805 0 5.05 9.805 2.5 5.05 10.3 0 5.05 10.3 2.5 5.1 9.805 0 5.1 9.805 2.5 5.1 10.3 0 5.1 10.3 2.5 5.05 8.855 2.1 5.05 8.855 2.5 5.05 9.855 2.1 5.05 9.855 2.5 5.1 8.855 2.1 5.1 8.855 2.5 5.1 9.855 2.1 5.1 9.855 2.5 8.55 8.5 0 8.55 8.5 2.5 8.55 10.3 0 8.55 10.3 2.5 8.6 8.5 0 8.6 8.5 2.5 8.6 10.3 0 8.6 10.3 2.5" texcoord="22.5833 0 22.5833 4.1667 22.6667 0 22.6667 4.1667 28.6667 0 28.6667 4.1667 28.75 0 28.75 4.1667 25.3333 0 25.3333 4.1667 25.4167 0 25.4167 4.1667 31.4167 0 31.4167 4.1667 31.5 0 31.5 4.1667 22.5833 0 22.5833 4.1667 23.2583 0 23.2583 4.1667 22.6667 0 22.6667 4.1667 23.3417 0 23.3417 4.1667 24.7583 0 24.7583 4.1667 25.5833 0 25.5833 4.1667 24.8417 0 24.8417 4.1667 25.6667 0 25.6667 4.1667 23.175 3.5 23.175 4.1667 24.8417 3.5 24.8417 4.1667 23.2583 3.5 23.2583 4.1667 24.925 3.5 24.925 4.1667 28.4167 0 28.4167 4.1667 31.4167 0 31.4167 4.1667 28.5 0 28.5 4.1667 31.5 0 31.5 4.1667" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room4/walls" vertex="5 5.75 0 5 5.75 2.5 5 5.8 0 5 5.8 2.5 8.65 5.75 0 8.65 5.75 2.5 8.65 5.8 0 8.65 5.8 2.5 5 8.5 0 5 8.5 2.5 5 8.55 0 5 8.55 2.5 8.65 8.5 0 8.65 8.5 2.5 8.65 8.55 0 8.65 8.55 2.5 5.05 5.7 0 5.05 5.7 2.5 5.05 6.85 0 5.05 6.85 2.5 5.1 5.7 0 5.1 5.7 2.5 5.1 6.85 0 5.1 6.85 2.5 5.05 6.75 0 5.05 6.75 2.5 5.05 7.288 0 5.05 7.288 2.5 5.1 6.75 0 5.1 6.75 2.5 5.1 7.288 0 5.1 7.288 2.5 5.05 8.188 0 5.05 8.188 2.5 5.05 8.6 0 5.05 8.6 2.5 5.1 8.188 0 5.1 8.188 2.5 5.1 8.6 0 5.1 8.6 2.5 5.05 7.238 2.1 5.05 7.238 2.5 5.05 8.238 2.1 5.05 8.238 2.5 5.1 7.238 2.1 5.1 7.238 2.5 5.1 8.238 2.1 5.1 8.238 2.5 8.55 5.7 0 8.55 5.7 2.5 8.55 8.6 0 8.55 8.6 2.5 8.6 5.7 0 8.6 5.7 2.5 8.6 8.6 0 8.6 8.6 2.5" texcoord="5.375 0 5.375 1.25 5.4 0 5.4 1.25 7.2 0 7.2 1.25 7.225 0 7.225 1.25 6.75 0 6.75 1.25 6.775 0 6.775 1.25 8.575 0 8.575 1.25 8.6 0 8.6 1.25 5.375 0 5.375 1.25 5.95 0 5.95 1.25 5.4 0 5.4 1.25 5.975 0 5.975 1.25 5.9 0 5.9 1.25 6.169 0 6.169 1.25 5.925 0 5.925 1.25 6.194 0 6.194 1.25 6.619 0 6.619 1.25 6.825 0 6.825 1.25 6.644 0 6.644 1.25 6.85 0 6.85 1.25 6.144 1.05 6.144 1.25 6.644 1.05 6.644 1.25 6.169 1.05 6.169 1.25 6.669 1.05 6.669 1.25 7.125 0 7.125 1.25 8.575 0 8.575 1.25 7.15 0 7.15 1.25 8.6 0 8.6 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room5/walls" vertex="5 1.65 0 5 1.65 2.5 5 1.7 0 5 1.7 2.5 8.65 1.65 0 8.65 1.65 2.5 8.65 1.7 0 8.65 1.7 2.5 5 5.7 0 5 5.7 2.5 5 5.75 0 5 5.75 2.5 8.65 5.7 0 8.65 5.7 2.5 8.65 5.75 0 8.65 5.75 2.5 5.05 1.6 0 5.05 1.6 2.5 5.05 4.073 0 5.05 4.073 2.5 5.1 1.6 0 5.1 1.6 2.5 5.1 4.073 0 5.1 4.073 2.5 5.05 4.973 0 5.05 4.973 2.5 5.05 5.8 0 5.05 5.8 2.5 5.1 4.973 0 5.1 4.973 2.5 5.1 5.8 0 5.1 5.8 2.5 5.05 4.023 2.1 5.05 4.023 2.5 5.05 5.023 2.1 5.05 5.023 2.5 5.1 4.023 2.1 5.1 4.023 2.5 5.1 5.023 2.1 5.1 5.023 2.5 8.55 1.6 0 8.55 1.6 2.5 8.55 5.8 0 8.55 5.8 2.5 8.6 1.6 0 8.6 1.6 2.5 8.6 5.8 0 8.6 5.8 2.5" texcoord="3.325 0 3.325 1.25 3.35 0 3.35 1.25 5.15 0 5.15 1.25 5.175 0 5.175 1.25 5.35 0 5.35 1.25 5.375 0 5.375 1.25 7.175 0 7.175 1.25 7.2 0 7.2 1.25 3.325 0 3.325 1.25 4.5615 0 4.5615 1.25 3.35 0 3.35 1.25 4.5865 0 4.5865 1.25 5.0115 0 5.0115 1.25 5.425 0 5.425 1.25 5.0365 0 5.0365 1.25 5.45 0 5.45 1.25 4.5365 1.05 4.5365 1.25 5.0365 1.05 5.0365 1.25 4.5615 1.05 4.5615 1.25 5.0615 1.05 5.0615 1.25 5.075 0 5.075 1.25 7.175 0 7.175 1.25 5.1 0 5.1 1.25 7.2 0 7.2 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room6/walls" vertex="3.6 0 0 3.6 0 2.5 3.6 0.05 0 3.6 0.05 2.5 5.1 0 0 5.1 0 2.5 5.1 0.05 0 5.1 0.05 2.5 3.6 6.75 0 3.6 6.75 2.5 3.6 6.8 0 3.6 6.8 2.5 3.75 6.75 0 3.75 6.75 2.5 3.75 6.8 0 3.75 6.8 2.5 4.95 6.75 0 4.95 6.75 2.5 4.95 6.8 0 4.95 6.8 2.5 5.1 6.75 0 5.1 6.75 2.5 5.1 6.8 0 5.1 6.8 2.5 3.65 -0.05 0 3.65 -0.05 2.5 3.65 0.624 0 3.65 0.624 2.5 3.7 -0.05 0 3.7 -0.05 2.5 3.7 0.624 0 3.7 0.624 2.5 3.65 1.524 0 3.65 1.524 2.5 3.65 3.35 0 3.65 3.35 2.5 3.7 1.524 0 3.7 1.524 2.5 3.7 3.35 0 3.7 3.35 2.5 3.65 0.574 2.1 3.65 0.574 2.5 3.65 1.574 2.1 3.65 1.574 2.5 3.7 0.574 2.1 3.7 0.574 2.5 3.7 1.574 2.1 3.7 1.574 2.5 3.65 3.25 0 3.65 3.25 2.5 3.65 3.965 0 3.65 3.965 2.5 3.7 3.25 0 3.7 3.25 2.5 3.7 3.965 0 3.7 3.965 2.5 3.65 4.865 0 3.65 4.865 2.5 3.65 6.85 0 3.65 6.85 2.5 3.7 4.865 0 3.7 4.865 2.5 3.7 6.85 0 3.7 6.85 2.5 3.65 3.915 2.1 3.65 3.915 2.5 3.65 4.915 2.1 3.65 4.915 2.5 3.7 3.915 2.1 3.7 3.915 2.5 3.7 4.915 2.1 3.7 4.915 2.5 5 -0.05 0 5 -0.05 2.5 5 1.7 0 5 1.7 2.5 5.05 -0.05 0 5.05 -0.05 2.5 5.05 1.7 0 5.05 1.7 2.5 5 1.6 0 5 1.6 2.5 5 4.073 0 5 4.073 2.5 5.05 1.6 0 5.05 1.6 2.5 5.05 4.073 0 5.05 4.073 2.5 5 4.973 0 5 4.973 2.5 5 5.8 0 5 5.8 2.5 5.05 4.973 0 5.05 4.973 2.5 5.05 5.8 0 5.05 5.8 2.5 5 4.023 2.1 5 4.023 2.5 5 5.023 2.1 5 5.023 2.5 5.05 4.023 2.1 5.05 4.023 2.5 5.05 5.023 2.1 5.05 5.023 2.5 5 5.7 0 5 5.7 2.5 5 6.85 0 5 6.85 2.5 5.05 5.7 0 5.05 5.7 2.5 5.05 6.85 0 5.05 6.85 2.5" texcoord="1.8 0 1.8 1.25 1.825 0 1.825 1.25 2.55 0 2.55 1.25 2.575 0 2.575 1.25 5.175 0 5.175 1.25 5.2 0 5.2 1.25 5.25 0 5.25 1.25 5.275 0 5.275 1.25 5.85 0 5.85 1.25 5.875 0 5.875 1.25 5.925 0 5.925 1.25 5.95 0 5.95 1.25 1.8 0 1.8 1.25 2.137 0 2.137 1.25 1.825 0 1.825 1.25 2.162 0 2.162 1.25 2.587 0 2.587 1.25 3.5 0 3.5 1.25 2.612 0 2.612 1.25 3.525 0 3.525 1.25 2.112 1.05 2.112 1.25 2.612 1.05 2.612 1.25 2.137 1.05 2.137 1.25 2.637 1.05 2.637 1.25 3.45 0 3.45 1.25 3.8075 0 3.8075 1.25 3.475 0 3.475 1.25 3.8325 0 3.8325 1.25 4.2575 0 4.2575 1.25 5.25 0 5.25 1.25 4.2825 0 4.2825 1.25 5.275 0 5.275 1.25 3.7825 1.05 3.7825 1.25 4.2825 1.05 4.2825 1.25 3.8075 1.05 3.8075 1.25 4.3075 1.05 4.3075 1.25 2.475 0 2.475 1.25 3.35 0 3.35 1.25 2.5 0 2.5 1.25 3.375 0 3.375 1.25 3.3 0 3.3 1.25 4.5365 0 4.5365 1.25 3.325 0 3.325 1.25 4.5615 0 4.5615 1.25 4.9865 0 4.9865 1.25 5.4 0 5.4 1.25 5.0115 0 5.0115 1.25 5.425 0 5.425 1.25 4.5115 1.05 4.5115 1.25 5.0115 1.05 5.0115 1.25 4.5365 1.05 4.5365 1.25 5.0365 1.05 5.0365 1.25 5.35 0 5.35 1.25 5.925 0 5.925 1.25 5.375 0 5.375 1.25 5.95 0 5.95 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102 105 107 104 108 105 104 104 107 106 106 108 104 105 111 107 109 105 108 109 111 105 107 111 106 110 108 106 106 111 110 110 109 108 111 109 110"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 3.7 -0.05 0 3.7 -0.05 2.5 3.7 0 0 3.7 0 2.5 3.6 -0.05 0 3.6 -0.05 2.5 3.6 0 0 3.6 0 2.5 5.1 -0.05 0 5.1 -0.05 2.5 5.1 0 0 5.1 0 2.5 5 1.6 0 5 1.6 2.5 5 1.65 0 5 1.65 2.5 8.65 1.6 0 8.65 1.6 2.5 8.65 1.65 0 8.65 1.65 2.5 -0.05 10.25 0 -0.05 10.25 2.5 -0.05 10.3 0 -0.05 10.3 2.5 5.1 10.25 0 5.1 10.25 2.5 5.1 10.3 0 5.1 10.3 2.5 5 10.25 0 5 10.25 2.5 5 10.3 0 5 10.3 2.5 8.65 10.25 0 8.65 10.25 2.5 8.65 10.3 0 8.65 10.3 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 3.35 0 -0.05 3.35 2.5 0 -0.05 0 0 -0.05 2.5 0 3.35 0 0 3.35 2.5 -0.05 3.25 0 -0.05 3.25 2.5 -0.05 6.85 0 -0.05 6.85 2.5 0 3.25 0 0 3.25 2.5 0 6.85 0 0 6.85 2.5 -0.05 6.75 0 -0.05 6.75 2.5 -0.05 10.3 0 -0.05 10.3 2.5 0 6.75 0 0 6.75 2.5 0 10.3 0 0 10.3 2.5 5.05 -0.05 0 5.05 -0.05 2.5 5.05 1.7 0 5.05 1.7 2.5 5.1 -0.05 0 5.1 -0.05 2.5 5.1 1.7 0 5.1 1.7 2.5 8.6 1.6 0 8.6 1.6 2.5 8.6 5.8 0 8.6 5.8 2.5 8.65 1.6 0 8.65 1.6 2.5 8.65 5.8 0 8.65 5.8 2.5 8.6 5.7 0 8.6 5.7 2.5 8.6 8.6 0 8.6 8.6 2.5 8.65 5.7 0 8.65 5.7 2.5 8.65 8.6 0 8.65 8.6 2.5 8.6 8.5 0 8.6 8.5 2.5 8.6 10.3 0 8.6 10.3 2.5 8.65 8.5 0 8.65 8.5 2.5 8.65 10.3 0 8.65 10.3 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="clutter/rug/0/visual0" content_type="model/obj" file="meshes/rug_1_visual0.obj"/>
    <mesh name="clutter/rug/0/visual1" content_type="model/obj" file="meshes/rug_1_visual1.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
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
    <mesh name="clutter/cabinet/0/visual0" content_type="model/obj" file="meshes/cabinet_1_visual0.obj"/>
    <mesh name="clutter/cabinet/0/visual1" content_type="model/obj" file="meshes/cabinet_1_visual1.obj"/>
    <mesh name="obj/dining_table/0/visual0" content_type="model/obj" file="meshes/dining_table_0_visual0.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/2/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/2/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/3/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/3/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/4/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/4/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/5/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/5/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/1/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/1/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/side_table/1/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/1/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/side_table/2/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/2/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/side_table/3/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/3/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/side_table/4/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/4/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/shelf/0/visual0" content_type="model/obj" file="meshes/shelf_0_visual0.obj"/>
    <mesh name="clutter/shelf/0/visual1" content_type="model/obj" file="meshes/shelf_0_visual1.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/bottle/1/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/1/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/1/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/bottle/2/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/2/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/2/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/cup/1/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/1/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/bottle/3/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/3/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/3/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="clutter/table_lamp/0/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/0/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/0/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="clutter/table_lamp/1/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/1/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/1/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/book/1/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/1/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/1/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/0/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/cup/2/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/2/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/book/2/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/2/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/2/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/3/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/3/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/3/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/4/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/4/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="5.3 6.125 0.1" pos="4.3 5.125 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="4.35 5.175 0.025" pos="4.3 5.125 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.875 0.05 1.25" pos="1.825 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="0.75 0.05 1.25" pos="4.35 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="1.825 0.05 1.25" pos="6.825 1.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="1.875 0.05 1.25" pos="1.825 3.3 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="1.825 0.05 1.25" pos="6.825 5.75 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.7225 0.05 1.25" pos="0.6725 6.8 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.7025 0.05 1.25" pos="2.9975 6.8 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.075 0.05 1.25" pos="3.675 6.8 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.075 0.05 1.25" pos="5.025 6.8 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="1.825 0.05 1.25" pos="6.825 8.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="2.575 0.05 1.25" pos="2.525 10.25 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="1.825 0.05 1.25" pos="6.825 10.25 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 1.7 1.25" pos="0 1.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 1.8 1.25" pos="0 5.05 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 1.775 1.25" pos="0 8.525 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 0.337 1.25" pos="3.65 0.287 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 0.913 1.25" pos="3.65 2.437 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 0.3575 1.25" pos="3.65 3.6075 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 0.9925 1.25" pos="3.65 5.8575 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 0.875 1.25" pos="5.05 0.825 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 1.2365 1.25" pos="5.05 2.8365 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="0.05 0.4135 1.25" pos="5.05 5.3865 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 0.575 1.25" pos="5.05 6.275 1.25" type="box" group="3"/>
    <geom name="struct/wall/col23" size="0.05 0.269 1.25" pos="5.05 7.019 1.25" type="box" group="3"/>
    <geom name="struct/wall/col24" size="0.05 0.206 1.25" pos="5.05 8.394 1.25" type="box" group="3"/>
    <geom name="struct/wall/col25" size="0.05 0.2025 1.25" pos="5.05 8.7025 1.25" type="box" group="3"/>
    <geom name="struct/wall/col26" size="0.05 0.2475 1.25" pos="5.05 10.0525 1.25" type="box" group="3"/>
    <geom name="struct/wall/col27" size="0.05 2.1 1.25" pos="8.6 3.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col28" size="0.05 1.45 1.25" pos="8.6 7.15 1.25" type="box" group="3"/>
    <geom name="struct/wall/col29" size="0.05 0.9 1.25" pos="8.6 9.4 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="2.525 1.725 0.005" pos="2.525 8.525 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-1.90958e-14 -7.28306e-14 -1.08802e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.714 0.767 0.845 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.825 1.75 0.005" pos="1.825 5.05 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-1.73195e-14 -4.88498e-14 -1.24345e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.928 0.808 0.71 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.825 1.65 0.005" pos="1.825 1.65 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-1.4877e-14 -1.39888e-14 -1.06581e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.963 0.971 0.942 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="1.775 0.85 0.005" pos="6.825 9.4 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-4.26326e-14 -5.86198e-14 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.875 0.843 0.757 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="1.775 1.4 0.005" pos="6.825 7.15 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room4/floor"/>
    <geom name="struct/room4/walls" pos="-6.39488e-14 -6.66134e-14 -1.17684e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.863 0.841 0.94 1" material="struct/room4/walls" mesh="struct/room4/walls"/>
    <geom name="struct/room5/floor" size="1.775 2.05 0.005" pos="6.825 3.7 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room5/floor"/>
    <geom name="struct/room5/walls" pos="-3.9968e-14 -2.13163e-14 -7.77156e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.804 0.891 0.932 1" material="struct/room5/walls" mesh="struct/room5/walls"/>
    <geom name="struct/room6/floor" size="0.7 3.4 0.005" pos="4.35 3.4 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room6/floor"/>
    <geom name="struct/room6/walls" pos="-1.77636e-14 -1.11022e-14 -5.10703e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.916 0.868 0.765 1" material="struct/room6/walls" mesh="struct/room6/walls"/>
    <geom name="struct/exterior/walls" pos="-2.57572e-14 -3.37508e-14 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="4.3 5.125 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.453 0.453 0.453" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="4.3 5.125 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.453 0.453 0.453" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="0.4975 7.9932 0">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="3.05311e-16 0 -2.16493e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.301 0.43 0.323 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="-1.94289e-16 0 -3.21965e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.675 0.612 0.531 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="4.26205e-18 0 -4.02456e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.311 0.312 0.332 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.4275 0.7364 0.265" pos="0 0 0.265" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.09 0.5764 0.1447" pos="-0.3375 0 0.6747" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.4275 0.08 0.055" pos="0 -0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.4275 0.08 0.055" pos="0 0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.4809 8.2077 0">
      <body name="clutter/rug/0/root">
        <geom name="clutter/rug/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.726 0.657 0.561 1" mesh="clutter/rug/0/visual0"/>
        <geom name="clutter/rug/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.623 0.557 0.457 1" mesh="clutter/rug/0/visual1"/>
      </body>
    </frame>
    <frame pos="0.2638 8.9917 0">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.345 0.229 0.144 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.287 0.29 0.307 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.8536 9.9637 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.574 0.391 0.229 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.575 0.58 0.605 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.095 0.103 0.141 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.7451 9.8009 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.58 0.253 0.214 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.619 0.27 0.221 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.561 0.375 0.222 1" mesh="obj/chair/0/visual2"/>
        <geom name="obj/chair/0/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.952 7.0976 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.204 0.355 0.61 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.278 0.465 0.207 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.4015 3.7466 0">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.122 0.122 0.131 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.209 0.21 0.231 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.38 4.7181 0">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.196 0.266 0.396 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.189 0.19 0.202 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.699 0.555 0.303 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.391 5.6129 0">
      <body name="obj/oven/0/root">
        <geom name="obj/oven/0/visual0" pos="-3.98986e-17 8.47033e-21 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.727 0.723 0.746 1" mesh="obj/oven/0/visual0"/>
        <geom name="obj/oven/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.208 0.232 1" mesh="obj/oven/0/visual1"/>
        <geom name="obj/oven/0/col0" size="0.31 0.2962 0.4583" pos="-0.011 0 0.4583" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.38 6.3172 0">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.21 0.289 0.423 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.415 0.398 0.37 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.821 0.833 0.862 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.9915 3.68 0" quat="0.707107 0 0 0.707107">
      <body name="obj/counter/1/root">
        <geom name="obj/counter/1/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.193 0.253 0.379 1" mesh="obj/counter/1/visual0"/>
        <geom name="obj/counter/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.832 0.827 0.789 1" mesh="obj/counter/1/visual1"/>
        <geom name="obj/counter/1/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.314 0.313 0.334 1" mesh="obj/counter/1/visual2"/>
        <geom name="obj/counter/1/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.8876 3.5427 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/cabinet/0/root">
        <geom name="clutter/cabinet/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.821 0.758 0.649 1" mesh="clutter/cabinet/0/visual0"/>
        <geom name="clutter/cabinet/0/visual1" pos="-4.16334e-16 -6.38378e-16 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.795 0.81 0.837 1" mesh="clutter/cabinet/0/visual1"/>
        <geom name="clutter/cabinet/0/col0" size="0.1602 0.2975 0.9028" pos="-0.0125 0 0.9028" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.6772 1.6573 0" quat="0.707107 0 0 0.707107">
      <body name="obj/dining_table/0/root">
        <geom name="obj/dining_table/0/visual0" pos="0 0 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.325 0.214 0.139 1" mesh="obj/dining_table/0/visual0"/>
        <geom name="obj/dining_table/0/col0" size="0.4399 0.6821 0.0575" pos="0 0 0.6732" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col1" size="0.03 0.03 0.3078" pos="-0.3699 -0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col2" size="0.03 0.03 0.3078" pos="-0.3699 0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col3" size="0.03 0.03 0.3078" pos="0.3699 -0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col4" size="0.03 0.03 0.3078" pos="0.3699 0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.0182 0.9656 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.812 0.691 0.545 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.568 0.246 0.205 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.3362 2.349 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/chair/2/root">
        <geom name="obj/chair/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.607 0.435 0.285 1" mesh="obj/chair/2/visual0"/>
        <geom name="obj/chair/2/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.292 0.4 0.312 1" mesh="obj/chair/2/visual1"/>
        <geom name="obj/chair/2/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.3361 0.9656 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/3/root">
        <geom name="obj/chair/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.454 0.284 0.17 1" mesh="obj/chair/3/visual0"/>
        <geom name="obj/chair/3/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.628 0.519 0.263 1" mesh="obj/chair/3/visual1"/>
        <geom name="obj/chair/3/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.0183 2.349 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/chair/4/root">
        <geom name="obj/chair/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.323 0.221 0.139 1" mesh="obj/chair/4/visual0"/>
        <geom name="obj/chair/4/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.553 0.244 0.203 1" mesh="obj/chair/4/visual1"/>
        <geom name="obj/chair/4/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.6111 1.6573 0" quat="0 0 0 -1">
      <body name="obj/chair/5/root">
        <geom name="obj/chair/5/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.349 0.229 0.147 1" mesh="obj/chair/5/visual0"/>
        <geom name="obj/chair/5/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.289 0.408 0.304 1" mesh="obj/chair/5/visual1"/>
        <geom name="obj/chair/5/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/5/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/5/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/5/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/5/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/5/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.165 8.9239 0" quat="0.707107 0 0 0.707107">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.973 0.953 0.928 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.562 0.642 0.541 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.745 0.579 0.313 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.22 9.0573 0" quat="0 0 0 1">
      <body name="obj/sink/1/root">
        <geom name="obj/sink/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.301 0.332 0.369 1" mesh="obj/sink/1/visual0"/>
        <geom name="obj/sink/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.212 0.21 0.221 1" mesh="obj/sink/1/visual1"/>
        <geom name="obj/sink/1/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.87 0.872 0.895 1" mesh="obj/sink/1/visual2"/>
        <geom name="obj/sink/1/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/1/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.825 6.832 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.339 0.221 0.143 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.91 0.902 0.881 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.262 0.35 0.51 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.8929 6.0138 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/side_table/1/root">
        <geom name="clutter/side_table/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.629 0.476 0.301 1" mesh="clutter/side_table/1/visual0"/>
        <geom name="clutter/side_table/1/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.679 0.704 0.707 1" mesh="clutter/side_table/1/visual1"/>
        <geom name="clutter/side_table/1/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.7571 6.0138 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/side_table/2/root">
        <geom name="clutter/side_table/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.344 0.23 0.143 1" mesh="clutter/side_table/2/visual0"/>
        <geom name="clutter/side_table/2/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.833 0.851 0.856 1" mesh="clutter/side_table/2/visual1"/>
        <geom name="clutter/side_table/2/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.2738 6.8771 0">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.203 0.351 0.595 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.215 0.439 0.176 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.825 2.732 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.777 0.651 0.526 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.982 0.975 0.941 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.581 0.256 0.209 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.8929 1.9138 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/side_table/3/root">
        <geom name="clutter/side_table/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.435 0.271 0.162 1" mesh="clutter/side_table/3/visual0"/>
        <geom name="clutter/side_table/3/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.078 0.079 0.087 1" mesh="clutter/side_table/3/visual1"/>
        <geom name="clutter/side_table/3/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/3/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/3/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/3/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/3/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.7571 1.9138 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/side_table/4/root">
        <geom name="clutter/side_table/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.867 0.729 0.58 1" mesh="clutter/side_table/4/visual0"/>
        <geom name="clutter/side_table/4/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.701 0.696 0.722 1" mesh="clutter/side_table/4/visual1"/>
        <geom name="clutter/side_table/4/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/4/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/4/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/4/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/4/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.331 0.2238 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/shelf/0/root">
        <geom name="clutter/shelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.314 0.34 0.371 1" mesh="clutter/shelf/0/visual0"/>
        <geom name="clutter/shelf/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.743 0.58 0.403 1" mesh="clutter/shelf/0/visual1"/>
        <geom name="clutter/shelf/0/col0" size="0.1538 0.0125 0.6658" pos="0 -0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col1" size="0.1538 0.0125 0.6658" pos="0 0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col2" size="0.1538 0.4876 0.05" pos="0 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col3" size="0.1538 0.4626 0.0125" pos="0 0 0.4897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col4" size="0.1538 0.4626 0.0125" pos="0 0 0.8918" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col5" size="0.1538 0.4626 0.0125" pos="0 0 1.319" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.9476 3.3785 0">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.563 0.236 0.189 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.179 0.379 0.167 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.3321 9.0777 0.5462" quat="0.862352 0 0 -0.50631">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.148 0.246 0.453 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.944 0.922 0.9 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.716 0.729 0.748 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.6998 3.5964 0.8879" quat="0.0424336 0 0 0.999099">
      <body name="obj/bottle/1/root">
        <geom name="obj/bottle/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.384 0.214 0.078 1" mesh="obj/bottle/1/visual0"/>
        <geom name="obj/bottle/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.966 0.933 0.834 1" mesh="obj/bottle/1/visual1"/>
        <geom name="obj/bottle/1/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.683 0.689 0.704 1" mesh="obj/bottle/1/visual2"/>
        <geom name="obj/bottle/1/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.0516 3.8001 0.8879" quat="0.773754 0 0 -0.633486">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.203 0.358 0.605 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.245 0.135 0.067 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.0792 1.3578 0.7307" quat="0.189297 0 0 -0.98192">
      <body name="obj/bottle/2/root">
        <geom name="obj/bottle/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.151 0.251 0.452 1" mesh="obj/bottle/2/visual0"/>
        <geom name="obj/bottle/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.939 0.916 0.895 1" mesh="obj/bottle/2/visual1"/>
        <geom name="obj/bottle/2/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.75 0.751 0.767 1" mesh="obj/bottle/2/visual2"/>
        <geom name="obj/bottle/2/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.8244 1.9807 0.7307" quat="0.999343 0 0 -0.0362421">
      <body name="obj/cup/1/root">
        <geom name="obj/cup/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.876 0.883 0.873 1" mesh="obj/cup/1/visual0"/>
        <geom name="obj/cup/1/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.249 0.14 0.069 1" mesh="obj/cup/1/visual1"/>
        <geom name="obj/cup/1/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.5899 1.7546 0.7307" quat="0.986963 0 0 -0.160947">
      <body name="obj/bottle/3/root">
        <geom name="obj/bottle/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.388 0.212 0.076 1" mesh="obj/bottle/3/visual0"/>
        <geom name="obj/bottle/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.896 0.869 0.798 1" mesh="obj/bottle/3/visual1"/>
        <geom name="obj/bottle/3/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.696 0.704 0.736 1" mesh="obj/bottle/3/visual2"/>
        <geom name="obj/bottle/3/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.9249 6.02 0.5462" quat="0.722697 0 0 0.691165">
      <body name="clutter/table_lamp/0/root">
        <geom name="clutter/table_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.21 0.368 0.622 1" mesh="clutter/table_lamp/0/visual0"/>
        <geom name="clutter/table_lamp/0/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.929 0.887 0.803 1" mesh="clutter/table_lamp/0/visual1"/>
        <geom name="clutter/table_lamp/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.695 0.549 0.295 1" mesh="clutter/table_lamp/0/visual2"/>
        <geom name="clutter/table_lamp/0/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/0/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.8042 6.0006 0.1" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.751 0.61 0.445 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.284 0.158 0.094 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.897 0.86 0.779 1" mesh="obj/book/0/visual2"/>
        <geom name="obj/book/0/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.7508 6.0218 0.5462" quat="0.750816 0 0 0.660512">
      <body name="clutter/table_lamp/1/root">
        <geom name="clutter/table_lamp/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.302 0.444 0.377 1" mesh="clutter/table_lamp/1/visual0"/>
        <geom name="clutter/table_lamp/1/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.868 0.818 0.748 1" mesh="clutter/table_lamp/1/visual1"/>
        <geom name="clutter/table_lamp/1/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.726 0.557 0.305 1" mesh="clutter/table_lamp/1/visual2"/>
        <geom name="clutter/table_lamp/1/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/1/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.9082 1.8741 0.1" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/1/root">
        <geom name="obj/book/1/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.081 0.071 0.072 1" mesh="obj/book/1/visual0"/>
        <geom name="obj/book/1/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.598 0.1 0.098 1" mesh="obj/book/1/visual1"/>
        <geom name="obj/book/1/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.911 0.912 0.88 1" mesh="obj/book/1/visual2"/>
        <geom name="obj/book/1/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.5764 0.2133 1.3315" quat="0.998521 0 0 -0.0543732">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.315 0.467 0.398 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.2 0.395 0.28 1" mesh="obj/vase/0/visual1"/>
        <geom name="obj/vase/0/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.9778 0.2948 0.5022" quat="0.707105 0 0 0.707108">
      <body name="obj/cup/2/root">
        <geom name="obj/cup/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.287 0.439 0.367 1" mesh="obj/cup/2/visual0"/>
        <geom name="obj/cup/2/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.242 0.133 0.068 1" mesh="obj/cup/2/visual1"/>
        <geom name="obj/cup/2/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.283 0.2015 0.1" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/2/root">
        <geom name="obj/book/2/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.148 0.198 0.31 1" mesh="obj/book/2/visual0"/>
        <geom name="obj/book/2/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.557 0.334 0.178 1" mesh="obj/book/2/visual1"/>
        <geom name="obj/book/2/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.988 0.979 0.948 1" mesh="obj/book/2/visual2"/>
        <geom name="obj/book/2/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.3304 0.2232 1.3315" quat="0.529912 0 0 -0.848053">
      <body name="obj/book/3/root">
        <geom name="obj/book/3/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.07 0.071 1" mesh="obj/book/3/visual0"/>
        <geom name="obj/book/3/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.607 0.1 0.101 1" mesh="obj/book/3/visual1"/>
        <geom name="obj/book/3/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.932 0.918 0.886 1" mesh="obj/book/3/visual2"/>
        <geom name="obj/book/3/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.3415 0.2375 0.5022" quat="0.707105 0 0 0.707108">
      <body name="obj/book/4/root">
        <geom name="obj/book/4/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.154 0.209 0.33 1" mesh="obj/book/4/visual0"/>
        <geom name="obj/book/4/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.944 0.913 0.887 1" mesh="obj/book/4/visual1"/>
        <geom name="obj/book/4/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
