<mujoco model="Oakham">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.321 0.299 0.264" diffuse="0.372 0.372 0.372" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="clutter/coffee_table/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/oven/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="clutter/desk/0/main"/>
    <default class="obj/chair/2/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/1/main"/>
    <default class="clutter/cabinet/0/main"/>
    <default class="obj/toilet/1/main"/>
    <default class="obj/sink/2/main"/>
    <default class="clutter/cabinet/1/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="obj/bed/1/main"/>
    <default class="clutter/side_table/1/main"/>
    <default class="clutter/rug/0/main"/>
    <default class="clutter/bookshelf/0/main"/>
    <default class="obj/bed/2/main"/>
    <default class="clutter/side_table/2/main"/>
    <default class="clutter/rug/1/main"/>
    <default class="clutter/wardrobe/0/main"/>
    <default class="obj/tv/1/main"/>
    <default class="obj/chair/3/main"/>
    <default class="obj/potted_plant/3/main"/>
    <default class="obj/potted_plant/4/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/clock/0/main"/>
    <default class="obj/book/1/main"/>
    <default class="obj/potted_plant/5/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/book/2/main"/>
    <default class="obj/book/3/main"/>
    <default class="obj/vase/1/main"/>
    <default class="obj/potted_plant/6/main"/>
    <default class="obj/book/4/main"/>
    <default class="obj/cup/0/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="wood_0" file="wood_0.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_1" file="tiles_1.png"/>
    <texture type="2d" colorspace="linear" name="wood_1" file="wood_1.png"/>
    <texture type="2d" colorspace="linear" name="tiles_0" file="tiles_0.png"/>
    <texture type="2d" colorspace="linear" name="carpet_0" file="carpet_0.png"/>
    <material name="struct/room0/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.492 0.364 0.253 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.809 0.838 0.848 1"/>
    <material name="struct/room1/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.408 0.453 0.465 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.735 0.808 0.745 1"/>
    <material name="struct/room2/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.633 0.426 0.307 1"/>
    <material name="struct/room2/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.941 0.886 0.787 1"/>
    <material name="struct/room3/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.415 0.425 0.472 1"/>
    <material name="struct/room3/walls" texture="tiles_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.933 0.943 0.941 1"/>
    <material name="struct/room4/floor" texture="tiles_0" texrepeat="0.833333 0.833333" texuniform="true" specular="0.1" shininess="0.2" rgba="0.943 0.925 0.926 1"/>
    <material name="struct/room4/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.923 0.903 0.825 1"/>
    <material name="struct/room5/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.621 0.456 0.308 1"/>
    <material name="struct/room5/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.914 0.835 0.828 1"/>
    <material name="struct/room6/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.708 0.53 0.517 1"/>
    <material name="struct/room6/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.93 0.805 0.698 1"/>
    <material name="struct/room7/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.862 0.705 0.467 1"/>
    <material name="struct/room7/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.831 0.864 0.915 1"/>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 3.6 0 0 3.6 0 2.5 3.6 0.05 0 3.6 0.05 2.5 -0.05 6.15 0 -0.05 6.15 2.5 -0.05 6.2 0 -0.05 6.2 2.5 0.516 6.15 0 0.516 6.15 2.5 0.516 6.2 0 0.516 6.2 2.5 1.416 6.15 0 1.416 6.15 2.5 1.416 6.2 0 1.416 6.2 2.5 1.85 6.15 0 1.85 6.15 2.5 1.85 6.2 0 1.85 6.2 2.5 0.466 6.15 2.1 0.466 6.15 2.5 0.466 6.2 2.1 0.466 6.2 2.5 1.466 6.15 2.1 1.466 6.15 2.5 1.466 6.2 2.1 1.466 6.2 2.5 1.75 6.15 0 1.75 6.15 2.5 1.75 6.2 0 1.75 6.2 2.5 2.252 6.15 0 2.252 6.15 2.5 2.252 6.2 0 2.252 6.2 2.5 3.152 6.15 0 3.152 6.15 2.5 3.152 6.2 0 3.152 6.2 2.5 3.6 6.15 0 3.6 6.15 2.5 3.6 6.2 0 3.6 6.2 2.5 2.202 6.15 2.1 2.202 6.15 2.5 2.202 6.2 2.1 2.202 6.2 2.5 3.202 6.15 2.1 3.202 6.15 2.5 3.202 6.2 2.1 3.202 6.2 2.5 0 -0.05 0 0 -0.05 2.5 0 6.25 0 0 6.25 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 6.25 0 0.05 6.25 2.5 3.5 -0.05 0 3.5 -0.05 2.5 3.5 2.849 0 3.5 2.849 2.5 3.55 -0.05 0 3.55 -0.05 2.5 3.55 2.849 0 3.55 2.849 2.5 3.5 3.749 0 3.5 3.749 2.5 3.5 4.9 0 3.5 4.9 2.5 3.55 3.749 0 3.55 3.749 2.5 3.55 4.9 0 3.55 4.9 2.5 3.5 2.799 2.1 3.5 2.799 2.5 3.5 3.799 2.1 3.5 3.799 2.5 3.55 2.799 2.1 3.55 2.799 2.5 3.55 3.799 2.1 3.55 3.799 2.5 3.5 4.8 0 3.5 4.8 2.5 3.5 4.95 0 3.5 4.95 2.5 3.55 4.8 0 3.55 4.8 2.5 3.55 4.95 0 3.55 4.95 2.5 3.5 6.1 0 3.5 6.1 2.5 3.5 6.25 0 3.5 6.25 2.5 3.55 6.1 0 3.55 6.1 2.5 3.55 6.25 0 3.55 6.25 2.5" texcoord="-0.025 0 -0.025 1.25 0 0 0 1.25 1.8 0 1.8 1.25 1.825 0 1.825 1.25 3.05 0 3.05 1.25 3.075 0 3.075 1.25 3.333 0 3.333 1.25 3.358 0 3.358 1.25 3.783 0 3.783 1.25 3.808 0 3.808 1.25 4 0 4 1.25 4.025 0 4.025 1.25 3.308 1.05 3.308 1.25 3.333 1.05 3.333 1.25 3.808 1.05 3.808 1.25 3.833 1.05 3.833 1.25 3.95 0 3.95 1.25 3.975 0 3.975 1.25 4.201 0 4.201 1.25 4.226 0 4.226 1.25 4.651 0 4.651 1.25 4.676 0 4.676 1.25 4.875 0 4.875 1.25 4.9 0 4.9 1.25 4.176 1.05 4.176 1.25 4.201 1.05 4.201 1.25 4.676 1.05 4.676 1.25 4.701 1.05 4.701 1.25 -0.025 0 -0.025 1.25 3.125 0 3.125 1.25 0 0 0 1.25 3.15 0 3.15 1.25 1.725 0 1.725 1.25 3.1745 0 3.1745 1.25 1.75 0 1.75 1.25 3.1995 0 3.1995 1.25 3.6245 0 3.6245 1.25 4.2 0 4.2 1.25 3.6495 0 3.6495 1.25 4.225 0 4.225 1.25 3.1495 1.05 3.1495 1.25 3.6495 1.05 3.6495 1.25 3.1745 1.05 3.1745 1.25 3.6745 1.05 3.6745 1.25 4.15 0 4.15 1.25 4.225 0 4.225 1.25 4.175 0 4.175 1.25 4.25 0 4.25 1.25 4.8 0 4.8 1.25 4.875 0 4.875 1.25 4.825 0 4.825 1.25 4.9 0 4.9 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102"/>
    <mesh name="struct/room1/walls" vertex="3.5 0 0 3.5 0 2.5 3.5 0.05 0 3.5 0.05 2.5 6 0 0 6 0 2.5 6 0.05 0 6 0.05 2.5 3.5 4.8 0 3.5 4.8 2.5 3.5 4.85 0 3.5 4.85 2.5 6 4.8 0 6 4.8 2.5 6 4.85 0 6 4.85 2.5 3.55 -0.05 0 3.55 -0.05 2.5 3.55 2.849 0 3.55 2.849 2.5 3.6 -0.05 0 3.6 -0.05 2.5 3.6 2.849 0 3.6 2.849 2.5 3.55 3.749 0 3.55 3.749 2.5 3.55 4.9 0 3.55 4.9 2.5 3.6 3.749 0 3.6 3.749 2.5 3.6 4.9 0 3.6 4.9 2.5 3.55 2.799 2.1 3.55 2.799 2.5 3.55 3.799 2.1 3.55 3.799 2.5 3.6 2.799 2.1 3.6 2.799 2.5 3.6 3.799 2.1 3.6 3.799 2.5 5.9 -0.05 0 5.9 -0.05 2.5 5.9 4.9 0 5.9 4.9 2.5 5.95 -0.05 0 5.95 -0.05 2.5 5.95 4.9 0 5.95 4.9 2.5" texcoord="1.75 0 1.75 1.25 1.775 0 1.775 1.25 3 0 3 1.25 3.025 0 3.025 1.25 4.15 0 4.15 1.25 4.175 0 4.175 1.25 5.4 0 5.4 1.25 5.425 0 5.425 1.25 1.75 0 1.75 1.25 3.1995 0 3.1995 1.25 1.775 0 1.775 1.25 3.2245 0 3.2245 1.25 3.6495 0 3.6495 1.25 4.225 0 4.225 1.25 3.6745 0 3.6745 1.25 4.25 0 4.25 1.25 3.1745 1.05 3.1745 1.25 3.6745 1.05 3.6745 1.25 3.1995 1.05 3.1995 1.25 3.6995 1.05 3.6995 1.25 2.925 0 2.925 1.25 5.4 0 5.4 1.25 2.95 0 2.95 1.25 5.425 0 5.425 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="5.9 0 0 5.9 0 2.5 5.9 0.05 0 5.9 0.05 2.5 8.8 0 0 8.8 0 2.5 8.8 0.05 0 8.8 0.05 2.5 5.9 4.8 0 5.9 4.8 2.5 5.9 4.85 0 5.9 4.85 2.5 7.366 4.8 0 7.366 4.8 2.5 7.366 4.85 0 7.366 4.85 2.5 8.266 4.8 0 8.266 4.8 2.5 8.266 4.85 0 8.266 4.85 2.5 8.8 4.8 0 8.8 4.8 2.5 8.8 4.85 0 8.8 4.85 2.5 7.316 4.8 2.1 7.316 4.8 2.5 7.316 4.85 2.1 7.316 4.85 2.5 8.316 4.8 2.1 8.316 4.8 2.5 8.316 4.85 2.1 8.316 4.85 2.5 5.95 -0.05 0 5.95 -0.05 2.5 5.95 4.9 0 5.95 4.9 2.5 6 -0.05 0 6 -0.05 2.5 6 4.9 0 6 4.9 2.5 8.7 -0.05 0 8.7 -0.05 2.5 8.7 4.9 0 8.7 4.9 2.5 8.75 -0.05 0 8.75 -0.05 2.5 8.75 4.9 0 8.75 4.9 2.5" texcoord="2.95 0 2.95 1.25 2.975 0 2.975 1.25 4.4 0 4.4 1.25 4.425 0 4.425 1.25 5.35 0 5.35 1.25 5.375 0 5.375 1.25 6.083 0 6.083 1.25 6.108 0 6.108 1.25 6.533 0 6.533 1.25 6.558 0 6.558 1.25 6.8 0 6.8 1.25 6.825 0 6.825 1.25 6.058 1.05 6.058 1.25 6.083 1.05 6.083 1.25 6.558 1.05 6.558 1.25 6.583 1.05 6.583 1.25 2.95 0 2.95 1.25 5.425 0 5.425 1.25 2.975 0 2.975 1.25 5.45 0 5.45 1.25 4.325 0 4.325 1.25 6.8 0 6.8 1.25 4.35 0 4.35 1.25 6.825 0 6.825 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="8.7 0 0 8.7 0 2.5 8.7 0.05 0 8.7 0.05 2.5 10.5 0 0 10.5 0 2.5 10.5 0.05 0 10.5 0.05 2.5 8.7 4.8 0 8.7 4.8 2.5 8.7 4.85 0 8.7 4.85 2.5 9.149 4.8 0 9.149 4.8 2.5 9.149 4.85 0 9.149 4.85 2.5 10.049 4.8 0 10.049 4.8 2.5 10.049 4.85 0 10.049 4.85 2.5 10.5 4.8 0 10.5 4.8 2.5 10.5 4.85 0 10.5 4.85 2.5 9.099 4.8 2.1 9.099 4.8 2.5 9.099 4.85 2.1 9.099 4.85 2.5 10.099 4.8 2.1 10.099 4.8 2.5 10.099 4.85 2.1 10.099 4.85 2.5 8.75 -0.05 0 8.75 -0.05 2.5 8.75 4.9 0 8.75 4.9 2.5 8.8 -0.05 0 8.8 -0.05 2.5 8.8 4.9 0 8.8 4.9 2.5 10.4 -0.05 0 10.4 -0.05 2.5 10.4 4.9 0 10.4 4.9 2.5 10.45 -0.05 0 10.45 -0.05 2.5 10.45 4.9 0 10.45 4.9 2.5" texcoord="14.5 0 14.5 4.1667 14.5833 0 14.5833 4.1667 17.5 0 17.5 4.1667 17.5833 0 17.5833 4.1667 22.5 0 22.5 4.1667 22.5833 0 22.5833 4.1667 23.2483 0 23.2483 4.1667 23.3317 0 23.3317 4.1667 24.7483 0 24.7483 4.1667 24.8317 0 24.8317 4.1667 25.5 0 25.5 4.1667 25.5833 0 25.5833 4.1667 23.165 3.5 23.165 4.1667 23.2483 3.5 23.2483 4.1667 24.8317 3.5 24.8317 4.1667 24.915 3.5 24.915 4.1667 14.5 0 14.5 4.1667 22.75 0 22.75 4.1667 14.5833 0 14.5833 4.1667 22.8333 0 22.8333 4.1667 17.25 0 17.25 4.1667 25.5 0 25.5 4.1667 17.3333 0 17.3333 4.1667 25.5833 0 25.5833 4.1667" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room4/walls" vertex="-0.05 6.2 0 -0.05 6.2 2.5 -0.05 6.25 0 -0.05 6.25 2.5 0.516 6.2 0 0.516 6.2 2.5 0.516 6.25 0 0.516 6.25 2.5 1.416 6.2 0 1.416 6.2 2.5 1.416 6.25 0 1.416 6.25 2.5 1.85 6.2 0 1.85 6.2 2.5 1.85 6.25 0 1.85 6.25 2.5 0.466 6.2 2.1 0.466 6.2 2.5 0.466 6.25 2.1 0.466 6.25 2.5 1.466 6.2 2.1 1.466 6.2 2.5 1.466 6.25 2.1 1.466 6.25 2.5 -0.05 9.2 0 -0.05 9.2 2.5 -0.05 9.25 0 -0.05 9.25 2.5 1.85 9.2 0 1.85 9.2 2.5 1.85 9.25 0 1.85 9.25 2.5 0 6.15 0 0 6.15 2.5 0 9.3 0 0 9.3 2.5 0.05 6.15 0 0.05 6.15 2.5 0.05 9.3 0 0.05 9.3 2.5 1.75 6.15 0 1.75 6.15 2.5 1.75 9.3 0 1.75 9.3 2.5 1.8 6.15 0 1.8 6.15 2.5 1.8 9.3 0 1.8 9.3 2.5" texcoord="3.075 0 3.075 1.25 3.1 0 3.1 1.25 3.358 0 3.358 1.25 3.383 0 3.383 1.25 3.808 0 3.808 1.25 3.833 0 3.833 1.25 4.025 0 4.025 1.25 4.05 0 4.05 1.25 3.333 1.05 3.333 1.25 3.358 1.05 3.358 1.25 3.833 1.05 3.833 1.25 3.858 1.05 3.858 1.25 4.575 0 4.575 1.25 4.6 0 4.6 1.25 5.525 0 5.525 1.25 5.55 0 5.55 1.25 3.075 0 3.075 1.25 4.65 0 4.65 1.25 3.1 0 3.1 1.25 4.675 0 4.675 1.25 3.95 0 3.95 1.25 5.525 0 5.525 1.25 3.975 0 3.975 1.25 5.55 0 5.55 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room5/walls" vertex="1.75 6.2 0 1.75 6.2 2.5 1.75 6.25 0 1.75 6.25 2.5 2.252 6.2 0 2.252 6.2 2.5 2.252 6.25 0 2.252 6.25 2.5 3.152 6.2 0 3.152 6.2 2.5 3.152 6.25 0 3.152 6.25 2.5 3.6 6.2 0 3.6 6.2 2.5 3.6 6.25 0 3.6 6.25 2.5 2.202 6.2 2.1 2.202 6.2 2.5 2.202 6.25 2.1 2.202 6.25 2.5 3.202 6.2 2.1 3.202 6.2 2.5 3.202 6.25 2.1 3.202 6.25 2.5 3.5 6.2 0 3.5 6.2 2.5 3.5 6.25 0 3.5 6.25 2.5 5.5 6.2 0 5.5 6.2 2.5 5.5 6.25 0 5.5 6.25 2.5 1.75 9.2 0 1.75 9.2 2.5 1.75 9.25 0 1.75 9.25 2.5 5.5 9.2 0 5.5 9.2 2.5 5.5 9.25 0 5.5 9.25 2.5 1.8 6.15 0 1.8 6.15 2.5 1.8 9.3 0 1.8 9.3 2.5 1.85 6.15 0 1.85 6.15 2.5 1.85 9.3 0 1.85 9.3 2.5 5.4 6.15 0 5.4 6.15 2.5 5.4 9.3 0 5.4 9.3 2.5 5.45 6.15 0 5.45 6.15 2.5 5.45 9.3 0 5.45 9.3 2.5" texcoord="3.975 0 3.975 1.25 4 0 4 1.25 4.226 0 4.226 1.25 4.251 0 4.251 1.25 4.676 0 4.676 1.25 4.701 0 4.701 1.25 4.9 0 4.9 1.25 4.925 0 4.925 1.25 4.201 1.05 4.201 1.25 4.226 1.05 4.226 1.25 4.701 1.05 4.701 1.25 4.726 1.05 4.726 1.25 4.85 0 4.85 1.25 4.875 0 4.875 1.25 5.85 0 5.85 1.25 5.875 0 5.875 1.25 5.475 0 5.475 1.25 5.5 0 5.5 1.25 7.35 0 7.35 1.25 7.375 0 7.375 1.25 3.975 0 3.975 1.25 5.55 0 5.55 1.25 4 0 4 1.25 5.575 0 5.575 1.25 5.775 0 5.775 1.25 7.35 0 7.35 1.25 5.8 0 5.8 1.25 7.375 0 7.375 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room6/walls" vertex="5.4 6.2 0 5.4 6.2 2.5 5.4 6.25 0 5.4 6.25 2.5 7.175 6.2 0 7.175 6.2 2.5 7.175 6.25 0 7.175 6.25 2.5 8.075 6.2 0 8.075 6.2 2.5 8.075 6.25 0 8.075 6.25 2.5 10.5 6.2 0 10.5 6.2 2.5 10.5 6.25 0 10.5 6.25 2.5 7.125 6.2 2.1 7.125 6.2 2.5 7.125 6.25 2.1 7.125 6.25 2.5 8.125 6.2 2.1 8.125 6.2 2.5 8.125 6.25 2.1 8.125 6.25 2.5 5.4 9.2 0 5.4 9.2 2.5 5.4 9.25 0 5.4 9.25 2.5 10.5 9.2 0 10.5 9.2 2.5 10.5 9.25 0 10.5 9.25 2.5 5.45 6.15 0 5.45 6.15 2.5 5.45 9.3 0 5.45 9.3 2.5 5.5 6.15 0 5.5 6.15 2.5 5.5 9.3 0 5.5 9.3 2.5 10.4 6.15 0 10.4 6.15 2.5 10.4 9.3 0 10.4 9.3 2.5 10.45 6.15 0 10.45 6.15 2.5 10.45 9.3 0 10.45 9.3 2.5" texcoord="5.8 0 5.8 1.25 5.825 0 5.825 1.25 6.6875 0 6.6875 1.25 6.7125 0 6.7125 1.25 7.1375 0 7.1375 1.25 7.1625 0 7.1625 1.25 8.35 0 8.35 1.25 8.375 0 8.375 1.25 6.6625 1.05 6.6625 1.25 6.6875 1.05 6.6875 1.25 7.1625 1.05 7.1625 1.25 7.1875 1.05 7.1875 1.25 7.3 0 7.3 1.25 7.325 0 7.325 1.25 9.85 0 9.85 1.25 9.875 0 9.875 1.25 5.8 0 5.8 1.25 7.375 0 7.375 1.25 5.825 0 5.825 1.25 7.4 0 7.4 1.25 8.275 0 8.275 1.25 9.85 0 9.85 1.25 8.3 0 8.3 1.25 9.875 0 9.875 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room7/walls" vertex="3.5 4.85 0 3.5 4.85 2.5 3.5 4.9 0 3.5 4.9 2.5 6 4.85 0 6 4.85 2.5 6 4.9 0 6 4.9 2.5 5.9 4.85 0 5.9 4.85 2.5 5.9 4.9 0 5.9 4.9 2.5 7.366 4.85 0 7.366 4.85 2.5 7.366 4.9 0 7.366 4.9 2.5 8.266 4.85 0 8.266 4.85 2.5 8.266 4.9 0 8.266 4.9 2.5 8.8 4.85 0 8.8 4.85 2.5 8.8 4.9 0 8.8 4.9 2.5 7.316 4.85 2.1 7.316 4.85 2.5 7.316 4.9 2.1 7.316 4.9 2.5 8.316 4.85 2.1 8.316 4.85 2.5 8.316 4.9 2.1 8.316 4.9 2.5 8.7 4.85 0 8.7 4.85 2.5 8.7 4.9 0 8.7 4.9 2.5 9.149 4.85 0 9.149 4.85 2.5 9.149 4.9 0 9.149 4.9 2.5 10.049 4.85 0 10.049 4.85 2.5 10.049 4.9 0 10.049 4.9 2.5 10.5 4.85 0 10.5 4.85 2.5 10.5 4.9 0 10.5 4.9 2.5 9.099 4.85 2.1 9.099 4.85 2.5 9.099 4.9 2.1 9.099 4.9 2.5 10.099 4.85 2.1 10.099 4.85 2.5 10.099 4.9 2.1 10.099 4.9 2.5 3.5 6.15 0 3.5 6.15 2.5 3.5 6.2 0 3.5 6.2 2.5 5.5 6.15 0 5.5 6.15 2.5 5.5 6.2 0 5.5 6.2 2.5 5.4 6.15 0 5.4 6.15 2.5 5.4 6.2 0 5.4 6.2 2.5 7.175 6.15 0 7.175 6.15 2.5 7.175 6.2 0 7.175 6.2 2.5 8.075 6.15 0 8.075 6.15 2.5 8.075 6.2 0 8.075 6.2 2.5 10.5 6.15 0 10.5 6.15 2.5 10.5 6.2 0 10.5 6.2 2.5 7.125 6.15 2.1 7.125 6.15 2.5 7.125 6.2 2.1 7.125 6.2 2.5 8.125 6.15 2.1 8.125 6.15 2.5 8.125 6.2 2.1 8.125 6.2 2.5 3.55 4.8 0 3.55 4.8 2.5 3.55 4.95 0 3.55 4.95 2.5 3.6 4.8 0 3.6 4.8 2.5 3.6 4.95 0 3.6 4.95 2.5 3.55 6.1 0 3.55 6.1 2.5 3.55 6.25 0 3.55 6.25 2.5 3.6 6.1 0 3.6 6.1 2.5 3.6 6.25 0 3.6 6.25 2.5 10.4 4.8 0 10.4 4.8 2.5 10.4 6.25 0 10.4 6.25 2.5 10.45 4.8 0 10.45 4.8 2.5 10.45 6.25 0 10.45 6.25 2.5" texcoord="4.175 0 4.175 1.25 4.2 0 4.2 1.25 5.425 0 5.425 1.25 5.45 0 5.45 1.25 5.375 0 5.375 1.25 5.4 0 5.4 1.25 6.108 0 6.108 1.25 6.133 0 6.133 1.25 6.558 0 6.558 1.25 6.583 0 6.583 1.25 6.825 0 6.825 1.25 6.85 0 6.85 1.25 6.083 1.05 6.083 1.25 6.108 1.05 6.108 1.25 6.583 1.05 6.583 1.25 6.608 1.05 6.608 1.25 6.775 0 6.775 1.25 6.8 0 6.8 1.25 6.9995 0 6.9995 1.25 7.0245 0 7.0245 1.25 7.4495 0 7.4495 1.25 7.4745 0 7.4745 1.25 7.675 0 7.675 1.25 7.7 0 7.7 1.25 6.9745 1.05 6.9745 1.25 6.9995 1.05 6.9995 1.25 7.4745 1.05 7.4745 1.25 7.4995 1.05 7.4995 1.25 4.825 0 4.825 1.25 4.85 0 4.85 1.25 5.825 0 5.825 1.25 5.85 0 5.85 1.25 5.775 0 5.775 1.25 5.8 0 5.8 1.25 6.6625 0 6.6625 1.25 6.6875 0 6.6875 1.25 7.1125 0 7.1125 1.25 7.1375 0 7.1375 1.25 8.325 0 8.325 1.25 8.35 0 8.35 1.25 6.6375 1.05 6.6375 1.25 6.6625 1.05 6.6625 1.25 7.1375 1.05 7.1375 1.25 7.1625 1.05 7.1625 1.25 4.175 0 4.175 1.25 4.25 0 4.25 1.25 4.2 0 4.2 1.25 4.275 0 4.275 1.25 4.825 0 4.825 1.25 4.9 0 4.9 1.25 4.85 0 4.85 1.25 4.925 0 4.925 1.25 7.6 0 7.6 1.25 8.325 0 8.325 1.25 7.625 0 7.625 1.25 8.35 0 8.35 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102 105 107 104 108 105 104 104 107 106 106 108 104 105 111 107 109 105 108 109 111 105 107 111 106 110 108 106 106 111 110 110 109 108 111 109 110"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 3.6 -0.05 0 3.6 -0.05 2.5 3.6 0 0 3.6 0 2.5 3.5 -0.05 0 3.5 -0.05 2.5 3.5 0 0 3.5 0 2.5 6 -0.05 0 6 -0.05 2.5 6 0 0 6 0 2.5 5.9 -0.05 0 5.9 -0.05 2.5 5.9 0 0 5.9 0 2.5 8.8 -0.05 0 8.8 -0.05 2.5 8.8 0 0 8.8 0 2.5 8.7 -0.05 0 8.7 -0.05 2.5 8.7 0 0 8.7 0 2.5 10.5 -0.05 0 10.5 -0.05 2.5 10.5 0 0 10.5 0 2.5 -0.05 9.25 0 -0.05 9.25 2.5 -0.05 9.3 0 -0.05 9.3 2.5 1.85 9.25 0 1.85 9.25 2.5 1.85 9.3 0 1.85 9.3 2.5 1.75 9.25 0 1.75 9.25 2.5 1.75 9.3 0 1.75 9.3 2.5 5.5 9.25 0 5.5 9.25 2.5 5.5 9.3 0 5.5 9.3 2.5 5.4 9.25 0 5.4 9.25 2.5 5.4 9.3 0 5.4 9.3 2.5 10.5 9.25 0 10.5 9.25 2.5 10.5 9.3 0 10.5 9.3 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 6.25 0 -0.05 6.25 2.5 0 -0.05 0 0 -0.05 2.5 0 6.25 0 0 6.25 2.5 -0.05 6.15 0 -0.05 6.15 2.5 -0.05 9.3 0 -0.05 9.3 2.5 0 6.15 0 0 6.15 2.5 0 9.3 0 0 9.3 2.5 10.45 -0.05 0 10.45 -0.05 2.5 10.45 4.9 0 10.45 4.9 2.5 10.5 -0.05 0 10.5 -0.05 2.5 10.5 4.9 0 10.5 4.9 2.5 10.45 4.8 0 10.45 4.8 2.5 10.45 6.25 0 10.45 6.25 2.5 10.5 4.8 0 10.5 4.8 2.5 10.5 6.25 0 10.5 6.25 2.5 10.45 6.15 0 10.45 6.15 2.5 10.45 9.3 0 10.45 9.3 2.5 10.5 6.15 0 10.5 6.15 2.5 10.5 9.3 0 10.5 9.3 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="clutter/coffee_table/0/visual0" content_type="model/obj" file="meshes/coffee_table_0_visual0.obj"/>
    <mesh name="clutter/coffee_table/0/visual1" content_type="model/obj" file="meshes/coffee_table_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/1/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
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
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/desk/0/visual0" content_type="model/obj" file="meshes/desk_0_visual0.obj"/>
    <mesh name="clutter/desk/0/visual1" content_type="model/obj" file="meshes/desk_0_visual1.obj"/>
    <mesh name="clutter/desk/0/visual2" content_type="model/obj" file="meshes/desk_0_visual2.obj"/>
    <mesh name="obj/chair/2/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/2/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/1/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/1/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="clutter/cabinet/0/visual0" content_type="model/obj" file="meshes/cabinet_1_visual0.obj"/>
    <mesh name="clutter/cabinet/0/visual1" content_type="model/obj" file="meshes/cabinet_1_visual1.obj"/>
    <mesh name="obj/toilet/1/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/1/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/1/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/2/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/2/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/2/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="clutter/cabinet/1/visual0" content_type="model/obj" file="meshes/cabinet_1_visual0.obj"/>
    <mesh name="clutter/cabinet/1/visual1" content_type="model/obj" file="meshes/cabinet_1_visual1.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/side_table/1/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/1/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/rug/0/visual0" content_type="model/obj" file="meshes/rug_1_visual0.obj"/>
    <mesh name="clutter/rug/0/visual1" content_type="model/obj" file="meshes/rug_1_visual1.obj"/>
    <mesh name="clutter/bookshelf/0/visual0" content_type="model/obj" file="meshes/bookshelf_1_visual0.obj"/>
    <mesh name="clutter/bookshelf/0/visual1" content_type="model/obj" file="meshes/bookshelf_1_visual1.obj"/>
    <mesh name="obj/bed/2/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/2/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/2/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="clutter/side_table/2/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/2/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/rug/1/visual0" content_type="model/obj" file="meshes/rug_0_visual0.obj"/>
    <mesh name="clutter/rug/1/visual1" content_type="model/obj" file="meshes/rug_0_visual1.obj"/>
    <mesh name="clutter/wardrobe/0/visual0" content_type="model/obj" file="meshes/wardrobe_0_visual0.obj"/>
    <mesh name="clutter/wardrobe/0/visual1" content_type="model/obj" file="meshes/wardrobe_0_visual1.obj"/>
    <mesh name="obj/tv/1/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/1/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/1/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/chair/3/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/3/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/3/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="obj/potted_plant/3/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/3/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/potted_plant/4/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/4/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/0/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/clock/0/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/0/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/book/1/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/1/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/1/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/potted_plant/5/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/5/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/book/2/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/2/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/2/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/3/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/3/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/3/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/vase/1/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/1/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/potted_plant/6/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/6/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/book/4/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/4/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/4/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="6.225 5.625 0.1" pos="5.225 4.625 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="5.275 4.675 0.025" pos="5.225 4.625 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.825 0.05 1.25" pos="1.775 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.25 0.05 1.25" pos="4.75 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="1.45 0.05 1.25" pos="7.35 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="0.9 0.05 1.25" pos="9.6 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="1.25 0.05 1.25" pos="4.75 4.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.733 0.05 1.25" pos="6.633 4.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.267 0.05 1.25" pos="8.533 4.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.2245 0.05 1.25" pos="8.9245 4.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.2255 0.05 1.25" pos="10.2745 4.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.283 0.05 1.25" pos="0.233 6.2 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.217 0.05 1.25" pos="1.633 6.2 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.251 0.05 1.25" pos="2.001 6.2 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.224 0.05 1.25" pos="3.376 6.2 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="1 0.05 1.25" pos="4.5 6.2 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.8875 0.05 1.25" pos="6.2875 6.2 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="1.2125 0.05 1.25" pos="9.2875 6.2 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.95 0.05 1.25" pos="0.9 9.25 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="1.875 0.05 1.25" pos="3.625 9.25 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="2.55 0.05 1.25" pos="7.95 9.25 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 3.15 1.25" pos="0 3.1 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 1.575 1.25" pos="0 7.725 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="0.05 1.575 1.25" pos="1.8 7.725 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 1.4495 1.25" pos="3.55 1.3995 1.25" type="box" group="3"/>
    <geom name="struct/wall/col23" size="0.05 0.5755 1.25" pos="3.55 4.3245 1.25" type="box" group="3"/>
    <geom name="struct/wall/col24" size="0.05 0.075 1.25" pos="3.55 4.875 1.25" type="box" group="3"/>
    <geom name="struct/wall/col25" size="0.05 0.075 1.25" pos="3.55 6.175 1.25" type="box" group="3"/>
    <geom name="struct/wall/col26" size="0.05 1.575 1.25" pos="5.45 7.725 1.25" type="box" group="3"/>
    <geom name="struct/wall/col27" size="0.05 2.475 1.25" pos="5.95 2.425 1.25" type="box" group="3"/>
    <geom name="struct/wall/col28" size="0.05 2.475 1.25" pos="8.75 2.425 1.25" type="box" group="3"/>
    <geom name="struct/wall/col29" size="0.05 2.475 1.25" pos="10.45 2.425 1.25" type="box" group="3"/>
    <geom name="struct/wall/col30" size="0.05 0.725 1.25" pos="10.45 5.525 1.25" type="box" group="3"/>
    <geom name="struct/wall/col31" size="0.05 1.575 1.25" pos="10.45 7.725 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="1.775 3.1 0.005" pos="1.775 3.1 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-9.54792e-15 -1.59872e-14 -7.77156e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.809 0.838 0.848 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.2 2.425 0.005" pos="4.75 2.425 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-2.75335e-14 -1.37668e-14 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.735 0.808 0.745 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.4 2.425 0.005" pos="7.35 2.425 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-4.88498e-14 -1.55431e-14 -7.54952e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.941 0.886 0.787 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="0.85 2.425 0.005" pos="9.6 2.425 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-3.37508e-14 -7.99361e-15 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.933 0.943 0.941 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="0.9 1.525 0.005" pos="0.9 7.725 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room4/floor"/>
    <geom name="struct/room4/walls" pos="-4.88498e-15 -4.17444e-14 -6.88338e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.923 0.903 0.825 1" material="struct/room4/walls" mesh="struct/room4/walls"/>
    <geom name="struct/room5/floor" size="1.825 1.525 0.005" pos="3.625 7.725 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room5/floor"/>
    <geom name="struct/room5/walls" pos="-2.93099e-14 -6.21725e-14 -9.99201e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.914 0.835 0.828 1" material="struct/room5/walls" mesh="struct/room5/walls"/>
    <geom name="struct/room6/floor" size="2.5 1.525 0.005" pos="7.95 7.725 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room6/floor"/>
    <geom name="struct/room6/walls" pos="-6.75016e-14 -6.57252e-14 -1.06581e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.805 0.698 1" material="struct/room6/walls" mesh="struct/room6/walls"/>
    <geom name="struct/room7/floor" size="3.45 0.675 0.005" pos="7 5.525 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room7/floor"/>
    <geom name="struct/room7/walls" pos="-5.15143e-14 -3.55271e-14 -8.43769e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.831 0.864 0.915 1" material="struct/room7/walls" mesh="struct/room7/walls"/>
    <geom name="struct/exterior/walls" pos="-4.17444e-14 -3.73035e-14 -1.06581e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="5.225 4.625 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.471 0.438 0.386" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="5.225 4.625 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.471 0.438 0.386" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="0.4975 4.5709 0">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="3.05311e-16 0 -2.16493e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.737 0.665 0.569 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="-1.94289e-16 0 -3.21965e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.629 0.555 0.454 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="4.26205e-18 0 -4.02456e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.314 0.316 0.338 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.4275 0.7364 0.265" pos="0 0 0.265" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.09 0.5764 0.1447" pos="-0.3375 0 0.6747" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.4275 0.08 0.055" pos="0 -0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.4275 0.08 0.055" pos="0 0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.7333 4.5709 0">
      <body name="clutter/coffee_table/0/root">
        <geom name="clutter/coffee_table/0/visual0" pos="0 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.805 0.689 0.549 1" mesh="clutter/coffee_table/0/visual0"/>
        <geom name="clutter/coffee_table/0/visual1" pos="0 0 -1.02696e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.678 0.534 0.293 1" mesh="clutter/coffee_table/0/visual1"/>
        <geom name="clutter/coffee_table/0/col0" size="0.3083 0.5578 0.015" pos="0 0 0.4006" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col1" size="0.2683 0.5178 0.01" pos="0 0 0.11" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col2" size="0.0225 0.0225 0.1928" pos="-0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col3" size="0.0225 0.0225 0.1928" pos="-0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col4" size="0.0225 0.0225 0.1928" pos="0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col5" size="0.0225 0.0225 0.1928" pos="0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.28 2.0328 0" quat="0 0 0 1">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.313 0.314 0.336 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.876 0.873 0.869 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.066 0.075 0.095 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.0172 0.4491 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.428 0.446 0.475 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.478 0.504 0.546 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.635 0.467 0.298 1" mesh="obj/chair/0/visual2"/>
        <geom name="obj/chair/0/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.4491 1.3246 0">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.24 0.308 0.448 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.269 0.356 0.518 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.838 0.714 0.566 1" mesh="obj/chair/1/visual2"/>
        <geom name="obj/chair/1/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.2224 0.3388 0">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.173 0.175 0.193 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.174 0.377 0.166 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.5485 0.8202 0" quat="0 0 0 1">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.126 0.126 0.137 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.582 0.588 0.604 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.57 1.7917 0" quat="0 0 0 1">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.966 0.921 0.863 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.686 0.65 0.59 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.792 0.809 0.832 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.559 2.6865 0" quat="0 0 0 1">
      <body name="obj/oven/0/root">
        <geom name="obj/oven/0/visual0" pos="-3.98986e-17 8.47033e-21 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.856 0.843 0.797 1" mesh="obj/oven/0/visual0"/>
        <geom name="obj/oven/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.06 0.071 1" mesh="obj/oven/0/visual1"/>
        <geom name="obj/oven/0/col0" size="0.31 0.2962 0.4583" pos="-0.011 0 0.4583" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.57 3.3908 0" quat="0 0 0 1">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.748 0.649 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.2 0.197 0.209 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.802 0.83 0.833 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.8038 4.5962 0">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.98 0.969 0.96 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.208 0.416 0.296 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.35 1.0503 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.784 0.666 0.526 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.846 0.82 0.787 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.347 0.35 0.363 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.6019 0.2638 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.824 0.699 0.545 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.319 0.318 0.333 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.3714 3.2356 0" quat="0 0 0 1">
      <body name="clutter/desk/0/root">
        <geom name="clutter/desk/0/visual0" pos="1.249e-16 5.0307e-17 -1.66533e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.741 0.585 0.405 1" mesh="clutter/desk/0/visual0"/>
        <geom name="clutter/desk/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.19 0.257 0.381 1" mesh="clutter/desk/0/visual1"/>
        <geom name="clutter/desk/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.751 0.749 0.778 1" mesh="clutter/desk/0/visual2"/>
        <geom name="clutter/desk/0/col0" size="0.3086 0.6539 0.015" pos="0 0 0.7495" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/desk/0/col1" size="0.2986 0.21 0.3673" pos="-0.01 0.4439 0.3673" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/desk/0/col2" size="0.2836 0.015 0.3673" pos="-0.005 -0.6389 0.3673" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/desk/0/col3" size="0.01 0.6539 0.1923" pos="-0.2786 0 0.5423" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.961 3.2356 0">
      <body name="obj/chair/2/root">
        <geom name="obj/chair/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.852 0.721 0.569 1" mesh="obj/chair/2/visual0"/>
        <geom name="obj/chair/2/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.435 0.456 0.483 1" mesh="obj/chair/2/visual1"/>
        <geom name="obj/chair/2/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.3943 0.3738 0" quat="0.707107 0 0 0.707107">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.987 1 0.995 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.926 0.925 0.859 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.681 0.533 0.291 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.07 2.2971 0" quat="0 0 0 1">
      <body name="obj/sink/1/root">
        <geom name="obj/sink/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.603 0.631 0.647 1" mesh="obj/sink/1/visual0"/>
        <geom name="obj/sink/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.391 0.37 0.348 1" mesh="obj/sink/1/visual1"/>
        <geom name="obj/sink/1/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.808 0.818 0.83 1" mesh="obj/sink/1/visual2"/>
        <geom name="obj/sink/1/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/1/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.9927 1.796 0">
      <body name="clutter/cabinet/0/root">
        <geom name="clutter/cabinet/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.953 0.93 0.88 1" mesh="clutter/cabinet/0/visual0"/>
        <geom name="clutter/cabinet/0/visual1" pos="-4.16334e-16 -6.38378e-16 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.083 0.083 0.094 1" mesh="clutter/cabinet/0/visual1"/>
        <geom name="clutter/cabinet/0/col0" size="0.1602 0.2975 0.9028" pos="-0.0125 0 0.9028" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.5969 8.8761 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/toilet/1/root">
        <geom name="obj/toilet/1/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.917 0.916 0.871 1" mesh="obj/toilet/1/visual0"/>
        <geom name="obj/toilet/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.927 0.931 0.885 1" mesh="obj/toilet/1/visual1"/>
        <geom name="obj/toilet/1/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.289 0.284 0.305 1" mesh="obj/toilet/1/visual2"/>
        <geom name="obj/toilet/1/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/1/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.42 7.7162 0" quat="0 0 0 1">
      <body name="obj/sink/2/root">
        <geom name="obj/sink/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.319 0.349 0.382 1" mesh="obj/sink/2/visual0"/>
        <geom name="obj/sink/2/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.729 0.69 0.616 1" mesh="obj/sink/2/visual1"/>
        <geom name="obj/sink/2/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.875 0.884 0.897 1" mesh="obj/sink/2/visual2"/>
        <geom name="obj/sink/2/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/2/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2427 7.3675 0">
      <body name="clutter/cabinet/1/root">
        <geom name="clutter/cabinet/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.931 0.899 0.848 1" mesh="clutter/cabinet/1/visual0"/>
        <geom name="clutter/cabinet/1/visual1" pos="-4.16334e-16 -6.38378e-16 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.307 0.31 0.328 1" mesh="clutter/cabinet/1/visual1"/>
        <geom name="clutter/cabinet/1/col0" size="0.1602 0.2975 0.9028" pos="-0.0125 0 0.9028" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.5023 8.8944 0" quat="0 0 0 1">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.849 0.813 0.746 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.193 0.392 0.274 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.368 8.0711 0" quat="0 0 0 1">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.813 0.694 0.55 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.929 0.931 0.893 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.259 0.345 0.497 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.1862 7.0032 0" quat="0 0 0 -1">
      <body name="clutter/side_table/1/root">
        <geom name="clutter/side_table/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.525 0.353 0.21 1" mesh="clutter/side_table/1/visual0"/>
        <geom name="clutter/side_table/1/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.748 0.767 0.773 1" mesh="clutter/side_table/1/visual1"/>
        <geom name="clutter/side_table/1/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.368 8.0711 0" quat="0 0 0 1">
      <body name="clutter/rug/0/root">
        <geom name="clutter/rug/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.297 0.422 0.315 1" mesh="clutter/rug/0/visual0"/>
        <geom name="clutter/rug/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.581 0.483 0.24 1" mesh="clutter/rug/0/visual1"/>
      </body>
    </frame>
    <frame pos="4.0192 6.438 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/bookshelf/0/root">
        <geom name="clutter/bookshelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.517 0.355 0.209 1" mesh="clutter/bookshelf/0/visual0"/>
        <geom name="clutter/bookshelf/0/visual1" pos="2.60209e-18 0 -4.44089e-16" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.291 0.293 0.311 1" mesh="clutter/bookshelf/0/visual1"/>
        <geom name="clutter/bookshelf/0/col0" size="0.168 0.0125 0.9269" pos="0 -0.4791 0.9269" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col1" size="0.168 0.0125 0.9269" pos="0 0.4791 0.9269" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col2" size="0.168 0.4866 0.0125" pos="0 0 0.1075" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col3" size="0.168 0.4866 0.0125" pos="0 0 0.5347" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col4" size="0.168 0.4866 0.0125" pos="0 0 0.9619" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col5" size="0.168 0.4866 0.0125" pos="0 0 1.3891" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col6" size="0.168 0.4866 0.0125" pos="0 0 1.8413" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.3997 7.2803 0" quat="0 0 0 1">
      <body name="obj/bed/2/root">
        <geom name="obj/bed/2/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.649 0.474 0.307 1" mesh="obj/bed/2/visual0"/>
        <geom name="obj/bed/2/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.914 0.902 0.871 1" mesh="obj/bed/2/visual1"/>
        <geom name="obj/bed/2/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.461 0.477 0.512 1" mesh="obj/bed/2/visual2"/>
        <geom name="obj/bed/2/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/2/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.1862 6.5322 0" quat="0 0 0 -1">
      <body name="clutter/side_table/2/root">
        <geom name="clutter/side_table/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.461 0.289 0.176 1" mesh="clutter/side_table/2/visual0"/>
        <geom name="clutter/side_table/2/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.86 0.86 0.892 1" mesh="clutter/side_table/2/visual1"/>
        <geom name="clutter/side_table/2/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.9375 7.76 0">
      <body name="clutter/rug/1/root">
        <geom name="clutter/rug/1/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.343 0.34 0.363 1" mesh="clutter/rug/1/visual0"/>
        <geom name="clutter/rug/1/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.366 0.362 0.386 1" mesh="clutter/rug/1/visual1"/>
      </body>
    </frame>
    <frame pos="9.4026 8.8813 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/wardrobe/0/root">
        <geom name="clutter/wardrobe/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.645 0.482 0.307 1" mesh="clutter/wardrobe/0/visual0"/>
        <geom name="clutter/wardrobe/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.083 0.083 0.092 1" mesh="clutter/wardrobe/0/visual1"/>
        <geom name="clutter/wardrobe/0/col0" size="0.2912 0.5148 1.0424" pos="-0.0075 0 1.0424" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.5448 8.98 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/tv/1/root">
        <geom name="obj/tv/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.785 0.797 0.83 1" mesh="obj/tv/1/visual0"/>
        <geom name="obj/tv/1/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.229 0.229 0.25 1" mesh="obj/tv/1/visual1"/>
        <geom name="obj/tv/1/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.074 0.084 0.105 1" mesh="obj/tv/1/visual2"/>
        <geom name="obj/tv/1/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/1/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/1/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.3413 6.6491 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/3/root">
        <geom name="obj/chair/3/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.556 0.243 0.202 1" mesh="obj/chair/3/visual0"/>
        <geom name="obj/chair/3/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.601 0.265 0.22 1" mesh="obj/chair/3/visual1"/>
        <geom name="obj/chair/3/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.314 0.21 0.134 1" mesh="obj/chair/3/visual2"/>
        <geom name="obj/chair/3/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.5396 5.1476 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/3/root">
        <geom name="obj/potted_plant/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.679 0.363 0.234 1" mesh="obj/potted_plant/3/visual0"/>
        <geom name="obj/potted_plant/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.194 0.387 0.274 1" mesh="obj/potted_plant/3/visual1"/>
        <geom name="obj/potted_plant/3/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/3/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.8555 5.9024 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/potted_plant/4/root">
        <geom name="obj/potted_plant/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.915 0.906 0.902 1" mesh="obj/potted_plant/4/visual0"/>
        <geom name="obj/potted_plant/4/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.44 0.178 1" mesh="obj/potted_plant/4/visual1"/>
        <geom name="obj/potted_plant/4/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/4/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.8805 4.8127 0.4156" quat="0.789716 0 0 0.613472">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.389 0.116 0.097 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.738 0.604 0.43 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.97 0.947 0.852 1" mesh="obj/book/0/visual2"/>
        <geom name="obj/book/0/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.7137 4.368 0.4156" quat="0.515247 0 0 0.857041">
      <body name="obj/clock/0/root">
        <geom name="obj/clock/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.471 0.291 0.175 1" mesh="obj/clock/0/visual0"/>
        <geom name="obj/clock/0/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.977 0.963 0.927 1" mesh="obj/clock/0/visual1"/>
        <geom name="obj/clock/0/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.823 0.849 0.872 1" mesh="obj/clock/0/visual2"/>
        <geom name="obj/clock/0/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.6676 4.6651 0.4156" quat="0.749659 0 0 -0.661825">
      <body name="obj/book/1/root">
        <geom name="obj/book/1/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.606 0.101 0.102 1" mesh="obj/book/1/visual0"/>
        <geom name="obj/book/1/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.142 0.333 0.189 1" mesh="obj/book/1/visual1"/>
        <geom name="obj/book/1/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.846 0.82 0.714 1" mesh="obj/book/1/visual2"/>
        <geom name="obj/book/1/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.5664 1.6415 0.8879" quat="0.868984 0 0 0.494839">
      <body name="obj/potted_plant/5/root">
        <geom name="obj/potted_plant/5/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.854 0.827 0.769 1" mesh="obj/potted_plant/5/visual0"/>
        <geom name="obj/potted_plant/5/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.318 0.527 0.232 1" mesh="obj/potted_plant/5/visual1"/>
        <geom name="obj/potted_plant/5/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/5/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.6731 0.1603 0.5462" quat="0.525239 0 0 0.850955">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.151 0.249 0.45 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.925 0.864 0.769 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.861 0.886 0.903 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.444 3.3355 0.7645" quat="0.819734 0 0 -0.572745">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.835 0.808 0.719 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.1411 7.028 0.1">
      <body name="obj/book/2/root">
        <geom name="obj/book/2/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.57 0.342 0.185 1" mesh="obj/book/2/visual0"/>
        <geom name="obj/book/2/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.388 0.114 0.097 1" mesh="obj/book/2/visual1"/>
        <geom name="obj/book/2/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.895 0.851 0.754 1" mesh="obj/book/2/visual2"/>
        <geom name="obj/book/2/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.0956 6.4746 0.9744" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/3/root">
        <geom name="obj/book/3/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.085 0.074 0.074 1" mesh="obj/book/3/visual0"/>
        <geom name="obj/book/3/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.16 0.214 0.342 1" mesh="obj/book/3/visual1"/>
        <geom name="obj/book/3/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.852 0.819 0.727 1" mesh="obj/book/3/visual2"/>
        <geom name="obj/book/3/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.3241 6.4023 1.8538" quat="0.944591 0 0 -0.32825">
      <body name="obj/vase/1/root">
        <geom name="obj/vase/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.707 0.388 0.246 1" mesh="obj/vase/1/visual0"/>
        <geom name="obj/vase/1/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.197 0.4 0.279 1" mesh="obj/vase/1/visual1"/>
        <geom name="obj/vase/1/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.361 6.4329 0.12" quat="0.707105 0 0 0.707108">
      <body name="obj/potted_plant/6/root">
        <geom name="obj/potted_plant/6/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.171 0.169 0.191 1" mesh="obj/potted_plant/6/visual0"/>
        <geom name="obj/potted_plant/6/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.207 0.418 0.295 1" mesh="obj/potted_plant/6/visual1"/>
        <geom name="obj/potted_plant/6/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/6/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.7006 6.4697 0.12" quat="0.707105 0 0 0.707108">
      <body name="obj/book/4/root">
        <geom name="obj/book/4/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.145 0.339 0.191 1" mesh="obj/book/4/visual0"/>
        <geom name="obj/book/4/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.293 0.162 0.095 1" mesh="obj/book/4/visual1"/>
        <geom name="obj/book/4/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.905 0.89 0.871 1" mesh="obj/book/4/visual2"/>
        <geom name="obj/book/4/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.221 6.5156 0.5472" quat="0.707105 0 0 0.707108">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.204 0.359 0.6 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.186 0.104 0.051 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
