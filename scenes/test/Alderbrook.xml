<mujoco model="Alderbrook">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.365 0.34 0.3" diffuse="0.383 0.383 0.383" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="clutter/coffee_table/0/main"/>
    <default class="clutter/rug/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/couch/1/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/oven/0/main"/>
    <default class="obj/counter/1/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="clutter/side_table/1/main"/>
    <default class="clutter/rug/1/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="clutter/cabinet/0/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/vase/1/main"/>
    <default class="obj/book/1/main"/>
    <default class="obj/vase/2/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/cup/1/main"/>
    <default class="obj/cup/2/main"/>
    <default class="obj/vase/3/main"/>
    <default class="obj/vase/4/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="wood_0" file="wood_0.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="wood_1" file="wood_1.png"/>
    <texture type="2d" colorspace="linear" name="tiles_0" file="tiles_0.png"/>
    <material name="struct/room0/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.842 0.696 0.469 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.917 0.806 0.705 1"/>
    <material name="struct/room1/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.919 0.802 0.651 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.883 0.865 0.932 1"/>
    <material name="struct/room2/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.629 0.443 0.297 1"/>
    <material name="struct/room2/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.854 0.913 0.857 1"/>
    <material name="struct/room3/floor" texture="tiles_0" texrepeat="0.833333 0.833333" texuniform="true" specular="0.1" shininess="0.2" rgba="0.619 0.741 0.785 1"/>
    <material name="struct/room3/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.929 0.863 0.767 1"/>
    <mesh name="struct/room0/walls" vertex="-0.05 4.85 0 -0.05 4.85 2.5 -0.05 4.9 0 -0.05 4.9 2.5 1.117 4.85 0 1.117 4.85 2.5 1.117 4.9 0 1.117 4.9 2.5 2.017 4.85 0 2.017 4.85 2.5 2.017 4.9 0 2.017 4.9 2.5 3.05 4.85 0 3.05 4.85 2.5 3.05 4.9 0 3.05 4.9 2.5 1.067 4.85 2.1 1.067 4.85 2.5 1.067 4.9 2.1 1.067 4.9 2.5 2.067 4.85 2.1 2.067 4.85 2.5 2.067 4.9 2.1 2.067 4.9 2.5 2.95 4.85 0 2.95 4.85 2.5 2.95 4.9 0 2.95 4.9 2.5 5.576 4.85 0 5.576 4.85 2.5 5.576 4.9 0 5.576 4.9 2.5 6.476 4.85 0 6.476 4.85 2.5 6.476 4.9 0 6.476 4.9 2.5 7.8 4.85 0 7.8 4.85 2.5 7.8 4.9 0 7.8 4.9 2.5 5.526 4.85 2.1 5.526 4.85 2.5 5.526 4.9 2.1 5.526 4.9 2.5 6.526 4.85 2.1 6.526 4.85 2.5 6.526 4.9 2.1 6.526 4.9 2.5 -0.05 8 0 -0.05 8 2.5 -0.05 8.05 0 -0.05 8.05 2.5 7.8 8 0 7.8 8 2.5 7.8 8.05 0 7.8 8.05 2.5 0 4.8 0 0 4.8 2.5 0 8.1 0 0 8.1 2.5 0.05 4.8 0 0.05 4.8 2.5 0.05 8.1 0 0.05 8.1 2.5 7.7 4.8 0 7.7 4.8 2.5 7.7 8.1 0 7.7 8.1 2.5 7.75 4.8 0 7.75 4.8 2.5 7.75 8.1 0 7.75 8.1 2.5" texcoord="2.4 0 2.4 1.25 2.425 0 2.425 1.25 2.9835 0 2.9835 1.25 3.0085 0 3.0085 1.25 3.4335 0 3.4335 1.25 3.4585 0 3.4585 1.25 3.95 0 3.95 1.25 3.975 0 3.975 1.25 2.9585 1.05 2.9585 1.25 2.9835 1.05 2.9835 1.25 3.4585 1.05 3.4585 1.25 3.4835 1.05 3.4835 1.25 3.9 0 3.9 1.25 3.925 0 3.925 1.25 5.213 0 5.213 1.25 5.238 0 5.238 1.25 5.663 0 5.663 1.25 5.688 0 5.688 1.25 6.325 0 6.325 1.25 6.35 0 6.35 1.25 5.188 1.05 5.188 1.25 5.213 1.05 5.213 1.25 5.688 1.05 5.688 1.25 5.713 1.05 5.713 1.25 3.975 0 3.975 1.25 4 0 4 1.25 7.9 0 7.9 1.25 7.925 0 7.925 1.25 2.4 0 2.4 1.25 4.05 0 4.05 1.25 2.425 0 2.425 1.25 4.075 0 4.075 1.25 6.25 0 6.25 1.25 7.9 0 7.9 1.25 6.275 0 6.275 1.25 7.925 0 7.925 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="struct/room1/walls" vertex="2.95 2.45 0 2.95 2.45 2.5 2.95 2.5 0 2.95 2.5 2.5 7.8 2.45 0 7.8 2.45 2.5 7.8 2.5 0 7.8 2.5 2.5 2.95 4.8 0 2.95 4.8 2.5 2.95 4.85 0 2.95 4.85 2.5 5.576 4.8 0 5.576 4.8 2.5 5.576 4.85 0 5.576 4.85 2.5 6.476 4.8 0 6.476 4.8 2.5 6.476 4.85 0 6.476 4.85 2.5 7.8 4.8 0 7.8 4.8 2.5 7.8 4.85 0 7.8 4.85 2.5 5.526 4.8 2.1 5.526 4.8 2.5 5.526 4.85 2.1 5.526 4.85 2.5 6.526 4.8 2.1 6.526 4.8 2.5 6.526 4.85 2.1 6.526 4.85 2.5 3 2.4 0 3 2.4 2.5 3 4.9 0 3 4.9 2.5 3.05 2.4 0 3.05 2.4 2.5 3.05 4.9 0 3.05 4.9 2.5 7.7 2.4 0 7.7 2.4 2.5 7.7 4.9 0 7.7 4.9 2.5 7.75 2.4 0 7.75 2.4 2.5 7.75 4.9 0 7.75 4.9 2.5" texcoord="2.7 0 2.7 1.25 2.725 0 2.725 1.25 5.125 0 5.125 1.25 5.15 0 5.15 1.25 3.875 0 3.875 1.25 3.9 0 3.9 1.25 5.188 0 5.188 1.25 5.213 0 5.213 1.25 5.638 0 5.638 1.25 5.663 0 5.663 1.25 6.3 0 6.3 1.25 6.325 0 6.325 1.25 5.163 1.05 5.163 1.25 5.188 1.05 5.188 1.25 5.663 1.05 5.663 1.25 5.688 1.05 5.688 1.25 2.7 0 2.7 1.25 3.95 0 3.95 1.25 2.725 0 2.725 1.25 3.975 0 3.975 1.25 5.05 0 5.05 1.25 6.3 0 6.3 1.25 5.075 0 5.075 1.25 6.325 0 6.325 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="-0.05 1.7 0 -0.05 1.7 2.5 -0.05 1.75 0 -0.05 1.75 2.5 1.576 1.7 0 1.576 1.7 2.5 1.576 1.75 0 1.576 1.75 2.5 2.476 1.7 0 2.476 1.7 2.5 2.476 1.75 0 2.476 1.75 2.5 3.05 1.7 0 3.05 1.7 2.5 3.05 1.75 0 3.05 1.75 2.5 1.526 1.7 2.1 1.526 1.7 2.5 1.526 1.75 2.1 1.526 1.75 2.5 2.526 1.7 2.1 2.526 1.7 2.5 2.526 1.75 2.1 2.526 1.75 2.5 -0.05 4.8 0 -0.05 4.8 2.5 -0.05 4.85 0 -0.05 4.85 2.5 1.117 4.8 0 1.117 4.8 2.5 1.117 4.85 0 1.117 4.85 2.5 2.017 4.8 0 2.017 4.8 2.5 2.017 4.85 0 2.017 4.85 2.5 3.05 4.8 0 3.05 4.8 2.5 3.05 4.85 0 3.05 4.85 2.5 1.067 4.8 2.1 1.067 4.8 2.5 1.067 4.85 2.1 1.067 4.85 2.5 2.067 4.8 2.1 2.067 4.8 2.5 2.067 4.85 2.1 2.067 4.85 2.5 0 1.65 0 0 1.65 2.5 0 4.9 0 0 4.9 2.5 0.05 1.65 0 0.05 1.65 2.5 0.05 4.9 0 0.05 4.9 2.5 2.95 1.65 0 2.95 1.65 2.5 2.95 2.5 0 2.95 2.5 2.5 3 1.65 0 3 1.65 2.5 3 2.5 0 3 2.5 2.5 2.95 2.4 0 2.95 2.4 2.5 2.95 4.9 0 2.95 4.9 2.5 3 2.4 0 3 2.4 2.5 3 4.9 0 3 4.9 2.5" texcoord="0.825 0 0.825 1.25 0.85 0 0.85 1.25 1.638 0 1.638 1.25 1.663 0 1.663 1.25 2.088 0 2.088 1.25 2.113 0 2.113 1.25 2.375 0 2.375 1.25 2.4 0 2.4 1.25 1.613 1.05 1.613 1.25 1.638 1.05 1.638 1.25 2.113 1.05 2.113 1.25 2.138 1.05 2.138 1.25 2.375 0 2.375 1.25 2.4 0 2.4 1.25 2.9585 0 2.9585 1.25 2.9835 0 2.9835 1.25 3.4085 0 3.4085 1.25 3.4335 0 3.4335 1.25 3.925 0 3.925 1.25 3.95 0 3.95 1.25 2.9335 1.05 2.9335 1.25 2.9585 1.05 2.9585 1.25 3.4335 1.05 3.4335 1.25 3.4585 1.05 3.4585 1.25 0.825 0 0.825 1.25 2.45 0 2.45 1.25 0.85 0 0.85 1.25 2.475 0 2.475 1.25 2.3 0 2.3 1.25 2.725 0 2.725 1.25 2.325 0 2.325 1.25 2.75 0 2.75 1.25 2.675 0 2.675 1.25 3.925 0 3.925 1.25 2.7 0 2.7 1.25 3.95 0 3.95 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="struct/room3/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 3.05 0 0 3.05 0 2.5 3.05 0.05 0 3.05 0.05 2.5 -0.05 1.65 0 -0.05 1.65 2.5 -0.05 1.7 0 -0.05 1.7 2.5 1.576 1.65 0 1.576 1.65 2.5 1.576 1.7 0 1.576 1.7 2.5 2.476 1.65 0 2.476 1.65 2.5 2.476 1.7 0 2.476 1.7 2.5 3.05 1.65 0 3.05 1.65 2.5 3.05 1.7 0 3.05 1.7 2.5 1.526 1.65 2.1 1.526 1.65 2.5 1.526 1.7 2.1 1.526 1.7 2.5 2.526 1.65 2.1 2.526 1.65 2.5 2.526 1.7 2.1 2.526 1.7 2.5 0 -0.05 0 0 -0.05 2.5 0 1.75 0 0 1.75 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 1.75 0 0.05 1.75 2.5 2.95 -0.05 0 2.95 -0.05 2.5 2.95 1.75 0 2.95 1.75 2.5 3 -0.05 0 3 -0.05 2.5 3 1.75 0 3 1.75 2.5" texcoord="-0.025 0 -0.025 1.25 0 0 0 1.25 1.525 0 1.525 1.25 1.55 0 1.55 1.25 0.8 0 0.8 1.25 0.825 0 0.825 1.25 1.613 0 1.613 1.25 1.638 0 1.638 1.25 2.063 0 2.063 1.25 2.088 0 2.088 1.25 2.35 0 2.35 1.25 2.375 0 2.375 1.25 1.588 1.05 1.588 1.25 1.613 1.05 1.613 1.25 2.088 1.05 2.088 1.25 2.113 1.05 2.113 1.25 -0.025 0 -0.025 1.25 0.875 0 0.875 1.25 0 0 0 1.25 0.9 0 0.9 1.25 1.45 0 1.45 1.25 2.35 0 2.35 1.25 1.475 0 1.475 1.25 2.375 0 2.375 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 3.05 -0.05 0 3.05 -0.05 2.5 3.05 0 0 3.05 0 2.5 2.95 2.4 0 2.95 2.4 2.5 2.95 2.45 0 2.95 2.45 2.5 7.8 2.4 0 7.8 2.4 2.5 7.8 2.45 0 7.8 2.45 2.5 -0.05 8.05 0 -0.05 8.05 2.5 -0.05 8.1 0 -0.05 8.1 2.5 7.8 8.05 0 7.8 8.05 2.5 7.8 8.1 0 7.8 8.1 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 1.75 0 -0.05 1.75 2.5 0 -0.05 0 0 -0.05 2.5 0 1.75 0 0 1.75 2.5 -0.05 1.65 0 -0.05 1.65 2.5 -0.05 4.9 0 -0.05 4.9 2.5 0 1.65 0 0 1.65 2.5 0 4.9 0 0 4.9 2.5 -0.05 4.8 0 -0.05 4.8 2.5 -0.05 8.1 0 -0.05 8.1 2.5 0 4.8 0 0 4.8 2.5 0 8.1 0 0 8.1 2.5 3 -0.05 0 3 -0.05 2.5 3 1.75 0 3 1.75 2.5 3.05 -0.05 0 3.05 -0.05 2.5 3.05 1.75 0 3.05 1.75 2.5 3 1.65 0 3 1.65 2.5 3 2.5 0 3 2.5 2.5 3.05 1.65 0 3.05 1.65 2.5 3.05 2.5 0 3.05 2.5 2.5 7.75 2.4 0 7.75 2.4 2.5 7.75 4.9 0 7.75 4.9 2.5 7.8 2.4 0 7.8 2.4 2.5 7.8 4.9 0 7.8 4.9 2.5 7.75 4.8 0 7.75 4.8 2.5 7.75 8.1 0 7.75 8.1 2.5 7.8 4.8 0 7.8 4.8 2.5 7.8 8.1 0 7.8 8.1 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="clutter/coffee_table/0/visual0" content_type="model/obj" file="meshes/coffee_table_0_visual0.obj"/>
    <mesh name="clutter/coffee_table/0/visual1" content_type="model/obj" file="meshes/coffee_table_0_visual1.obj"/>
    <mesh name="clutter/rug/0/visual0" content_type="model/obj" file="meshes/rug_1_visual0.obj"/>
    <mesh name="clutter/rug/0/visual1" content_type="model/obj" file="meshes/rug_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/couch/1/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/1/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/1/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/1/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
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
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/side_table/1/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/1/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/rug/1/visual0" content_type="model/obj" file="meshes/rug_1_visual0.obj"/>
    <mesh name="clutter/rug/1/visual1" content_type="model/obj" file="meshes/rug_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="clutter/cabinet/0/visual0" content_type="model/obj" file="meshes/cabinet_1_visual0.obj"/>
    <mesh name="clutter/cabinet/0/visual1" content_type="model/obj" file="meshes/cabinet_1_visual1.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/0/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/vase/1/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/1/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/book/1/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/1/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/1/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/vase/2/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/2/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/cup/1/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/1/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/cup/2/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/2/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/vase/3/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/vase/4/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="4.875 5.025 0.1" pos="3.875 4.025 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="3.925 4.075 0.025" pos="3.875 4.025 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.55 0.05 1.25" pos="1.5 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="0.813 0.05 1.25" pos="0.763 1.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="0.287 0.05 1.25" pos="2.763 1.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="2.425 0.05 1.25" pos="5.375 2.45 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.5835 0.05 1.25" pos="0.5335 4.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.5165 0.05 1.25" pos="2.5335 4.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="1.313 0.05 1.25" pos="4.263 4.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.662 0.05 1.25" pos="7.138 4.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="3.925 0.05 1.25" pos="3.875 8.05 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.05 0.9 1.25" pos="0 0.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.05 1.625 1.25" pos="0 3.275 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.05 1.65 1.25" pos="0 6.45 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 0.9 1.25" pos="3 0.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 0.425 1.25" pos="3 2.075 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 1.25 1.25" pos="3 3.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 1.25 1.25" pos="7.75 3.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 1.65 1.25" pos="7.75 6.45 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="3.875 1.6 0.005" pos="3.875 6.45 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-3.41949e-14 -5.77316e-14 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.917 0.806 0.705 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="2.375 1.2 0.005" pos="5.375 3.65 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-4.52971e-14 -3.06422e-14 -1.06581e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.883 0.865 0.932 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.5 1.575 0.005" pos="1.5 3.275 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-1.31006e-14 -2.88658e-14 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.854 0.913 0.857 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="1.5 0.85 0.005" pos="1.5 0.85 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-7.32747e-15 -3.9968e-15 -6.21725e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.929 0.863 0.767 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/exterior/walls" pos="-3.10862e-14 -4.08562e-14 -1.11022e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="3.875 4.025 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.457 0.425 0.375" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="3.875 4.025 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.457 0.425 0.375" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="7.223 6.945 0" quat="0 0 0 1">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="4.02456e-16 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.598 0.502 0.251 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="1.51788e-17 0 -2.88658e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.687 0.578 0.287 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="0 0 -2.63678e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.556 0.383 0.226 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.457 1.0234 0.26" pos="0 0 0.26" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.175 0.8434 0.158" pos="-0.282 0 0.678" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.457 0.09 0.055" pos="0 -0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.457 0.09 0.055" pos="0 0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.9577 6.945 0" quat="0 0 0 -1">
      <body name="clutter/coffee_table/0/root">
        <geom name="clutter/coffee_table/0/visual0" pos="0 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.324 0.215 0.138 1" mesh="clutter/coffee_table/0/visual0"/>
        <geom name="clutter/coffee_table/0/visual1" pos="0 0 -1.02696e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.083 0.083 0.093 1" mesh="clutter/coffee_table/0/visual1"/>
        <geom name="clutter/coffee_table/0/col0" size="0.3083 0.5578 0.015" pos="0 0 0.4006" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col1" size="0.2683 0.5178 0.01" pos="0 0 0.11" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col2" size="0.0225 0.0225 0.1928" pos="-0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col3" size="0.0225 0.0225 0.1928" pos="-0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col4" size="0.0225 0.0225 0.1928" pos="0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col5" size="0.0225 0.0225 0.1928" pos="0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.8394 6.8134 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/rug/0/root">
        <geom name="clutter/rug/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.355 0.363 0.379 1" mesh="clutter/rug/0/visual0"/>
        <geom name="clutter/rug/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.691 0.632 0.553 1" mesh="clutter/rug/0/visual1"/>
      </body>
    </frame>
    <frame pos="0.27 6.45 0">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.837 0.863 0.873 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.057 0.058 0.066 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.096 0.106 0.146 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.8815 7.523 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/couch/1/root">
        <geom name="obj/couch/1/visual0" pos="4.02456e-16 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.43 0.443 0.484 1" mesh="obj/couch/1/visual0"/>
        <geom name="obj/couch/1/visual1" pos="1.51788e-17 0 -2.88658e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.556 0.58 0.612 1" mesh="obj/couch/1/visual1"/>
        <geom name="obj/couch/1/visual2" pos="0 0 -2.63678e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.33 0.217 0.139 1" mesh="obj/couch/1/visual2"/>
        <geom name="obj/couch/1/col0" size="0.457 1.0234 0.26" pos="0 0 0.26" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col1" size="0.175 0.8434 0.158" pos="-0.282 0 0.678" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col2" size="0.457 0.09 0.055" pos="0 -0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col3" size="0.457 0.09 0.055" pos="0 0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.966 5.2991 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.64 0.57 0.465 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.646 0.571 0.465 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.761 0.589 0.415 1" mesh="obj/chair/0/visual2"/>
        <geom name="obj/chair/0/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.3962 5.2991 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.717 0.645 0.562 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.8 0.732 0.626 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.659 0.478 0.307 1" mesh="obj/chair/1/visual2"/>
        <geom name="obj/chair/1/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.4962 5.1038 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.821 0.777 0.722 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.199 0.392 0.279 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.5236 2.8515 0" quat="0.707107 0 0 0.707107">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.734 0.744 0.761 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.062 0.061 0.073 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.4951 2.83 0" quat="0.707107 0 0 0.707107">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.53 0.607 0.505 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.387 0.368 0.35 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.799 0.814 0.835 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.3899 2.841 0" quat="0.707107 0 0 0.707107">
      <body name="obj/oven/0/root">
        <geom name="obj/oven/0/visual0" pos="-3.98986e-17 8.47033e-21 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.743 0.74 0.755 1" mesh="obj/oven/0/visual0"/>
        <geom name="obj/oven/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.873 0.872 0.859 1" mesh="obj/oven/0/visual1"/>
        <geom name="obj/oven/0/col0" size="0.31 0.2962 0.4583" pos="-0.011 0 0.4583" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.8685 2.83 0" quat="0.707107 0 0 0.707107">
      <body name="obj/counter/1/root">
        <geom name="obj/counter/1/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.888 0.852 0.795 1" mesh="obj/counter/1/visual0"/>
        <geom name="obj/counter/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.59 0.582 0.57 1" mesh="obj/counter/1/visual1"/>
        <geom name="obj/counter/1/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.307 0.311 0.334 1" mesh="obj/counter/1/visual2"/>
        <geom name="obj/counter/1/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.082 3.3108 0">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.556 0.373 0.221 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.88 0.826 0.738 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.708 0.664 0.562 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2638 2.2429 0">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.647 0.474 0.307 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.304 0.307 0.324 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2638 4.3787 0">
      <body name="clutter/side_table/1/root">
        <geom name="clutter/side_table/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.845 0.715 0.564 1" mesh="clutter/side_table/1/visual0"/>
        <geom name="clutter/side_table/1/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.703 0.699 0.735 1" mesh="clutter/side_table/1/visual1"/>
        <geom name="clutter/side_table/1/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.082 3.3108 0">
      <body name="clutter/rug/1/root">
        <geom name="clutter/rug/1/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.338 0.331 0.349 1" mesh="clutter/rug/1/visual0"/>
        <geom name="clutter/rug/1/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.346 0.343 0.369 1" mesh="clutter/rug/1/visual1"/>
      </body>
    </frame>
    <frame pos="1.4281 0.3738 0" quat="0.707107 0 0 0.707107">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.973 0.963 0.911 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.209 0.287 0.427 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.288 0.293 0.309 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.62 0.5653 0" quat="0 0 0 1">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.89 0.893 0.881 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.859 0.859 0.813 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.291 0.293 0.309 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2427 0.4274 0">
      <body name="clutter/cabinet/0/root">
        <geom name="clutter/cabinet/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.874 0.859 0.84 1" mesh="clutter/cabinet/0/visual0"/>
        <geom name="clutter/cabinet/0/visual1" pos="-4.16334e-16 -6.38378e-16 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.306 0.304 0.322 1" mesh="clutter/cabinet/0/visual1"/>
        <geom name="clutter/cabinet/0/col0" size="0.1602 0.2975 0.9028" pos="-0.0125 0 0.9028" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.0735 7.2914 0.4156" quat="0.884745 0 0 -0.466076">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.159 0.363 0.212 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.71 0.569 0.409 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.874 0.856 0.775 1" mesh="obj/book/0/visual2"/>
        <geom name="obj/book/0/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.9926 6.5732 0.4156" quat="0.717528 0 0 0.69653">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.192 0.191 0.214 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.8036 7.1627 0.4156" quat="0.914409 0 0 0.404791">
      <body name="obj/vase/1/root">
        <geom name="obj/vase/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.932 0.916 0.901 1" mesh="obj/vase/1/visual0"/>
        <geom name="obj/vase/1/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.2 0.394 0.275 1" mesh="obj/vase/1/visual1"/>
        <geom name="obj/vase/1/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.0852 6.8914 0.4156" quat="0.987857 0 0 -0.155368">
      <body name="obj/book/1/root">
        <geom name="obj/book/1/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.392 0.116 0.097 1" mesh="obj/book/1/visual0"/>
        <geom name="obj/book/1/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.552 0.334 0.18 1" mesh="obj/book/1/visual1"/>
        <geom name="obj/book/1/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.915 0.877 0.782 1" mesh="obj/book/1/visual2"/>
        <geom name="obj/book/1/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.9299 2.8953 0.8879" quat="0.906575 0 0 0.422045">
      <body name="obj/vase/2/root">
        <geom name="obj/vase/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.91 0.912 0.872 1" mesh="obj/vase/2/visual0"/>
        <geom name="obj/vase/2/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.198 0.402 0.278 1" mesh="obj/vase/2/visual1"/>
        <geom name="obj/vase/2/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.3617 2.7129 0.8879" quat="0.905814 0 0 0.423676">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.695 0.384 0.242 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.244 0.136 0.068 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.3295 2.8906 0.8879" quat="0.917618 0 0 0.397463">
      <body name="obj/cup/1/root">
        <geom name="obj/cup/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.877 0.856 0.766 1" mesh="obj/cup/1/visual0"/>
        <geom name="obj/cup/1/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.18 0.1 0.049 1" mesh="obj/cup/1/visual1"/>
        <geom name="obj/cup/1/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.606 2.9098 0.8879" quat="0.611374 0 0 -0.791341">
      <body name="obj/cup/2/root">
        <geom name="obj/cup/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.811 0.772 0.715 1" mesh="obj/cup/2/visual0"/>
        <geom name="obj/cup/2/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.348 0.198 0.101 1" mesh="obj/cup/2/visual1"/>
        <geom name="obj/cup/2/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2922 2.1807 0.5462" quat="0.837775 0 0 -0.546015">
      <body name="obj/vase/3/root">
        <geom name="obj/vase/3/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.967 0.946 0.93 1" mesh="obj/vase/3/visual0"/>
        <geom name="obj/vase/3/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2482 4.3346 0.5462" quat="0.996822 0 0 -0.0796655">
      <body name="obj/vase/4/root">
        <geom name="obj/vase/4/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.298 0.448 0.38 1" mesh="obj/vase/4/visual0"/>
        <geom name="obj/vase/4/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
