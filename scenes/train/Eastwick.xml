<mujoco model="Eastwick">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.373 0.389 0.405" diffuse="0.395 0.395 0.395" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="clutter/coffee_table/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="clutter/cabinet/0/main"/>
    <default class="clutter/floor_lamp/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="clutter/cabinet/1/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="clutter/cabinet/2/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="clutter/side_table/1/main"/>
    <default class="clutter/rug/0/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="obj/bottle/1/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/bottle/2/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/book/1/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="wood_1" file="wood_1.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_0" file="tiles_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_1" file="tiles_1.png"/>
    <texture type="2d" colorspace="linear" name="wood_0" file="wood_0.png"/>
    <material name="struct/room0/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.754 0.503 0.361 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.967 0.952 0.974 1"/>
    <material name="struct/room1/floor" texture="tiles_0" texrepeat="0.833333 0.833333" texuniform="true" specular="0.1" shininess="0.2" rgba="0.644 0.724 0.812 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.703 0.759 0.85 1"/>
    <material name="struct/room2/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.913 0.831 0.789 1"/>
    <material name="struct/room2/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.923 0.903 0.831 1"/>
    <material name="struct/room3/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.511 0.373 0.263 1"/>
    <material name="struct/room3/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.793 0.838 0.862 1"/>
    <mesh name="struct/room0/walls" vertex="3.4 0 0 3.4 0 2.5 3.4 0.05 0 3.4 0.05 2.5 7.3 0 0 7.3 0 2.5 7.3 0.05 0 7.3 0.05 2.5 3.4 5.4 0 3.4 5.4 2.5 3.4 5.45 0 3.4 5.45 2.5 5.459 5.4 0 5.459 5.4 2.5 5.459 5.45 0 5.459 5.45 2.5 6.359 5.4 0 6.359 5.4 2.5 6.359 5.45 0 6.359 5.45 2.5 7.3 5.4 0 7.3 5.4 2.5 7.3 5.45 0 7.3 5.45 2.5 5.409 5.4 2.1 5.409 5.4 2.5 5.409 5.45 2.1 5.409 5.45 2.5 6.409 5.4 2.1 6.409 5.4 2.5 6.409 5.45 2.1 6.409 5.45 2.5 3.45 -0.05 0 3.45 -0.05 2.5 3.45 0.354 0 3.45 0.354 2.5 3.5 -0.05 0 3.5 -0.05 2.5 3.5 0.354 0 3.5 0.354 2.5 3.45 1.254 0 3.45 1.254 2.5 3.45 1.75 0 3.45 1.75 2.5 3.5 1.254 0 3.5 1.254 2.5 3.5 1.75 0 3.5 1.75 2.5 3.45 0.304 2.1 3.45 0.304 2.5 3.45 1.304 2.1 3.45 1.304 2.5 3.5 0.304 2.1 3.5 0.304 2.5 3.5 1.304 2.1 3.5 1.304 2.5 3.45 1.65 0 3.45 1.65 2.5 3.45 2.635 0 3.45 2.635 2.5 3.5 1.65 0 3.5 1.65 2.5 3.5 2.635 0 3.5 2.635 2.5 3.45 3.535 0 3.45 3.535 2.5 3.45 4.85 0 3.45 4.85 2.5 3.5 3.535 0 3.5 3.535 2.5 3.5 4.85 0 3.5 4.85 2.5 3.45 2.585 2.1 3.45 2.585 2.5 3.45 3.585 2.1 3.45 3.585 2.5 3.5 2.585 2.1 3.5 2.585 2.5 3.5 3.585 2.1 3.5 3.585 2.5 3.45 4.75 0 3.45 4.75 2.5 3.45 5.5 0 3.45 5.5 2.5 3.5 4.75 0 3.5 4.75 2.5 3.5 5.5 0 3.5 5.5 2.5 7.2 -0.05 0 7.2 -0.05 2.5 7.2 5.5 0 7.2 5.5 2.5 7.25 -0.05 0 7.25 -0.05 2.5 7.25 5.5 0 7.25 5.5 2.5" texcoord="1.7 0 1.7 1.25 1.725 0 1.725 1.25 3.65 0 3.65 1.25 3.675 0 3.675 1.25 4.4 0 4.4 1.25 4.425 0 4.425 1.25 5.4295 0 5.4295 1.25 5.4545 0 5.4545 1.25 5.8795 0 5.8795 1.25 5.9045 0 5.9045 1.25 6.35 0 6.35 1.25 6.375 0 6.375 1.25 5.4045 1.05 5.4045 1.25 5.4295 1.05 5.4295 1.25 5.9045 1.05 5.9045 1.25 5.9295 1.05 5.9295 1.25 1.7 0 1.7 1.25 1.902 0 1.902 1.25 1.725 0 1.725 1.25 1.927 0 1.927 1.25 2.352 0 2.352 1.25 2.6 0 2.6 1.25 2.377 0 2.377 1.25 2.625 0 2.625 1.25 1.877 1.05 1.877 1.25 2.377 1.05 2.377 1.25 1.902 1.05 1.902 1.25 2.402 1.05 2.402 1.25 2.55 0 2.55 1.25 3.0425 0 3.0425 1.25 2.575 0 2.575 1.25 3.0675 0 3.0675 1.25 3.4925 0 3.4925 1.25 4.15 0 4.15 1.25 3.5175 0 3.5175 1.25 4.175 0 4.175 1.25 3.0175 1.05 3.0175 1.25 3.5175 1.05 3.5175 1.25 3.0425 1.05 3.0425 1.25 3.5425 1.05 3.5425 1.25 4.1 0 4.1 1.25 4.475 0 4.475 1.25 4.125 0 4.125 1.25 4.5 0 4.5 1.25 3.575 0 3.575 1.25 6.35 0 6.35 1.25 3.6 0 3.6 1.25 6.375 0 6.375 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94"/>
    <mesh name="struct/room1/walls" vertex="3.4 5.45 0 3.4 5.45 2.5 3.4 5.5 0 3.4 5.5 2.5 5.459 5.45 0 5.459 5.45 2.5 5.459 5.5 0 5.459 5.5 2.5 6.359 5.45 0 6.359 5.45 2.5 6.359 5.5 0 6.359 5.5 2.5 7.3 5.45 0 7.3 5.45 2.5 7.3 5.5 0 7.3 5.5 2.5 5.409 5.45 2.1 5.409 5.45 2.5 5.409 5.5 2.1 5.409 5.5 2.5 6.409 5.45 2.1 6.409 5.45 2.5 6.409 5.5 2.1 6.409 5.5 2.5 3.4 7.8 0 3.4 7.8 2.5 3.4 7.85 0 3.4 7.85 2.5 7.3 7.8 0 7.3 7.8 2.5 7.3 7.85 0 7.3 7.85 2.5 3.45 5.4 0 3.45 5.4 2.5 3.45 7.9 0 3.45 7.9 2.5 3.5 5.4 0 3.5 5.4 2.5 3.5 7.9 0 3.5 7.9 2.5 7.2 5.4 0 7.2 5.4 2.5 7.2 7.9 0 7.2 7.9 2.5 7.25 5.4 0 7.25 5.4 2.5 7.25 7.9 0 7.25 7.9 2.5" texcoord="4.425 0 4.425 1.25 4.45 0 4.45 1.25 5.4545 0 5.4545 1.25 5.4795 0 5.4795 1.25 5.9045 0 5.9045 1.25 5.9295 0 5.9295 1.25 6.375 0 6.375 1.25 6.4 0 6.4 1.25 5.4295 1.05 5.4295 1.25 5.4545 1.05 5.4545 1.25 5.9295 1.05 5.9295 1.25 5.9545 1.05 5.9545 1.25 5.6 0 5.6 1.25 5.625 0 5.625 1.25 7.55 0 7.55 1.25 7.575 0 7.575 1.25 4.425 0 4.425 1.25 5.675 0 5.675 1.25 4.45 0 4.45 1.25 5.7 0 5.7 1.25 6.3 0 6.3 1.25 7.55 0 7.55 1.25 6.325 0 6.325 1.25 7.575 0 7.575 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 3.5 0 0 3.5 0 2.5 3.5 0.05 0 3.5 0.05 2.5 -0.05 1.65 0 -0.05 1.65 2.5 -0.05 1.7 0 -0.05 1.7 2.5 3.5 1.65 0 3.5 1.65 2.5 3.5 1.7 0 3.5 1.7 2.5 0 -0.05 0 0 -0.05 2.5 0 1.75 0 0 1.75 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 1.75 0 0.05 1.75 2.5 3.4 -0.05 0 3.4 -0.05 2.5 3.4 0.354 0 3.4 0.354 2.5 3.45 -0.05 0 3.45 -0.05 2.5 3.45 0.354 0 3.45 0.354 2.5 3.4 1.254 0 3.4 1.254 2.5 3.4 1.75 0 3.4 1.75 2.5 3.45 1.254 0 3.45 1.254 2.5 3.45 1.75 0 3.45 1.75 2.5 3.4 0.304 2.1 3.4 0.304 2.5 3.4 1.304 2.1 3.4 1.304 2.5 3.45 0.304 2.1 3.45 0.304 2.5 3.45 1.304 2.1 3.45 1.304 2.5" texcoord="-0.025 0 -0.025 1.25 0 0 0 1.25 1.75 0 1.75 1.25 1.775 0 1.775 1.25 0.8 0 0.8 1.25 0.825 0 0.825 1.25 2.575 0 2.575 1.25 2.6 0 2.6 1.25 -0.025 0 -0.025 1.25 0.875 0 0.875 1.25 0 0 0 1.25 0.9 0 0.9 1.25 1.675 0 1.675 1.25 1.877 0 1.877 1.25 1.7 0 1.7 1.25 1.902 0 1.902 1.25 2.327 0 2.327 1.25 2.575 0 2.575 1.25 2.352 0 2.352 1.25 2.6 0 2.6 1.25 1.852 1.05 1.852 1.25 2.352 1.05 2.352 1.25 1.877 1.05 1.877 1.25 2.377 1.05 2.377 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="-0.05 1.7 0 -0.05 1.7 2.5 -0.05 1.75 0 -0.05 1.75 2.5 3.5 1.7 0 3.5 1.7 2.5 3.5 1.75 0 3.5 1.75 2.5 -0.05 4.75 0 -0.05 4.75 2.5 -0.05 4.8 0 -0.05 4.8 2.5 3.5 4.75 0 3.5 4.75 2.5 3.5 4.8 0 3.5 4.8 2.5 0 1.65 0 0 1.65 2.5 0 4.85 0 0 4.85 2.5 0.05 1.65 0 0.05 1.65 2.5 0.05 4.85 0 0.05 4.85 2.5 3.4 1.65 0 3.4 1.65 2.5 3.4 2.635 0 3.4 2.635 2.5 3.45 1.65 0 3.45 1.65 2.5 3.45 2.635 0 3.45 2.635 2.5 3.4 3.535 0 3.4 3.535 2.5 3.4 4.85 0 3.4 4.85 2.5 3.45 3.535 0 3.45 3.535 2.5 3.45 4.85 0 3.45 4.85 2.5 3.4 2.585 2.1 3.4 2.585 2.5 3.4 3.585 2.1 3.4 3.585 2.5 3.45 2.585 2.1 3.45 2.585 2.5 3.45 3.585 2.1 3.45 3.585 2.5" texcoord="0.825 0 0.825 1.25 0.85 0 0.85 1.25 2.6 0 2.6 1.25 2.625 0 2.625 1.25 2.35 0 2.35 1.25 2.375 0 2.375 1.25 4.125 0 4.125 1.25 4.15 0 4.15 1.25 0.825 0 0.825 1.25 2.425 0 2.425 1.25 0.85 0 0.85 1.25 2.45 0 2.45 1.25 2.525 0 2.525 1.25 3.0175 0 3.0175 1.25 2.55 0 2.55 1.25 3.0425 0 3.0425 1.25 3.4675 0 3.4675 1.25 4.125 0 4.125 1.25 3.4925 0 3.4925 1.25 4.15 0 4.15 1.25 2.9925 1.05 2.9925 1.25 3.4925 1.05 3.4925 1.25 3.0175 1.05 3.0175 1.25 3.5175 1.05 3.5175 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 3.5 -0.05 0 3.5 -0.05 2.5 3.5 0 0 3.5 0 2.5 3.4 -0.05 0 3.4 -0.05 2.5 3.4 0 0 3.4 0 2.5 7.3 -0.05 0 7.3 -0.05 2.5 7.3 0 0 7.3 0 2.5 -0.05 4.8 0 -0.05 4.8 2.5 -0.05 4.85 0 -0.05 4.85 2.5 3.5 4.8 0 3.5 4.8 2.5 3.5 4.85 0 3.5 4.85 2.5 3.4 7.85 0 3.4 7.85 2.5 3.4 7.9 0 3.4 7.9 2.5 7.3 7.85 0 7.3 7.85 2.5 7.3 7.9 0 7.3 7.9 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 1.75 0 -0.05 1.75 2.5 0 -0.05 0 0 -0.05 2.5 0 1.75 0 0 1.75 2.5 -0.05 1.65 0 -0.05 1.65 2.5 -0.05 4.85 0 -0.05 4.85 2.5 0 1.65 0 0 1.65 2.5 0 4.85 0 0 4.85 2.5 3.4 4.75 0 3.4 4.75 2.5 3.4 5.5 0 3.4 5.5 2.5 3.45 4.75 0 3.45 4.75 2.5 3.45 5.5 0 3.45 5.5 2.5 3.4 5.4 0 3.4 5.4 2.5 3.4 7.9 0 3.4 7.9 2.5 3.45 5.4 0 3.45 5.4 2.5 3.45 7.9 0 3.45 7.9 2.5 7.25 -0.05 0 7.25 -0.05 2.5 7.25 5.5 0 7.25 5.5 2.5 7.3 -0.05 0 7.3 -0.05 2.5 7.3 5.5 0 7.3 5.5 2.5 7.25 5.4 0 7.25 5.4 2.5 7.25 7.9 0 7.25 7.9 2.5 7.3 5.4 0 7.3 5.4 2.5 7.3 7.9 0 7.3 7.9 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="clutter/coffee_table/0/visual0" content_type="model/obj" file="meshes/coffee_table_0_visual0.obj"/>
    <mesh name="clutter/coffee_table/0/visual1" content_type="model/obj" file="meshes/coffee_table_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="clutter/cabinet/0/visual0" content_type="model/obj" file="meshes/cabinet_0_visual0.obj"/>
    <mesh name="clutter/cabinet/0/visual1" content_type="model/obj" file="meshes/cabinet_0_visual1.obj"/>
    <mesh name="clutter/cabinet/0/visual2" content_type="model/obj" file="meshes/cabinet_0_visual2.obj"/>
    <mesh name="clutter/floor_lamp/0/visual0" content_type="model/obj" file="meshes/floor_lamp_0_visual0.obj"/>
    <mesh name="clutter/floor_lamp/0/visual1" content_type="model/obj" file="meshes/floor_lamp_0_visual1.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="clutter/cabinet/1/visual0" content_type="model/obj" file="meshes/cabinet_1_visual0.obj"/>
    <mesh name="clutter/cabinet/1/visual1" content_type="model/obj" file="meshes/cabinet_1_visual1.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="clutter/cabinet/2/visual0" content_type="model/obj" file="meshes/cabinet_1_visual0.obj"/>
    <mesh name="clutter/cabinet/2/visual1" content_type="model/obj" file="meshes/cabinet_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/side_table/1/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/1/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/rug/0/visual0" content_type="model/obj" file="meshes/rug_0_visual0.obj"/>
    <mesh name="clutter/rug/0/visual1" content_type="model/obj" file="meshes/rug_0_visual1.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/bottle/1/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/1/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/1/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/bottle/2/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/2/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/2/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/book/1/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/1/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="4.625 4.925 0.1" pos="3.625 3.925 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="3.675 3.975 0.025" pos="3.625 3.925 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.775 0.05 1.25" pos="1.725 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.95 0.05 1.25" pos="5.35 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="1.775 0.05 1.25" pos="1.725 1.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="1.775 0.05 1.25" pos="1.725 4.8 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="1.0295 0.05 1.25" pos="4.4295 5.45 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.4705 0.05 1.25" pos="6.8295 5.45 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="1.95 0.05 1.25" pos="5.35 7.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.05 0.9 1.25" pos="0 0.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.05 1.6 1.25" pos="0 3.25 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.05 0.202 1.25" pos="3.45 0.152 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.05 0.248 1.25" pos="3.45 1.502 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.05 0.4925 1.25" pos="3.45 2.1425 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 0.6575 1.25" pos="3.45 4.1925 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 0.375 1.25" pos="3.45 5.125 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 1.25 1.25" pos="3.45 6.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 2.775 1.25" pos="7.25 2.725 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 1.25 1.25" pos="7.25 6.65 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="1.9 2.725 0.005" pos="5.35 2.725 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-3.81917e-14 -1.90958e-14 -9.10383e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.967 0.952 0.974 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.9 1.2 0.005" pos="5.35 6.65 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-3.9968e-14 -5.06262e-14 -9.54792e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.703 0.759 0.85 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.725 0.85 0.005" pos="1.725 0.85 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-9.99201e-15 -5.32907e-15 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.923 0.903 0.831 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="1.725 1.55 0.005" pos="1.725 3.25 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-1.39888e-14 -2.75335e-14 -1.06581e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.793 0.838 0.862 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/exterior/walls" pos="-2.4869e-14 -2.08722e-14 -8.21565e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="3.625 3.925 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.429 0.448 0.467" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="3.625 3.925 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.429 0.448 0.467" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="5.3128 0.527 0" quat="0.707107 0 0 0.707107">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="4.02456e-16 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.589 0.528 0.438 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="1.51788e-17 0 -2.88658e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.737 0.662 0.536 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="0 0 -2.63678e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.578 0.388 0.227 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.457 1.0234 0.26" pos="0 0 0.26" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.175 0.8434 0.158" pos="-0.282 0 0.678" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.457 0.09 0.055" pos="0 -0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.457 0.09 0.055" pos="0 0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.3128 1.7923 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/coffee_table/0/root">
        <geom name="clutter/coffee_table/0/visual0" pos="0 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.449 0.281 0.169 1" mesh="clutter/coffee_table/0/visual0"/>
        <geom name="clutter/coffee_table/0/visual1" pos="0 0 -1.02696e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.806 0.815 0.83 1" mesh="clutter/coffee_table/0/visual1"/>
        <geom name="clutter/coffee_table/0/col0" size="0.3083 0.5578 0.015" pos="0 0 0.4006" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col1" size="0.2683 0.5178 0.01" pos="0 0 0.11" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col2" size="0.0225 0.0225 0.1928" pos="-0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col3" size="0.0225 0.0225 0.1928" pos="-0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col4" size="0.0225 0.0225 0.1928" pos="0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col5" size="0.0225 0.0225 0.1928" pos="0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.492 5.1637 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.788 0.67 0.521 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.235 0.23 0.252 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.102 0.115 0.157 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.9532 4.1137 0" quat="0 0 0 1">
      <body name="clutter/cabinet/0/root">
        <geom name="clutter/cabinet/0/visual0" pos="4.51028e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.43 0.268 0.162 1" mesh="clutter/cabinet/0/visual0"/>
        <geom name="clutter/cabinet/0/visual1" pos="-5.27356e-16 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.542 0.623 0.519 1" mesh="clutter/cabinet/0/visual1"/>
        <geom name="clutter/cabinet/0/visual2" pos="-1.59595e-16 4.3944e-25 -6.10623e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.076 0.076 0.086 1" mesh="clutter/cabinet/0/visual2"/>
        <geom name="clutter/cabinet/0/col0" size="0.2193 0.837 0.3458" pos="-0.0075 0 0.3458" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.975 0.275 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/floor_lamp/0/root">
        <geom name="clutter/floor_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.732 0.759 0.771 1" mesh="clutter/floor_lamp/0/visual0"/>
        <geom name="clutter/floor_lamp/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.912 0.884 0.846 1" mesh="clutter/floor_lamp/0/visual1"/>
        <geom name="clutter/floor_lamp/0/col0" size="0.14 0.015" pos="0 0 0.015" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/floor_lamp/0/col1" size="0.015 0.6224" pos="0 0 0.6524" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.9524 2.3001 0" quat="0 0 0 1">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.189 0.187 0.209 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.291 0.482 0.215 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.8515 7.1731 0">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.855 0.832 0.778 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.569 0.577 0.611 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.5225 7.47 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.866 0.85 0.838 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.727 0.688 0.624 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.717 0.566 0.309 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.4186 7.6073 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/cabinet/1/root">
        <geom name="clutter/cabinet/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.291 0.321 0.343 1" mesh="clutter/cabinet/1/visual0"/>
        <geom name="clutter/cabinet/1/visual1" pos="-4.16334e-16 -6.38378e-16 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.303 0.304 0.318 1" mesh="clutter/cabinet/1/visual1"/>
        <geom name="clutter/cabinet/1/col0" size="0.1602 0.2975 0.9028" pos="-0.0125 0 0.9028" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.9962 5.7038 0">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.303 0.449 0.38 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.165 0.35 0.156 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.8024 0.4132 0" quat="0.707107 0 0 0.707107">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="2.77556e-16 1.13659e-17 -1.16573e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.945 0.967 0.978 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" pos="-4.23273e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.877 0.889 0.893 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/col0" size="0.2483 0.1839 0.22" pos="0.09 0 0.22" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.0975 0.205 0.2041" pos="-0.2458 0 0.5841" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.2707 1.32 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.583 0.642 0.538 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.201 0.199 0.21 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.664 0.522 0.284 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.5108 1.4573 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/cabinet/2/root">
        <geom name="clutter/cabinet/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.639 0.646 0.663 1" mesh="clutter/cabinet/2/visual0"/>
        <geom name="clutter/cabinet/2/visual1" pos="-4.16334e-16 -6.38378e-16 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.737 0.731 0.756 1" mesh="clutter/cabinet/2/visual1"/>
        <geom name="clutter/cabinet/2/col0" size="0.1602 0.2975 0.9028" pos="-0.0125 0 0.9028" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.725 3.718 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.545 0.364 0.222 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.889 0.851 0.765 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.652 0.564 0.467 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.6571 4.5362 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.852 0.742 0.583 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.302 0.302 0.331 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.7929 4.5362 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/1/root">
        <geom name="clutter/side_table/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.796 0.675 0.529 1" mesh="clutter/side_table/1/visual0"/>
        <geom name="clutter/side_table/1/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.787 0.796 0.826 1" mesh="clutter/side_table/1/visual1"/>
        <geom name="clutter/side_table/1/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.725 3.718 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/rug/0/root">
        <geom name="clutter/rug/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.335 0.341 0.358 1" mesh="clutter/rug/0/visual0"/>
        <geom name="clutter/rug/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.67 0.626 0.542 1" mesh="clutter/rug/0/visual1"/>
      </body>
    </frame>
    <frame pos="6.904 4.342 0.6916" quat="0.972 0 0 0.234982">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.583 0.242 0.198 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.21 0.419 0.295 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.5164 7.5313 0.8879" quat="0.972549 0 0 0.232697">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.755 0.815 0.817 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.945 0.906 0.798 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.655 0.526 0.288 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.1292 7.4726 0.8879" quat="0.155414 0 0 -0.987849">
      <body name="obj/bottle/1/root">
        <geom name="obj/bottle/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.422 0.228 0.084 1" mesh="obj/bottle/1/visual0"/>
        <geom name="obj/bottle/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.896 0.799 1" mesh="obj/bottle/1/visual1"/>
        <geom name="obj/bottle/1/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.811 0.816 0.834 1" mesh="obj/bottle/1/visual2"/>
        <geom name="obj/bottle/1/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.8758 7.4179 0.8879" quat="0.9871 0 0 -0.160108">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.152 0.205 0.328 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.954 0.96 0.918 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.4652 7.3656 0.8879" quat="0.373423 0 0 0.927661">
      <body name="obj/bottle/2/root">
        <geom name="obj/bottle/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.147 0.383 0.194 1" mesh="obj/bottle/2/visual0"/>
        <geom name="obj/bottle/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.94 0.939 0.904 1" mesh="obj/bottle/2/visual1"/>
        <geom name="obj/bottle/2/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.714 0.712 0.745 1" mesh="obj/bottle/2/visual2"/>
        <geom name="obj/bottle/2/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.2897 7.4764 0.8879" quat="0.93939 0 0 -0.342851">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.189 0.189 0.209 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.351 0.202 0.1 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.7816 4.5175 0.5462" quat="0.963597 0 0 0.267358">
      <body name="obj/book/1/root">
        <geom name="obj/book/1/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.537 0.321 0.175 1" mesh="obj/book/1/visual0"/>
        <geom name="obj/book/1/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.976 0.936 0.844 1" mesh="obj/book/1/visual1"/>
        <geom name="obj/book/1/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
