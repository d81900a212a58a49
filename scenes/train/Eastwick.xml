<mujoco model="Eastwick">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.301 0.314 0.327" diffuse="0.299 0.299 0.299" specular="0 0 0"/>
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
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="clutter/rug/0/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/bottle/0/main"/>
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
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/rug/0/visual0" content_type="model/obj" file="meshes/rug_0_visual0.obj"/>
    <mesh name="clutter/rug/0/visual1" content_type="model/obj" file="meshes/rug_0_visual1.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/0/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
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
    <light name="struct/light0" castshadow="false" pos="3.625 3.925 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.394 0.411 0.428" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="3.625 3.925 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.394 0.411 0.428" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="5.3128 0.527 0" quat="0.707107 0 0 0.707107">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="4.02456e-16 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.431 0.444 0.482 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="1.51788e-17 0 -2.88658e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.558 0.581 0.608 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="0 0 -2.63678e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.639 0.472 0.298 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.457 1.0234 0.26" pos="0 0 0.26" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.175 0.8434 0.158" pos="-0.282 0 0.678" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.457 0.09 0.055" pos="0 -0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.457 0.09 0.055" pos="0 0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.3128 1.7923 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/coffee_table/0/root">
        <geom name="clutter/coffee_table/0/visual0" pos="0 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.324 0.216 0.137 1" mesh="clutter/coffee_table/0/visual0"/>
        <geom name="clutter/coffee_table/0/visual1" pos="0 0 -1.02696e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.288 0.287 0.303 1" mesh="clutter/coffee_table/0/visual1"/>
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
        <geom name="obj/tv/0/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.813 0.628 0.44 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.224 0.229 0.251 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.067 0.077 0.095 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.9532 4.1137 0" quat="0 0 0 1">
      <body name="clutter/cabinet/0/root">
        <geom name="clutter/cabinet/0/visual0" pos="4.51028e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.631 0.472 0.299 1" mesh="clutter/cabinet/0/visual0"/>
        <geom name="clutter/cabinet/0/visual1" pos="-5.27356e-16 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.522 0.592 0.495 1" mesh="clutter/cabinet/0/visual1"/>
        <geom name="clutter/cabinet/0/visual2" pos="-1.59595e-16 4.3944e-25 -6.10623e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.732 0.759 0.771 1" mesh="clutter/cabinet/0/visual2"/>
        <geom name="clutter/cabinet/0/col0" size="0.2193 0.837 0.3458" pos="-0.0075 0 0.3458" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.975 0.275 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/floor_lamp/0/root">
        <geom name="clutter/floor_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.743 0.579 0.317 1" mesh="clutter/floor_lamp/0/visual0"/>
        <geom name="clutter/floor_lamp/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.925 0.872 0.795 1" mesh="clutter/floor_lamp/0/visual1"/>
        <geom name="clutter/floor_lamp/0/col0" size="0.14 0.015" pos="0 0 0.015" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/floor_lamp/0/col1" size="0.015 0.6224" pos="0 0 0.6524" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.9524 2.3001 0" quat="0 0 0 1">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.679 0.366 0.234 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.201 0.401 0.279 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.8515 7.1731 0">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.879 0.855 0.821 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.058 0.057 0.067 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.5225 7.47 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.572 0.646 0.54 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.871 0.865 0.825 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.678 0.535 0.286 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.4186 7.6073 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/cabinet/1/root">
        <geom name="clutter/cabinet/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.789 0.73 0.617 1" mesh="clutter/cabinet/1/visual0"/>
        <geom name="clutter/cabinet/1/visual1" pos="-4.16334e-16 -6.38378e-16 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.081 0.08 0.09 1" mesh="clutter/cabinet/1/visual1"/>
        <geom name="clutter/cabinet/1/col0" size="0.1602 0.2975 0.9028" pos="-0.0125 0 0.9028" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.3738 0.6556 0">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.923 0.923 0.917 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.819 0.765 0.659 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.076 0.077 0.086 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.1251 1.32 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.959 0.938 0.887 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.403 0.377 0.359 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.665 0.521 0.285 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.725 3.718 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.567 0.373 0.224 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.95 0.945 0.932 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.545 0.236 0.202 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.7929 4.5362 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.533 0.356 0.217 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.084 0.082 0.093 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.725 3.718 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/rug/0/root">
        <geom name="clutter/rug/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.612 0.543 0.444 1" mesh="clutter/rug/0/visual0"/>
        <geom name="clutter/rug/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.603 0.503 0.258 1" mesh="clutter/rug/0/visual1"/>
      </body>
    </frame>
    <frame pos="4.9589 1.8936 0.4156" quat="0.904283 0 0 -0.426934">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.581 0.348 0.191 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.288 0.163 0.097 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.946 0.909 0.811 1" mesh="obj/book/0/visual2"/>
        <geom name="obj/book/0/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.9222 3.8621 0.6916" quat="0.995989 0 0 0.0894802">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.813 0.802 0.739 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.212 0.443 0.176 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.2897 7.4764 0.8879" quat="0.93939 0 0 -0.342851">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.631 0.262 0.211 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.251 0.138 0.07 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.6084 7.3146 0.8879" quat="0.969332 0 0 0.245756">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.735 0.4 0.252 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.8236 7.6552 0.8879" quat="0.697854 0 0 0.71624">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.709 0.758 0.775 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.992 0.944 0.863 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.085 0.086 0.096 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
