<mujoco model="Dalby">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.347 0.323 0.285" diffuse="0.311 0.311 0.311" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="clutter/coffee_table/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/oven/0/main"/>
    <default class="obj/counter/1/main"/>
    <default class="clutter/cabinet/0/main"/>
    <default class="obj/dining_table/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="clutter/shower/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="clutter/wardrobe/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="obj/chair/2/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="obj/clock/0/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/vase/0/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="wood_0" file="wood_0.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_1" file="tiles_1.png"/>
    <texture type="2d" colorspace="linear" name="wood_1" file="wood_1.png"/>
    <material name="struct/room0/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.618 0.424 0.306 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.933 0.889 0.836 1"/>
    <material name="struct/room1/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.954 0.79 0.686 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.911 0.791 0.704 1"/>
    <material name="struct/room2/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.421 0.428 0.454 1"/>
    <material name="struct/room2/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.815 0.877 0.926 1"/>
    <material name="struct/room3/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.494 0.347 0.262 1"/>
    <material name="struct/room3/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.789 0.836 0.854 1"/>
    <material name="struct/room4/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.88 0.692 0.463 1"/>
    <material name="struct/room4/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.73 0.794 0.739 1"/>
    <mesh name="struct/room0/walls" vertex="-0.05 7.1 0 -0.05 7.1 2.5 -0.05 7.15 0 -0.05 7.15 2.5 1.147 7.1 0 1.147 7.1 2.5 1.147 7.15 0 1.147 7.15 2.5 2.047 7.1 0 2.047 7.1 2.5 2.047 7.15 0 2.047 7.15 2.5 3.9 7.1 0 3.9 7.1 2.5 3.9 7.15 0 3.9 7.15 2.5 1.097 7.1 2.1 1.097 7.1 2.5 1.097 7.15 2.1 1.097 7.15 2.5 2.097 7.1 2.1 2.097 7.1 2.5 2.097 7.15 2.1 2.097 7.15 2.5 3.8 7.1 0 3.8 7.1 2.5 3.8 7.15 0 3.8 7.15 2.5 3.95 7.1 0 3.95 7.1 2.5 3.95 7.15 0 3.95 7.15 2.5 5.2 7.1 0 5.2 7.1 2.5 5.2 7.15 0 5.2 7.15 2.5 5.35 7.1 0 5.35 7.1 2.5 5.35 7.15 0 5.35 7.15 2.5 5.25 7.1 0 5.25 7.1 2.5 5.25 7.15 0 5.25 7.15 2.5 6.755 7.1 0 6.755 7.1 2.5 6.755 7.15 0 6.755 7.15 2.5 7.655 7.1 0 7.655 7.1 2.5 7.655 7.15 0 7.655 7.15 2.5 9.9 7.1 0 9.9 7.1 2.5 9.9 7.15 0 9.9 7.15 2.5 6.705 7.1 2.1 6.705 7.1 2.5 6.705 7.15 2.1 6.705 7.15 2.5 7.705 7.1 2.1 7.705 7.1 2.5 7.705 7.15 2.1 7.705 7.15 2.5 -0.05 10.25 0 -0.05 10.25 2.5 -0.05 10.3 0 -0.05 10.3 2.5 9.9 10.25 0 9.9 10.25 2.5 9.9 10.3 0 9.9 10.3 2.5 0 7.05 0 0 7.05 2.5 0 10.35 0 0 10.35 2.5 0.05 7.05 0 0.05 7.05 2.5 0.05 10.35 0 0.05 10.35 2.5 9.8 7.05 0 9.8 7.05 2.5 9.8 10.35 0 9.8 10.35 2.5 9.85 7.05 0 9.85 7.05 2.5 9.85 10.35 0 9.85 10.35 2.5" texcoord="3.525 0 3.525 1.25 3.55 0 3.55 1.25 4.1235 0 4.1235 1.25 4.1485 0 4.1485 1.25 4.5735 0 4.5735 1.25 4.5985 0 4.5985 1.25 5.5 0 5.5 1.25 5.525 0 5.525 1.25 4.0985 1.05 4.0985 1.25 4.1235 1.05 4.1235 1.25 4.5985 1.05 4.5985 1.25 4.6235 1.05 4.6235 1.25 5.45 0 5.45 1.25 5.475 0 5.475 1.25 5.525 0 5.525 1.25 5.55 0 5.55 1.25 6.15 0 6.15 1.25 6.175 0 6.175 1.25 6.225 0 6.225 1.25 6.25 0 6.25 1.25 6.175 0 6.175 1.25 6.2 0 6.2 1.25 6.9275 0 6.9275 1.25 6.9525 0 6.9525 1.25 7.3775 0 7.3775 1.25 7.4025 0 7.4025 1.25 8.5 0 8.5 1.25 8.525 0 8.525 1.25 6.9025 1.05 6.9025 1.25 6.9275 1.05 6.9275 1.25 7.4025 1.05 7.4025 1.25 7.4275 1.05 7.4275 1.25 5.1 0 5.1 1.25 5.125 0 5.125 1.25 10.075 0 10.075 1.25 10.1 0 10.1 1.25 3.525 0 3.525 1.25 5.175 0 5.175 1.25 3.55 0 3.55 1.25 5.2 0 5.2 1.25 8.425 0 8.425 1.25 10.075 0 10.075 1.25 8.45 0 8.45 1.25 10.1 0 10.1 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86"/>
    <mesh name="struct/room1/walls" vertex="5.25 4.3 0 5.25 4.3 2.5 5.25 4.35 0 5.25 4.35 2.5 9.9 4.3 0 9.9 4.3 2.5 9.9 4.35 0 9.9 4.35 2.5 5.25 7.05 0 5.25 7.05 2.5 5.25 7.1 0 5.25 7.1 2.5 6.755 7.05 0 6.755 7.05 2.5 6.755 7.1 0 6.755 7.1 2.5 7.655 7.05 0 7.655 7.05 2.5 7.655 7.1 0 7.655 7.1 2.5 9.9 7.05 0 9.9 7.05 2.5 9.9 7.1 0 9.9 7.1 2.5 6.705 7.05 2.1 6.705 7.05 2.5 6.705 7.1 2.1 6.705 7.1 2.5 7.705 7.05 2.1 7.705 7.05 2.5 7.705 7.1 2.1 7.705 7.1 2.5 5.3 4.25 0 5.3 4.25 2.5 5.3 7.15 0 5.3 7.15 2.5 5.35 4.25 0 5.35 4.25 2.5 5.35 7.15 0 5.35 7.15 2.5 9.8 4.25 0 9.8 4.25 2.5 9.8 7.15 0 9.8 7.15 2.5 9.85 4.25 0 9.85 4.25 2.5 9.85 7.15 0 9.85 7.15 2.5" texcoord="4.775 0 4.775 1.25 4.8 0 4.8 1.25 7.1 0 7.1 1.25 7.125 0 7.125 1.25 6.15 0 6.15 1.25 6.175 0 6.175 1.25 6.9025 0 6.9025 1.25 6.9275 0 6.9275 1.25 7.3525 0 7.3525 1.25 7.3775 0 7.3775 1.25 8.475 0 8.475 1.25 8.5 0 8.5 1.25 6.8775 1.05 6.8775 1.25 6.9025 1.05 6.9025 1.25 7.3775 1.05 7.3775 1.25 7.4025 1.05 7.4025 1.25 4.775 0 4.775 1.25 6.225 0 6.225 1.25 4.8 0 4.8 1.25 6.25 0 6.25 1.25 7.025 0 7.025 1.25 8.475 0 8.475 1.25 7.05 0 7.05 1.25 8.5 0 8.5 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="5.25 0 0 5.25 0 2.5 5.25 0.05 0 5.25 0.05 2.5 9.9 0 0 9.9 0 2.5 9.9 0.05 0 9.9 0.05 2.5 5.25 1.65 0 5.25 1.65 2.5 5.25 1.7 0 5.25 1.7 2.5 9.9 1.65 0 9.9 1.65 2.5 9.9 1.7 0 9.9 1.7 2.5 5.3 -0.05 0 5.3 -0.05 2.5 5.3 0.443 0 5.3 0.443 2.5 5.35 -0.05 0 5.35 -0.05 2.5 5.35 0.443 0 5.35 0.443 2.5 5.3 1.343 0 5.3 1.343 2.5 5.3 1.75 0 5.3 1.75 2.5 5.35 1.343 0 5.35 1.343 2.5 5.35 1.75 0 5.35 1.75 2.5 5.3 0.393 2.1 5.3 0.393 2.5 5.3 1.393 2.1 5.3 1.393 2.5 5.35 0.393 2.1 5.35 0.393 2.5 5.35 1.393 2.1 5.35 1.393 2.5 9.8 -0.05 0 9.8 -0.05 2.5 9.8 1.75 0 9.8 1.75 2.5 9.85 -0.05 0 9.85 -0.05 2.5 9.85 1.75 0 9.85 1.75 2.5" texcoord="2.625 0 2.625 1.25 2.65 0 2.65 1.25 4.95 0 4.95 1.25 4.975 0 4.975 1.25 3.45 0 3.45 1.25 3.475 0 3.475 1.25 5.775 0 5.775 1.25 5.8 0 5.8 1.25 2.625 0 2.625 1.25 2.8715 0 2.8715 1.25 2.65 0 2.65 1.25 2.8965 0 2.8965 1.25 3.3215 0 3.3215 1.25 3.525 0 3.525 1.25 3.3465 0 3.3465 1.25 3.55 0 3.55 1.25 2.8465 1.05 2.8465 1.25 3.3465 1.05 3.3465 1.25 2.8715 1.05 2.8715 1.25 3.3715 1.05 3.3715 1.25 4.875 0 4.875 1.25 5.775 0 5.775 1.25 4.9 0 4.9 1.25 5.8 0 5.8 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="-0.05 4.3 0 -0.05 4.3 2.5 -0.05 4.35 0 -0.05 4.35 2.5 3.9 4.3 0 3.9 4.3 2.5 3.9 4.35 0 3.9 4.35 2.5 -0.05 7.05 0 -0.05 7.05 2.5 -0.05 7.1 0 -0.05 7.1 2.5 1.147 7.05 0 1.147 7.05 2.5 1.147 7.1 0 1.147 7.1 2.5 2.047 7.05 0 2.047 7.05 2.5 2.047 7.1 0 2.047 7.1 2.5 3.9 7.05 0 3.9 7.05 2.5 3.9 7.1 0 3.9 7.1 2.5 1.097 7.05 2.1 1.097 7.05 2.5 1.097 7.1 2.1 1.097 7.1 2.5 2.097 7.05 2.1 2.097 7.05 2.5 2.097 7.1 2.1 2.097 7.1 2.5 0 4.25 0 0 4.25 2.5 0 7.15 0 0 7.15 2.5 0.05 4.25 0 0.05 4.25 2.5 0.05 7.15 0 0.05 7.15 2.5 3.8 4.25 0 3.8 4.25 2.5 3.8 7.15 0 3.8 7.15 2.5 3.85 4.25 0 3.85 4.25 2.5 3.85 7.15 0 3.85 7.15 2.5" texcoord="2.125 0 2.125 1.25 2.15 0 2.15 1.25 4.1 0 4.1 1.25 4.125 0 4.125 1.25 3.5 0 3.5 1.25 3.525 0 3.525 1.25 4.0985 0 4.0985 1.25 4.1235 0 4.1235 1.25 4.5485 0 4.5485 1.25 4.5735 0 4.5735 1.25 5.475 0 5.475 1.25 5.5 0 5.5 1.25 4.0735 1.05 4.0735 1.25 4.0985 1.05 4.0985 1.25 4.5735 1.05 4.5735 1.25 4.5985 1.05 4.5985 1.25 2.125 0 2.125 1.25 3.575 0 3.575 1.25 2.15 0 2.15 1.25 3.6 0 3.6 1.25 4.025 0 4.025 1.25 5.475 0 5.475 1.25 4.05 0 4.05 1.25 5.5 0 5.5 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room4/walls" vertex="3.8 0 0 3.8 0 2.5 3.8 0.05 0 3.8 0.05 2.5 5.35 0 0 5.35 0 2.5 5.35 0.05 0 5.35 0.05 2.5 3.8 7.05 0 3.8 7.05 2.5 3.8 7.1 0 3.8 7.1 2.5 3.95 7.05 0 3.95 7.05 2.5 3.95 7.1 0 3.95 7.1 2.5 5.2 7.05 0 5.2 7.05 2.5 5.2 7.1 0 5.2 7.1 2.5 5.35 7.05 0 5.35 7.05 2.5 5.35 7.1 0 5.35 7.1 2.5 3.85 -0.05 0 3.85 -0.05 2.5 3.85 4.35 0 3.85 4.35 2.5 3.9 -0.05 0 3.9 -0.05 2.5 3.9 4.35 0 3.9 4.35 2.5 3.85 4.25 0 3.85 4.25 2.5 3.85 7.15 0 3.85 7.15 2.5 3.9 4.25 0 3.9 4.25 2.5 3.9 7.15 0 3.9 7.15 2.5 5.25 -0.05 0 5.25 -0.05 2.5 5.25 0.443 0 5.25 0.443 2.5 5.3 -0.05 0 5.3 -0.05 2.5 5.3 0.443 0 5.3 0.443 2.5 5.25 1.343 0 5.25 1.343 2.5 5.25 1.75 0 5.25 1.75 2.5 5.3 1.343 0 5.3 1.343 2.5 5.3 1.75 0 5.3 1.75 2.5 5.25 0.393 2.1 5.25 0.393 2.5 5.25 1.393 2.1 5.25 1.393 2.5 5.3 0.393 2.1 5.3 0.393 2.5 5.3 1.393 2.1 5.3 1.393 2.5 5.25 1.65 0 5.25 1.65 2.5 5.25 4.35 0 5.25 4.35 2.5 5.3 1.65 0 5.3 1.65 2.5 5.3 4.35 0 5.3 4.35 2.5 5.25 4.25 0 5.25 4.25 2.5 5.25 7.15 0 5.25 7.15 2.5 5.3 4.25 0 5.3 4.25 2.5 5.3 7.15 0 5.3 7.15 2.5" texcoord="1.9 0 1.9 1.25 1.925 0 1.925 1.25 2.675 0 2.675 1.25 2.7 0 2.7 1.25 5.425 0 5.425 1.25 5.45 0 5.45 1.25 5.5 0 5.5 1.25 5.525 0 5.525 1.25 6.125 0 6.125 1.25 6.15 0 6.15 1.25 6.2 0 6.2 1.25 6.225 0 6.225 1.25 1.9 0 1.9 1.25 4.1 0 4.1 1.25 1.925 0 1.925 1.25 4.125 0 4.125 1.25 4.05 0 4.05 1.25 5.5 0 5.5 1.25 4.075 0 4.075 1.25 5.525 0 5.525 1.25 2.6 0 2.6 1.25 2.8465 0 2.8465 1.25 2.625 0 2.625 1.25 2.8715 0 2.8715 1.25 3.2965 0 3.2965 1.25 3.5 0 3.5 1.25 3.3215 0 3.3215 1.25 3.525 0 3.525 1.25 2.8215 1.05 2.8215 1.25 3.3215 1.05 3.3215 1.25 2.8465 1.05 2.8465 1.25 3.3465 1.05 3.3465 1.25 3.45 0 3.45 1.25 4.8 0 4.8 1.25 3.475 0 3.475 1.25 4.825 0 4.825 1.25 4.75 0 4.75 1.25 6.2 0 6.2 1.25 4.775 0 4.775 1.25 6.225 0 6.225 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78"/>
    <mesh name="struct/exterior/walls" vertex="3.8 -0.05 0 3.8 -0.05 2.5 3.8 0 0 3.8 0 2.5 5.35 -0.05 0 5.35 -0.05 2.5 5.35 0 0 5.35 0 2.5 5.25 -0.05 0 5.25 -0.05 2.5 5.25 0 0 5.25 0 2.5 9.9 -0.05 0 9.9 -0.05 2.5 9.9 0 0 9.9 0 2.5 5.25 1.7 0 5.25 1.7 2.5 5.25 1.75 0 5.25 1.75 2.5 9.9 1.7 0 9.9 1.7 2.5 9.9 1.75 0 9.9 1.75 2.5 -0.05 4.25 0 -0.05 4.25 2.5 -0.05 4.3 0 -0.05 4.3 2.5 3.9 4.25 0 3.9 4.25 2.5 3.9 4.3 0 3.9 4.3 2.5 5.25 4.25 0 5.25 4.25 2.5 5.25 4.3 0 5.25 4.3 2.5 9.9 4.25 0 9.9 4.25 2.5 9.9 4.3 0 9.9 4.3 2.5 -0.05 10.3 0 -0.05 10.3 2.5 -0.05 10.35 0 -0.05 10.35 2.5 9.9 10.3 0 9.9 10.3 2.5 9.9 10.35 0 9.9 10.35 2.5 -0.05 4.25 0 -0.05 4.25 2.5 -0.05 7.15 0 -0.05 7.15 2.5 0 4.25 0 0 4.25 2.5 0 7.15 0 0 7.15 2.5 -0.05 7.05 0 -0.05 7.05 2.5 -0.05 10.35 0 -0.05 10.35 2.5 0 7.05 0 0 7.05 2.5 0 10.35 0 0 10.35 2.5 3.8 -0.05 0 3.8 -0.05 2.5 3.8 4.35 0 3.8 4.35 2.5 3.85 -0.05 0 3.85 -0.05 2.5 3.85 4.35 0 3.85 4.35 2.5 5.3 1.65 0 5.3 1.65 2.5 5.3 4.35 0 5.3 4.35 2.5 5.35 1.65 0 5.35 1.65 2.5 5.35 4.35 0 5.35 4.35 2.5 9.85 -0.05 0 9.85 -0.05 2.5 9.85 1.75 0 9.85 1.75 2.5 9.9 -0.05 0 9.9 -0.05 2.5 9.9 1.75 0 9.9 1.75 2.5 9.85 4.25 0 9.85 4.25 2.5 9.85 7.15 0 9.85 7.15 2.5 9.9 4.25 0 9.9 4.25 2.5 9.9 7.15 0 9.9 7.15 2.5 9.85 7.05 0 9.85 7.05 2.5 9.85 10.35 0 9.85 10.35 2.5 9.9 7.05 0 9.9 7.05 2.5 9.9 10.35 0 9.9 10.35 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="clutter/coffee_table/0/visual0" content_type="model/obj" file="meshes/coffee_table_0_visual0.obj"/>
    <mesh name="clutter/coffee_table/0/visual1" content_type="model/obj" file="meshes/coffee_table_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/oven/0/visual0" content_type="model/obj" file="meshes/oven_0_visual0.obj"/>
    <mesh name="obj/oven/0/visual1" content_type="model/obj" file="meshes/oven_0_visual1.obj"/>
    <mesh name="obj/counter/1/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/1/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/1/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="clutter/cabinet/0/visual0" content_type="model/obj" file="meshes/cabinet_1_visual0.obj"/>
    <mesh name="clutter/cabinet/0/visual1" content_type="model/obj" file="meshes/cabinet_1_visual1.obj"/>
    <mesh name="obj/dining_table/0/visual0" content_type="model/obj" file="meshes/dining_table_1_visual0.obj"/>
    <mesh name="obj/dining_table/0/visual1" content_type="model/obj" file="meshes/dining_table_1_visual1.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="clutter/shower/0/visual0" content_type="model/obj" file="meshes/shower_0_visual0.obj"/>
    <mesh name="clutter/shower/0/visual1" content_type="model/obj" file="meshes/shower_0_visual1.obj"/>
    <mesh name="clutter/shower/0/visual2" content_type="model/obj" file="meshes/shower_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/wardrobe/0/visual0" content_type="model/obj" file="meshes/wardrobe_0_visual0.obj"/>
    <mesh name="clutter/wardrobe/0/visual1" content_type="model/obj" file="meshes/wardrobe_0_visual1.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/1/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="obj/chair/2/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/2/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/0/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="5.925 6.15 0.1" pos="4.925 5.15 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="4.975 5.2 0.025" pos="4.925 5.15 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="0.775 0.05 1.25" pos="4.575 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="2.325 0.05 1.25" pos="7.575 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="2.325 0.05 1.25" pos="7.575 1.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="1.975 0.05 1.25" pos="1.925 4.3 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="2.325 0.05 1.25" pos="7.575 4.3 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.5985 0.05 1.25" pos="0.5485 7.1 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.9265 0.05 1.25" pos="2.9735 7.1 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.075 0.05 1.25" pos="3.875 7.1 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.075 0.05 1.25" pos="5.275 7.1 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.7525 0.05 1.25" pos="6.0025 7.1 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="1.1225 0.05 1.25" pos="8.7775 7.1 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="4.975 0.05 1.25" pos="4.925 10.3 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 1.45 1.25" pos="0 5.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 1.65 1.25" pos="0 8.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 2.2 1.25" pos="3.85 2.15 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 1.45 1.25" pos="3.85 5.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 0.2465 1.25" pos="5.3 0.1965 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 0.2035 1.25" pos="5.3 1.5465 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 1.35 1.25" pos="5.3 3 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 1.45 1.25" pos="5.3 5.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 0.9 1.25" pos="9.85 0.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="0.05 1.45 1.25" pos="9.85 5.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 1.65 1.25" pos="9.85 8.7 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="4.925 1.6 0.005" pos="4.925 8.7 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-4.17444e-14 -7.4607e-14 -1.06581e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.933 0.889 0.836 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="2.275 1.4 0.005" pos="7.575 5.7 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-6.75016e-14 -5.06262e-14 -1.11022e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.911 0.791 0.704 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="2.275 0.85 0.005" pos="7.575 0.85 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-5.50671e-14 -5.9952e-15 -9.10383e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.815 0.877 0.926 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="1.925 1.4 0.005" pos="1.925 5.7 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-1.55431e-14 -4.52971e-14 -9.99201e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.789 0.836 0.854 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="0.725 3.55 0.005" pos="4.575 3.55 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room4/floor"/>
    <geom name="struct/room4/walls" pos="-1.86517e-14 -1.15463e-14 -5.10703e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.73 0.794 0.739 1" material="struct/room4/walls" mesh="struct/room4/walls"/>
    <geom name="struct/exterior/walls" pos="-2.93099e-14 -3.01981e-14 -6.66134e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="4.925 5.15 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.502 0.467 0.412" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="4.925 5.15 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.502 0.467 0.412" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="0.4975 9.337 0">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="3.05311e-16 0 -2.16493e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.525 0.43 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="-1.94289e-16 0 -3.21965e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.367 0.372 0.388 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="4.26205e-18 0 -4.02456e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.785 0.791 0.804 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.4275 0.7364 0.265" pos="0 0 0.265" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.09 0.5764 0.1447" pos="-0.3375 0 0.6747" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.4275 0.08 0.055" pos="0 -0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.4275 0.08 0.055" pos="0 0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.7333 9.337 0">
      <body name="clutter/coffee_table/0/root">
        <geom name="clutter/coffee_table/0/visual0" pos="0 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.765 0.595 0.416 1" mesh="clutter/coffee_table/0/visual0"/>
        <geom name="clutter/coffee_table/0/visual1" pos="0 0 -1.02696e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.765 0.783 0.801 1" mesh="clutter/coffee_table/0/visual1"/>
        <geom name="clutter/coffee_table/0/col0" size="0.3083 0.5578 0.015" pos="0 0 0.4006" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col1" size="0.2683 0.5178 0.01" pos="0 0 0.11" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col2" size="0.0225 0.0225 0.1928" pos="-0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col3" size="0.0225 0.0225 0.1928" pos="-0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col4" size="0.0225 0.0225 0.1928" pos="0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col5" size="0.0225 0.0225 0.1928" pos="0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.5637 8.7 0" quat="0 0 0 1">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.808 0.623 0.443 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.215 0.219 0.233 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.069 0.08 0.099 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.3276 7.4388 0">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.626 0.257 0.204 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.194 0.393 0.274 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.2079 10.0024 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.174 0.178 0.195 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.295 0.494 0.218 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.4485 4.7234 0" quat="0 0 0 1">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.942 0.956 0.923 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.228 0.23 0.247 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.47 5.6949 0" quat="0 0 0 1">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.873 0.891 0.867 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.734 0.695 0.634 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.823 0.851 0.873 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.459 6.5897 0" quat="0 0 0 1">
      <body name="obj/oven/0/root">
        <geom name="obj/oven/0/visual0" pos="-3.98986e-17 8.47033e-21 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.125 0.126 0.136 1" mesh="obj/oven/0/visual0"/>
        <geom name="obj/oven/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.557 0.574 0.599 1" mesh="obj/oven/0/visual1"/>
        <geom name="obj/oven/0/col0" size="0.31 0.2962 0.4583" pos="-0.011 0 0.4583" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.68 5.0944 0">
      <body name="obj/counter/1/root">
        <geom name="obj/counter/1/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.647 0.657 0.665 1" mesh="obj/counter/1/visual0"/>
        <geom name="obj/counter/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.582 0.586 0.565 1" mesh="obj/counter/1/visual1"/>
        <geom name="obj/counter/1/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.79 0.81 0.824 1" mesh="obj/counter/1/visual2"/>
        <geom name="obj/counter/1/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.5427 5.9905 0">
      <body name="clutter/cabinet/0/root">
        <geom name="clutter/cabinet/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.315 0.354 0.376 1" mesh="clutter/cabinet/0/visual0"/>
        <geom name="clutter/cabinet/0/visual1" pos="-4.16334e-16 -6.38378e-16 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.797 0.795 0.825 1" mesh="clutter/cabinet/0/visual1"/>
        <geom name="clutter/cabinet/0/col0" size="0.1602 0.2975 0.9028" pos="-0.0125 0 0.9028" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.1334 5.8243 0">
      <body name="obj/dining_table/0/root">
        <geom name="obj/dining_table/0/visual0" pos="0 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.456 0.289 0.172 1" mesh="obj/dining_table/0/visual0"/>
        <geom name="obj/dining_table/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.737 0.584 0.312 1" mesh="obj/dining_table/0/visual1"/>
        <geom name="obj/dining_table/0/col0" size="0.4945 0.0325" pos="0 0 0.727" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col1" size="0.06 0.2722" pos="0 0 0.4222" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col2" size="0.28 0.075" pos="0 0 0.075" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.3267 5.8243 0">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.247 0.32 0.464 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.062 0.06 0.071 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/visual2" pos="-1.38778e-16 0 -6.66134e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.711 0.558 0.311 1" mesh="obj/chair/0/visual2"/>
        <geom name="obj/chair/0/col0" size="0.2449 0.055" pos="0.0243 0 0.055" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.03 0.1477" pos="0.0243 0 0.2577" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.23 0.24 0.04" pos="0.0243 0 0.4454" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.03 0.22 0.2639" pos="-0.1957 0 0.7493" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col4" size="0.125 0.03 0.115" pos="-0.0007 -0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col5" size="0.125 0.03 0.115" pos="-0.0007 0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.2283 0.3738 0" quat="0.707107 0 0 0.707107">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.972 0.953 0.968 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.61 0.632 0.633 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.663 0.512 0.281 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.47 1.0913 0" quat="0 0 0 1">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.977 0.96 0.882 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.595 0.572 0.562 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.301 0.302 0.324 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.6565 0.5137 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/shower/0/root">
        <geom name="clutter/shower/0/visual0" pos="2.498e-16 2.498e-16 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.931 0.922 0.876 1" mesh="clutter/shower/0/visual0"/>
        <geom name="clutter/shower/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.722 0.797 0.863 1" mesh="clutter/shower/0/visual1"/>
        <geom name="clutter/shower/0/visual2" pos="-5.27356e-16 -1.05471e-15 -8.43769e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.078 0.078 0.089 1" mesh="clutter/shower/0/visual2"/>
        <geom name="clutter/shower/0/col0" size="0.4437 0.4461 0.9892" pos="0 0 0.9892" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.5382 5.382 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.745 0.593 0.407 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.959 0.941 0.941 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.338 0.342 0.355 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.4703 4.5638 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.572 0.382 0.23 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.655 0.523 0.28 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.4813 6.1148 0" quat="0 0 0 1">
      <body name="clutter/wardrobe/0/root">
        <geom name="clutter/wardrobe/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.797 0.63 0.445 1" mesh="clutter/wardrobe/0/visual0"/>
        <geom name="clutter/wardrobe/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.301 0.303 0.321 1" mesh="clutter/wardrobe/0/visual1"/>
        <geom name="clutter/wardrobe/0/col0" size="0.2912 0.5148 1.0424" pos="-0.0075 0 1.0424" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.2644 4.7491 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.236 0.311 0.458 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.278 0.367 0.541 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.774 0.613 0.436 1" mesh="obj/chair/1/visual2"/>
        <geom name="obj/chair/1/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.1418 2.8312 0">
      <body name="obj/chair/2/root">
        <geom name="obj/chair/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.73 0.571 0.403 1" mesh="obj/chair/2/visual0"/>
        <geom name="obj/chair/2/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.577 0.255 0.212 1" mesh="obj/chair/2/visual1"/>
        <geom name="obj/chair/2/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.1776 0.3388 0">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.74 0.401 0.252 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.165 0.345 0.154 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.7615 9.7454 0.4156" quat="0.810231 0 0 -0.586111">
      <body name="obj/clock/0/root">
        <geom name="obj/clock/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.576 0.388 0.232 1" mesh="obj/clock/0/visual0"/>
        <geom name="obj/clock/0/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.972 0.952 0.853 1" mesh="obj/clock/0/visual1"/>
        <geom name="obj/clock/0/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.289 0.283 0.309 1" mesh="obj/clock/0/visual2"/>
        <geom name="obj/clock/0/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.3705 5.581 0.8879" quat="0.952942 0 0 -0.303153">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.889 0.9 0.866 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.351 0.198 0.099 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.8158 5.889 0.7595" quat="0.694192 0 0 -0.71979">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.635 0.265 0.211 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
