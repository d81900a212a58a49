<mujoco model="Fenwick">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.334 0.349 0.363" diffuse="0.329 0.329 0.329" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="clutter/coffee_table/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/couch/1/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/1/main"/>
    <default class="clutter/rug/0/main"/>
    <default class="clutter/wardrobe/0/main"/>
    <default class="clutter/dresser/0/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="clutter/table_lamp/0/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="wood_1" file="wood_1.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_1" file="tiles_1.png"/>
    <texture type="2d" colorspace="linear" name="carpet_0" file="carpet_0.png"/>
    <material name="struct/room0/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.754 0.533 0.35 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.941 0.865 0.778 1"/>
    <material name="struct/room1/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.934 0.928 0.907 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.695 0.77 0.836 1"/>
    <material name="struct/room2/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.444 0.501 0.658 1"/>
    <material name="struct/room2/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.818 0.867 0.919 1"/>
    <material name="struct/room3/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.629 0.7 0.805 1"/>
    <material name="struct/room3/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.791 0.855 0.876 1"/>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 4.05 0 0 4.05 0 2.5 4.05 0.05 0 4.05 0.05 2.5 -0.05 5.5 0 -0.05 5.5 2.5 -0.05 5.55 0 -0.05 5.55 2.5 2.251 5.5 0 2.251 5.5 2.5 2.251 5.55 0 2.251 5.55 2.5 3.151 5.5 0 3.151 5.5 2.5 3.151 5.55 0 3.151 5.55 2.5 4.05 5.5 0 4.05 5.5 2.5 4.05 5.55 0 4.05 5.55 2.5 2.201 5.5 2.1 2.201 5.5 2.5 2.201 5.55 2.1 2.201 5.55 2.5 3.201 5.5 2.1 3.201 5.5 2.5 3.201 5.55 2.1 3.201 5.55 2.5 0 -0.05 0 0 -0.05 2.5 0 5.6 0 0 5.6 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 5.6 0 0.05 5.6 2.5 3.95 -0.05 0 3.95 -0.05 2.5 3.95 0.386 0 3.95 0.386 2.5 4 -0.05 0 4 -0.05 2.5 4 0.386 0 4 0.386 2.5 3.95 1.286 0 3.95 1.286 2.5 3.95 3.25 0 3.95 3.25 2.5 4 1.286 0 4 1.286 2.5 4 3.25 0 4 3.25 2.5 3.95 0.336 2.1 3.95 0.336 2.5 3.95 1.336 2.1 3.95 1.336 2.5 4 0.336 2.1 4 0.336 2.5 4 1.336 2.1 4 1.336 2.5 3.95 3.15 0 3.95 3.15 2.5 3.95 3.637 0 3.95 3.637 2.5 4 3.15 0 4 3.15 2.5 4 3.637 0 4 3.637 2.5 3.95 4.537 0 3.95 4.537 2.5 3.95 4.95 0 3.95 4.95 2.5 4 4.537 0 4 4.537 2.5 4 4.95 0 4 4.95 2.5 3.95 3.587 2.1 3.95 3.587 2.5 3.95 4.587 2.1 3.95 4.587 2.5 4 3.587 2.1 4 3.587 2.5 4 4.587 2.1 4 4.587 2.5 3.95 4.85 0 3.95 4.85 2.5 3.95 5.6 0 3.95 5.6 2.5 4 4.85 0 4 4.85 2.5 4 5.6 0 4 5.6 2.5" texcoord="-0.025 0 -0.025 1.25 0 0 0 1.25 2.025 0 2.025 1.25 2.05 0 2.05 1.25 2.725 0 2.725 1.25 2.75 0 2.75 1.25 3.8755 0 3.8755 1.25 3.9005 0 3.9005 1.25 4.3255 0 4.3255 1.25 4.3505 0 4.3505 1.25 4.775 0 4.775 1.25 4.8 0 4.8 1.25 3.8505 1.05 3.8505 1.25 3.8755 1.05 3.8755 1.25 4.3505 1.05 4.3505 1.25 4.3755 1.05 4.3755 1.25 -0.025 0 -0.025 1.25 2.8 0 2.8 1.25 0 0 0 1.25 2.825 0 2.825 1.25 1.95 0 1.95 1.25 2.168 0 2.168 1.25 1.975 0 1.975 1.25 2.193 0 2.193 1.25 2.618 0 2.618 1.25 3.6 0 3.6 1.25 2.643 0 2.643 1.25 3.625 0 3.625 1.25 2.143 1.05 2.143 1.25 2.643 1.05 2.643 1.25 2.168 1.05 2.168 1.25 2.668 1.05 2.668 1.25 3.55 0 3.55 1.25 3.7935 0 3.7935 1.25 3.575 0 3.575 1.25 3.8185 0 3.8185 1.25 4.2435 0 4.2435 1.25 4.45 0 4.45 1.25 4.2685 0 4.2685 1.25 4.475 0 4.475 1.25 3.7685 1.05 3.7685 1.25 4.2685 1.05 4.2685 1.25 3.7935 1.05 3.7935 1.25 4.2935 1.05 4.2935 1.25 4.4 0 4.4 1.25 4.775 0 4.775 1.25 4.425 0 4.425 1.25 4.8 0 4.8 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94"/>
    <mesh name="struct/room1/walls" vertex="-0.05 5.55 0 -0.05 5.55 2.5 -0.05 5.6 0 -0.05 5.6 2.5 2.251 5.55 0 2.251 5.55 2.5 2.251 5.6 0 2.251 5.6 2.5 3.151 5.55 0 3.151 5.55 2.5 3.151 5.6 0 3.151 5.6 2.5 4.05 5.55 0 4.05 5.55 2.5 4.05 5.6 0 4.05 5.6 2.5 2.201 5.55 2.1 2.201 5.55 2.5 2.201 5.6 2.1 2.201 5.6 2.5 3.201 5.55 2.1 3.201 5.55 2.5 3.201 5.6 2.1 3.201 5.6 2.5 -0.05 7.9 0 -0.05 7.9 2.5 -0.05 7.95 0 -0.05 7.95 2.5 4.05 7.9 0 4.05 7.9 2.5 4.05 7.95 0 4.05 7.95 2.5 0 5.5 0 0 5.5 2.5 0 8 0 0 8 2.5 0.05 5.5 0 0.05 5.5 2.5 0.05 8 0 0.05 8 2.5 3.95 5.5 0 3.95 5.5 2.5 3.95 8 0 3.95 8 2.5 4 5.5 0 4 5.5 2.5 4 8 0 4 8 2.5" texcoord="2.75 0 2.75 1.25 2.775 0 2.775 1.25 3.9005 0 3.9005 1.25 3.9255 0 3.9255 1.25 4.3505 0 4.3505 1.25 4.3755 0 4.3755 1.25 4.8 0 4.8 1.25 4.825 0 4.825 1.25 3.8755 1.05 3.8755 1.25 3.9005 1.05 3.9005 1.25 4.3755 1.05 4.3755 1.25 4.4005 1.05 4.4005 1.25 3.925 0 3.925 1.25 3.95 0 3.95 1.25 5.975 0 5.975 1.25 6 0 6 1.25 2.75 0 2.75 1.25 4 0 4 1.25 2.775 0 2.775 1.25 4.025 0 4.025 1.25 4.725 0 4.725 1.25 5.975 0 5.975 1.25 4.75 0 4.75 1.25 6 0 6 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="3.95 0 0 3.95 0 2.5 3.95 0.05 0 3.95 0.05 2.5 7.8 0 0 7.8 0 2.5 7.8 0.05 0 7.8 0.05 2.5 3.95 3.15 0 3.95 3.15 2.5 3.95 3.2 0 3.95 3.2 2.5 7.8 3.15 0 7.8 3.15 2.5 7.8 3.2 0 7.8 3.2 2.5 4 -0.05 0 4 -0.05 2.5 4 0.386 0 4 0.386 2.5 4.05 -0.05 0 4.05 -0.05 2.5 4.05 0.386 0 4.05 0.386 2.5 4 1.286 0 4 1.286 2.5 4 3.25 0 4 3.25 2.5 4.05 1.286 0 4.05 1.286 2.5 4.05 3.25 0 4.05 3.25 2.5 4 0.336 2.1 4 0.336 2.5 4 1.336 2.1 4 1.336 2.5 4.05 0.336 2.1 4.05 0.336 2.5 4.05 1.336 2.1 4.05 1.336 2.5 7.7 -0.05 0 7.7 -0.05 2.5 7.7 3.25 0 7.7 3.25 2.5 7.75 -0.05 0 7.75 -0.05 2.5 7.75 3.25 0 7.75 3.25 2.5" texcoord="1.975 0 1.975 1.25 2 0 2 1.25 3.9 0 3.9 1.25 3.925 0 3.925 1.25 3.55 0 3.55 1.25 3.575 0 3.575 1.25 5.475 0 5.475 1.25 5.5 0 5.5 1.25 1.975 0 1.975 1.25 2.193 0 2.193 1.25 2 0 2 1.25 2.218 0 2.218 1.25 2.643 0 2.643 1.25 3.625 0 3.625 1.25 2.668 0 2.668 1.25 3.65 0 3.65 1.25 2.168 1.05 2.168 1.25 2.668 1.05 2.668 1.25 2.193 1.05 2.193 1.25 2.693 1.05 2.693 1.25 3.825 0 3.825 1.25 5.475 0 5.475 1.25 3.85 0 3.85 1.25 5.5 0 5.5 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="3.95 3.2 0 3.95 3.2 2.5 3.95 3.25 0 3.95 3.25 2.5 7.8 3.2 0 7.8 3.2 2.5 7.8 3.25 0 7.8 3.25 2.5 3.95 4.85 0 3.95 4.85 2.5 3.95 4.9 0 3.95 4.9 2.5 7.8 4.85 0 7.8 4.85 2.5 7.8 4.9 0 7.8 4.9 2.5 4 3.15 0 4 3.15 2.5 4 3.637 0 4 3.637 2.5 4.05 3.15 0 4.05 3.15 2.5 4.05 3.637 0 4.05 3.637 2.5 4 4.537 0 4 4.537 2.5 4 4.95 0 4 4.95 2.5 4.05 4.537 0 4.05 4.537 2.5 4.05 4.95 0 4.05 4.95 2.5 4 3.587 2.1 4 3.587 2.5 4 4.587 2.1 4 4.587 2.5 4.05 3.587 2.1 4.05 3.587 2.5 4.05 4.587 2.1 4.05 4.587 2.5 7.7 3.15 0 7.7 3.15 2.5 7.7 4.95 0 7.7 4.95 2.5 7.75 3.15 0 7.75 3.15 2.5 7.75 4.95 0 7.75 4.95 2.5" texcoord="3.575 0 3.575 1.25 3.6 0 3.6 1.25 5.5 0 5.5 1.25 5.525 0 5.525 1.25 4.4 0 4.4 1.25 4.425 0 4.425 1.25 6.325 0 6.325 1.25 6.35 0 6.35 1.25 3.575 0 3.575 1.25 3.8185 0 3.8185 1.25 3.6 0 3.6 1.25 3.8435 0 3.8435 1.25 4.2685 0 4.2685 1.25 4.475 0 4.475 1.25 4.2935 0 4.2935 1.25 4.5 0 4.5 1.25 3.7935 1.05 3.7935 1.25 4.2935 1.05 4.2935 1.25 3.8185 1.05 3.8185 1.25 4.3185 1.05 4.3185 1.25 5.425 0 5.425 1.25 6.325 0 6.325 1.25 5.45 0 5.45 1.25 6.35 0 6.35 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 4.05 -0.05 0 4.05 -0.05 2.5 4.05 0 0 4.05 0 2.5 3.95 -0.05 0 3.95 -0.05 2.5 3.95 0 0 3.95 0 2.5 7.8 -0.05 0 7.8 -0.05 2.5 7.8 0 0 7.8 0 2.5 3.95 4.9 0 3.95 4.9 2.5 3.95 4.95 0 3.95 4.95 2.5 7.8 4.9 0 7.8 4.9 2.5 7.8 4.95 0 7.8 4.95 2.5 -0.05 7.95 0 -0.05 7.95 2.5 -0.05 8 0 -0.05 8 2.5 4.05 7.95 0 4.05 7.95 2.5 4.05 8 0 4.05 8 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 5.6 0 -0.05 5.6 2.5 0 -0.05 0 0 -0.05 2.5 0 5.6 0 0 5.6 2.5 -0.05 5.5 0 -0.05 5.5 2.5 -0.05 8 0 -0.05 8 2.5 0 5.5 0 0 5.5 2.5 0 8 0 0 8 2.5 4 4.85 0 4 4.85 2.5 4 5.6 0 4 5.6 2.5 4.05 4.85 0 4.05 4.85 2.5 4.05 5.6 0 4.05 5.6 2.5 4 5.5 0 4 5.5 2.5 4 8 0 4 8 2.5 4.05 5.5 0 4.05 5.5 2.5 4.05 8 0 4.05 8 2.5 7.75 -0.05 0 7.75 -0.05 2.5 7.75 3.25 0 7.75 3.25 2.5 7.8 -0.05 0 7.8 -0.05 2.5 7.8 3.25 0 7.8 3.25 2.5 7.75 3.15 0 7.75 3.15 2.5 7.75 4.95 0 7.75 4.95 2.5 7.8 3.15 0 7.8 3.15 2.5 7.8 4.95 0 7.8 4.95 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="clutter/coffee_table/0/visual0" content_type="model/obj" file="meshes/coffee_table_0_visual0.obj"/>
    <mesh name="clutter/coffee_table/0/visual1" content_type="model/obj" file="meshes/coffee_table_0_visual1.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="obj/couch/1/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/1/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/1/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="clutter/side_table/1/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/1/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/rug/0/visual0" content_type="model/obj" file="meshes/rug_0_visual0.obj"/>
    <mesh name="clutter/rug/0/visual1" content_type="model/obj" file="meshes/rug_0_visual1.obj"/>
    <mesh name="clutter/wardrobe/0/visual0" content_type="model/obj" file="meshes/wardrobe_1_visual0.obj"/>
    <mesh name="clutter/wardrobe/0/visual1" content_type="model/obj" file="meshes/wardrobe_1_visual1.obj"/>
    <mesh name="clutter/wardrobe/0/visual2" content_type="model/obj" file="meshes/wardrobe_1_visual2.obj"/>
    <mesh name="clutter/dresser/0/visual0" content_type="model/obj" file="meshes/dresser_0_visual0.obj"/>
    <mesh name="clutter/dresser/0/visual1" content_type="model/obj" file="meshes/dresser_0_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="clutter/table_lamp/0/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/0/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="4.875 4.975 0.1" pos="3.875 3.975 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="3.925 4.025 0.025" pos="3.875 3.975 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="2.05 0.05 1.25" pos="2 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.925 0.05 1.25" pos="5.875 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="1.925 0.05 1.25" pos="5.875 3.2 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="1.925 0.05 1.25" pos="5.875 4.9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="1.1505 0.05 1.25" pos="1.1005 5.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.4495 0.05 1.25" pos="3.6005 5.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="2.05 0.05 1.25" pos="2 7.95 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.05 2.825 1.25" pos="0 2.775 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.05 1.25 1.25" pos="0 6.75 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.05 0.218 1.25" pos="4 0.168 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.05 0.982 1.25" pos="4 2.268 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.05 0.2435 1.25" pos="4 3.3935 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 0.2065 1.25" pos="4 4.7435 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 0.375 1.25" pos="4 5.225 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 1.25 1.25" pos="4 6.75 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 1.65 1.25" pos="7.75 1.6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 0.9 1.25" pos="7.75 4.05 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="2 2.775 0.005" pos="2 2.775 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-1.19904e-14 -1.68754e-14 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.941 0.865 0.778 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="2 1.2 0.005" pos="2 6.75 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-1.57652e-14 -5.41789e-14 -9.99201e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.695 0.77 0.836 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.875 1.6 0.005" pos="5.875 1.6 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-5.24025e-14 -1.44329e-14 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.818 0.867 0.919 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="1.875 0.85 0.005" pos="5.875 4.05 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-4.26326e-14 -2.84217e-14 -9.10383e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.791 0.855 0.876 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/exterior/walls" pos="-2.75335e-14 -2.70894e-14 -9.99201e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="3.875 3.975 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.361 0.377 0.393" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="3.875 3.975 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.361 0.377 0.393" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="2.1089 0.527 0" quat="0.707107 0 0 0.707107">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="4.02456e-16 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.576 0.254 0.21 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="1.51788e-17 0 -2.88658e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.658 0.294 0.241 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="0 0 -2.63678e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.775 0.613 0.426 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.457 1.0234 0.26" pos="0 0 0.26" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.175 0.8434 0.158" pos="-0.282 0 0.678" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.457 0.09 0.055" pos="0 -0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.457 0.09 0.055" pos="0 0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.1089 1.7923 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/coffee_table/0/root">
        <geom name="clutter/coffee_table/0/visual0" pos="0 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.34 0.228 0.144 1" mesh="clutter/coffee_table/0/visual0"/>
        <geom name="clutter/coffee_table/0/visual1" pos="0 0 -1.02696e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.712 0.723 0.728 1" mesh="clutter/coffee_table/0/visual1"/>
        <geom name="clutter/coffee_table/0/col0" size="0.3083 0.5578 0.015" pos="0 0 0.4006" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col1" size="0.2683 0.5178 0.01" pos="0 0 0.11" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col2" size="0.0225 0.0225 0.1928" pos="-0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col3" size="0.0225 0.0225 0.1928" pos="-0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col4" size="0.0225 0.0225 0.1928" pos="0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col5" size="0.0225 0.0225 0.1928" pos="0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.8234 0.2638 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.808 0.696 0.546 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.078 0.077 0.087 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.7247 5.2637 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.436 0.269 0.166 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.586 0.588 0.607 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.07 0.081 0.101 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.4975 2.5435 0">
      <body name="obj/couch/1/root">
        <geom name="obj/couch/1/visual0" pos="3.05311e-16 0 -2.16493e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.258 0.339 0.483 1" mesh="obj/couch/1/visual0"/>
        <geom name="obj/couch/1/visual1" pos="-1.94289e-16 0 -3.21965e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.43 0.443 0.476 1" mesh="obj/couch/1/visual1"/>
        <geom name="obj/couch/1/visual2" pos="4.26205e-18 0 -4.02456e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.724 0.731 0.744 1" mesh="obj/couch/1/visual2"/>
        <geom name="obj/couch/1/col0" size="0.4275 0.7364 0.265" pos="0 0 0.265" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col1" size="0.09 0.5764 0.1447" pos="-0.3375 0 0.6747" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col2" size="0.4275 0.08 0.055" pos="0 -0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col3" size="0.4275 0.08 0.055" pos="0 0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.5509 2.4723 0" quat="0 0 0 1">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.519 0.231 0.187 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.578 0.252 0.208 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.548 0.372 0.22 1" mesh="obj/chair/0/visual2"/>
        <geom name="obj/chair/0/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.6724 5.2112 0">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.672 0.369 0.23 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.218 0.446 0.177 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.1909 7.5485 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.88 0.872 0.804 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.057 0.057 0.067 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.875 2.1497 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.471 0.293 0.174 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="1 0.992 0.984 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.628 0.525 0.257 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.6231 2.9362 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/1/root">
        <geom name="clutter/side_table/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.88 0.748 0.586 1" mesh="clutter/side_table/1/visual0"/>
        <geom name="clutter/side_table/1/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.737 0.761 0.786 1" mesh="clutter/side_table/1/visual1"/>
        <geom name="clutter/side_table/1/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.875 2.1497 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/rug/0/root">
        <geom name="clutter/rug/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.43 0.45 0.479 1" mesh="clutter/rug/0/visual0"/>
        <geom name="clutter/rug/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.618 0.516 0.258 1" mesh="clutter/rug/0/visual1"/>
      </body>
    </frame>
    <frame pos="7.3831 1.1209 0" quat="0 0 0 1">
      <body name="clutter/wardrobe/0/root">
        <geom name="clutter/wardrobe/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.573 0.379 0.227 1" mesh="clutter/wardrobe/0/visual0"/>
        <geom name="clutter/wardrobe/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.807 0.75 0.651 1" mesh="clutter/wardrobe/0/visual1"/>
        <geom name="clutter/wardrobe/0/visual2" pos="-7.77156e-16 -4.16334e-17 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.792 0.816 0.823 1" mesh="clutter/wardrobe/0/visual2"/>
        <geom name="clutter/wardrobe/0/col0" size="0.2894 0.8257 1.0787" pos="-0.0075 0 1.0787" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.7456 0.2962 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/dresser/0/root">
        <geom name="clutter/dresser/0/visual0" pos="-2.77556e-17 -1.15805e-23 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.644 0.464 0.295 1" mesh="clutter/dresser/0/visual0"/>
        <geom name="clutter/dresser/0/visual1" pos="-5.82867e-16 0 -1.27676e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.729 0.753 0.76 1" mesh="clutter/dresser/0/visual1"/>
        <geom name="clutter/dresser/0/col0" size="0.2137 0.5157 0.4409" pos="-0.0125 0 0.4409" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.6952 4.5262 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.942 0.941 0.967 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.778 0.715 0.615 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.079 0.079 0.089 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.1235 4.52 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.203 0.278 0.411 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.672 0.621 0.577 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.8 0.816 0.831 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.3378 1.9094 0.4156" quat="0.173514 0 0 -0.984831">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.704 0.579 0.42 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.94 0.893 0.806 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.248 1.6246 0.4156" quat="0.632283 0 0 0.774738">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.392 0.213 0.078 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.967 0.961 0.923 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.743 0.748 0.771 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.6883 0.3241 0.8817" quat="0.652362 0 0 -0.757908">
      <body name="clutter/table_lamp/0/root">
        <geom name="clutter/table_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.208 0.368 0.631 1" mesh="clutter/table_lamp/0/visual0"/>
        <geom name="clutter/table_lamp/0/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.812 0.827 0.856 1" mesh="clutter/table_lamp/0/visual1"/>
        <geom name="clutter/table_lamp/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.3 0.298 0.317 1" mesh="clutter/table_lamp/0/visual2"/>
        <geom name="clutter/table_lamp/0/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/0/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
