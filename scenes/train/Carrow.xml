<mujoco model="Carrow">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.404 0.376 0.331" diffuse="0.311 0.311 0.311" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="clutter/coffee_table/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="clutter/side_table/1/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="clutter/shelf/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/dining_table/0/main"/>
    <default class="obj/chair/2/main"/>
    <default class="obj/chair/3/main"/>
    <default class="obj/chair/4/main"/>
    <default class="clutter/rug/0/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/2/main"/>
    <default class="clutter/wardrobe/0/main"/>
    <default class="clutter/dresser/0/main"/>
    <default class="clutter/floor_lamp/0/main"/>
    <default class="obj/bed/1/main"/>
    <default class="clutter/side_table/3/main"/>
    <default class="clutter/side_table/4/main"/>
    <default class="clutter/shelf/1/main"/>
    <default class="obj/potted_plant/3/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/potted_plant/4/main"/>
    <default class="clutter/table_lamp/0/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/cup/1/main"/>
    <default class="obj/book/1/main"/>
    <default class="obj/vase/0/main"/>
    <default class="clutter/table_lamp/1/main"/>
    <default class="obj/clock/0/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="obj/vase/1/main"/>
    <default class="obj/book/2/main"/>
    <default class="obj/cup/2/main"/>
    <default class="obj/vase/2/main"/>
    <default class="obj/cup/3/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="wood_1" file="wood_1.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_0" file="tiles_0.png"/>
    <texture type="2d" colorspace="linear" name="carpet_0" file="carpet_0.png"/>
    <texture type="2d" colorspace="linear" name="wood_0" file="wood_0.png"/>
    <material name="struct/room0/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.799 0.757 0.713 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.943 0.926 0.892 1"/>
    <material name="struct/room1/floor" texture="tiles_0" texrepeat="0.833333 0.833333" texuniform="true" specular="0.1" shininess="0.2" rgba="0.964 0.961 0.896 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.926 0.81 0.71 1"/>
    <material name="struct/room2/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.81 0.767 0.682 1"/>
    <material name="struct/room2/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.698 0.768 0.841 1"/>
    <material name="struct/room3/floor" texture="tiles_0" texrepeat="0.833333 0.833333" texuniform="true" specular="0.1" shininess="0.2" rgba="0.658 0.718 0.775 1"/>
    <material name="struct/room3/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.876 0.84 0.914 1"/>
    <material name="struct/room4/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.46 0.511 0.668 1"/>
    <material name="struct/room4/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.891 0.843 0.827 1"/>
    <material name="struct/room5/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.894 0.663 0.468 1"/>
    <material name="struct/room5/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.804 0.89 0.906 1"/>
    <material name="struct/room6/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.905 0.812 0.649 1"/>
    <material name="struct/room6/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.796 0.834 0.844 1"/>
    <mesh name="struct/room0/walls" vertex="3.1 7.25 0 3.1 7.25 2.5 3.1 7.3 0 3.1 7.3 2.5 3.25 7.25 0 3.25 7.25 2.5 3.25 7.3 0 3.25 7.3 2.5 4.3 7.25 0 4.3 7.25 2.5 4.3 7.3 0 4.3 7.3 2.5 4.45 7.25 0 4.45 7.25 2.5 4.45 7.3 0 4.45 7.3 2.5 4.35 7.25 0 4.35 7.25 2.5 4.35 7.3 0 4.35 7.3 2.5 5.951 7.25 0 5.951 7.25 2.5 5.951 7.3 0 5.951 7.3 2.5 6.851 7.25 0 6.851 7.25 2.5 6.851 7.3 0 6.851 7.3 2.5 8.85 7.25 0 8.85 7.25 2.5 8.85 7.3 0 8.85 7.3 2.5 5.901 7.25 2.1 5.901 7.25 2.5 5.901 7.3 2.1 5.901 7.3 2.5 6.901 7.25 2.1 6.901 7.25 2.5 6.901 7.3 2.1 6.901 7.3 2.5 3.1 11.05 0 3.1 11.05 2.5 3.1 11.1 0 3.1 11.1 2.5 8.85 11.05 0 8.85 11.05 2.5 8.85 11.1 0 8.85 11.1 2.5 3.15 7.2 0 3.15 7.2 2.5 3.15 9.45 0 3.15 9.45 2.5 3.2 7.2 0 3.2 7.2 2.5 3.2 9.45 0 3.2 9.45 2.5 3.15 9.35 0 3.15 9.35 2.5 3.15 9.755 0 3.15 9.755 2.5 3.2 9.35 0 3.2 9.35 2.5 3.2 9.755 0 3.2 9.755 2.5 3.15 10.655 0 3.15 10.655 2.5 3.15 11.15 0 3.15 11.15 2.5 3.2 10.655 0 3.2 10.655 2.5 3.2 11.15 0 3.2 11.15 2.5 3.15 9.705 2.1 3.15 9.705 2.5 3.15 10.705 2.1 3.15 10.705 2.5 3.2 9.705 2.1 3.2 9.705 2.5 3.2 10.705 2.1 3.2 10.705 2.5 8.75 7.2 0 8.75 7.2 2.5 8.75 11.15 0 8.75 11.15 2.5 8.8 7.2 0 8.8 7.2 2.5 8.8 11.15 0 8.8 11.15 2.5" texcoord="5.175 0 5.175 1.25 5.2 0 5.2 1.25 5.25 0 5.25 1.25 5.275 0 5.275 1.25 5.775 0 5.775 1.25 5.8 0 5.8 1.25 5.85 0 5.85 1.25 5.875 0 5.875 1.25 5.8 0 5.8 1.25 5.825 0 5.825 1.25 6.6005 0 6.6005 1.25 6.6255 0 6.6255 1.25 7.0505 0 7.0505 1.25 7.0755 0 7.0755 1.25 8.05 0 8.05 1.25 8.075 0 8.075 1.25 6.5755 1.05 6.5755 1.25 6.6005 1.05 6.6005 1.25 7.0755 1.05 7.0755 1.25 7.1005 1.05 7.1005 1.25 7.075 0 7.075 1.25 7.1 0 7.1 1.25 9.95 0 9.95 1.25 9.975 0 9.975 1.25 5.175 0 5.175 1.25 6.3 0 6.3 1.25 5.2 0 5.2 1.25 6.325 0 6.325 1.25 6.25 0 6.25 1.25 6.4525 0 6.4525 1.25 6.275 0 6.275 1.25 6.4775 0 6.4775 1.25 6.9025 0 6.9025 1.25 7.15 0 7.15 1.25 6.9275 0 6.9275 1.25 7.175 0 7.175 1.25 6.4275 1.05 6.4275 1.25 6.9275 1.05 6.9275 1.25 6.4525 1.05 6.4525 1.25 6.9525 1.05 6.9525 1.25 7.975 0 7.975 1.25 9.95 0 9.95 1.25 8 0 8 1.25 9.975 0 9.975 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86"/>
    <mesh name="struct/room1/walls" vertex="4.35 4.4 0 4.35 4.4 2.5 4.35 4.45 0 4.35 4.45 2.5 8.85 4.4 0 8.85 4.4 2.5 8.85 4.45 0 8.85 4.45 2.5 4.35 7.2 0 4.35 7.2 2.5 4.35 7.25 0 4.35 7.25 2.5 5.951 7.2 0 5.951 7.2 2.5 5.951 7.25 0 5.951 7.25 2.5 6.851 7.2 0 6.851 7.2 2.5 6.851 7.25 0 6.851 7.25 2.5 8.85 7.2 0 8.85 7.2 2.5 8.85 7.25 0 8.85 7.25 2.5 5.901 7.2 2.1 5.901 7.2 2.5 5.901 7.25 2.1 5.901 7.25 2.5 6.901 7.2 2.1 6.901 7.2 2.5 6.901 7.25 2.1 6.901 7.25 2.5 4.4 4.35 0 4.4 4.35 2.5 4.4 5.564 0 4.4 5.564 2.5 4.45 4.35 0 4.45 4.35 2.5 4.45 5.564 0 4.45 5.564 2.5 4.4 6.464 0 4.4 6.464 2.5 4.4 7.3 0 4.4 7.3 2.5 4.45 6.464 0 4.45 6.464 2.5 4.45 7.3 0 4.45 7.3 2.5 4.4 5.514 2.1 4.4 5.514 2.5 4.4 6.514 2.1 4.4 6.514 2.5 4.45 5.514 2.1 4.45 5.514 2.5 4.45 6.514 2.1 4.45 6.514 2.5 8.75 4.35 0 8.75 4.35 2.5 8.75 7.3 0 8.75 7.3 2.5 8.8 4.35 0 8.8 4.35 2.5 8.8 7.3 0 8.8 7.3 2.5" texcoord="4.375 0 4.375 1.25 4.4 0 4.4 1.25 6.625 0 6.625 1.25 6.65 0 6.65 1.25 5.775 0 5.775 1.25 5.8 0 5.8 1.25 6.5755 0 6.5755 1.25 6.6005 0 6.6005 1.25 7.0255 0 7.0255 1.25 7.0505 0 7.0505 1.25 8.025 0 8.025 1.25 8.05 0 8.05 1.25 6.5505 1.05 6.5505 1.25 6.5755 1.05 6.5755 1.25 7.0505 1.05 7.0505 1.25 7.0755 1.05 7.0755 1.25 4.375 0 4.375 1.25 4.982 0 4.982 1.25 4.4 0 4.4 1.25 5.007 0 5.007 1.25 5.432 0 5.432 1.25 5.85 0 5.85 1.25 5.457 0 5.457 1.25 5.875 0 5.875 1.25 4.957 1.05 4.957 1.25 5.457 1.05 5.457 1.25 4.982 1.05 4.982 1.25 5.482 1.05 5.482 1.25 6.55 0 6.55 1.25 8.025 0 8.025 1.25 6.575 0 6.575 1.25 8.05 0 8.05 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room2/walls" vertex="4.35 0 0 4.35 0 2.5 4.35 0.05 0 4.35 0.05 2.5 8.85 0 0 8.85 0 2.5 8.85 0.05 0 8.85 0.05 2.5 4.35 2.75 0 4.35 2.75 2.5 4.35 2.8 0 4.35 2.8 2.5 8.85 2.75 0 8.85 2.75 2.5 8.85 2.8 0 8.85 2.8 2.5 4.4 -0.05 0 4.4 -0.05 2.5 4.4 0.596 0 4.4 0.596 2.5 4.45 -0.05 0 4.45 -0.05 2.5 4.45 0.596 0 4.45 0.596 2.5 4.4 1.496 0 4.4 1.496 2.5 4.4 2.85 0 4.4 2.85 2.5 4.45 1.496 0 4.45 1.496 2.5 4.45 2.85 0 4.45 2.85 2.5 4.4 0.546 2.1 4.4 0.546 2.5 4.4 1.546 2.1 4.4 1.546 2.5 4.45 0.546 2.1 4.45 0.546 2.5 4.45 1.546 2.1 4.45 1.546 2.5 8.75 -0.05 0 8.75 -0.05 2.5 8.75 2.85 0 8.75 2.85 2.5 8.8 -0.05 0 8.8 -0.05 2.5 8.8 2.85 0 8.8 2.85 2.5" texcoord="2.175 0 2.175 1.25 2.2 0 2.2 1.25 4.425 0 4.425 1.25 4.45 0 4.45 1.25 3.55 0 3.55 1.25 3.575 0 3.575 1.25 5.8 0 5.8 1.25 5.825 0 5.825 1.25 2.175 0 2.175 1.25 2.498 0 2.498 1.25 2.2 0 2.2 1.25 2.523 0 2.523 1.25 2.948 0 2.948 1.25 3.625 0 3.625 1.25 2.973 0 2.973 1.25 3.65 0 3.65 1.25 2.473 1.05 2.473 1.25 2.973 1.05 2.973 1.25 2.498 1.05 2.498 1.25 2.998 1.05 2.998 1.25 4.35 0 4.35 1.25 5.8 0 5.8 1.25 4.375 0 4.375 1.25 5.825 0 5.825 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="-0.05 9.4 0 -0.05 9.4 2.5 -0.05 9.45 0 -0.05 9.45 2.5 3.2 9.4 0 3.2 9.4 2.5 3.2 9.45 0 3.2 9.45 2.5 -0.05 11.05 0 -0.05 11.05 2.5 -0.05 11.1 0 -0.05 11.1 2.5 3.2 11.05 0 3.2 11.05 2.5 3.2 11.1 0 3.2 11.1 2.5 0 9.35 0 0 9.35 2.5 0 11.15 0 0 11.15 2.5 0.05 9.35 0 0.05 9.35 2.5 0.05 11.15 0 0.05 11.15 2.5 3.1 9.35 0 3.1 9.35 2.5 3.1 9.755 0 3.1 9.755 2.5 3.15 9.35 0 3.15 9.35 2.5 3.15 9.755 0 3.15 9.755 2.5 3.1 10.655 0 3.1 10.655 2.5 3.1 11.15 0 3.1 11.15 2.5 3.15 10.655 0 3.15 10.655 2.5 3.15 11.15 0 3.15 11.15 2.5 3.1 9.705 2.1 3.1 9.705 2.5 3.1 10.705 2.1 3.1 10.705 2.5 3.15 9.705 2.1 3.15 9.705 2.5 3.15 10.705 2.1 3.15 10.705 2.5" texcoord="4.675 0 4.675 1.25 4.7 0 4.7 1.25 6.3 0 6.3 1.25 6.325 0 6.325 1.25 5.5 0 5.5 1.25 5.525 0 5.525 1.25 7.125 0 7.125 1.25 7.15 0 7.15 1.25 4.675 0 4.675 1.25 5.575 0 5.575 1.25 4.7 0 4.7 1.25 5.6 0 5.6 1.25 6.225 0 6.225 1.25 6.4275 0 6.4275 1.25 6.25 0 6.25 1.25 6.4525 0 6.4525 1.25 6.8775 0 6.8775 1.25 7.125 0 7.125 1.25 6.9025 0 6.9025 1.25 7.15 0 7.15 1.25 6.4025 1.05 6.4025 1.25 6.9025 1.05 6.9025 1.25 6.4275 1.05 6.4275 1.25 6.9275 1.05 6.9275 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room4/walls" vertex="-0.05 4.65 0 -0.05 4.65 2.5 -0.05 4.7 0 -0.05 4.7 2.5 3.2 4.65 0 3.2 4.65 2.5 3.2 4.7 0 3.2 4.7 2.5 -0.05 9.35 0 -0.05 9.35 2.5 -0.05 9.4 0 -0.05 9.4 2.5 3.2 9.35 0 3.2 9.35 2.5 3.2 9.4 0 3.2 9.4 2.5 0 4.6 0 0 4.6 2.5 0 9.45 0 0 9.45 2.5 0.05 4.6 0 0.05 4.6 2.5 0.05 9.45 0 0.05 9.45 2.5 3.1 4.6 0 3.1 4.6 2.5 3.1 5.143 0 3.1 5.143 2.5 3.15 4.6 0 3.15 4.6 2.5 3.15 5.143 0 3.15 5.143 2.5 3.1 6.043 0 3.1 6.043 2.5 3.1 7.3 0 3.1 7.3 2.5 3.15 6.043 0 3.15 6.043 2.5 3.15 7.3 0 3.15 7.3 2.5 3.1 5.093 2.1 3.1 5.093 2.5 3.1 6.093 2.1 3.1 6.093 2.5 3.15 5.093 2.1 3.15 5.093 2.5 3.15 6.093 2.1 3.15 6.093 2.5 3.1 7.2 0 3.1 7.2 2.5 3.1 9.45 0 3.1 9.45 2.5 3.15 7.2 0 3.15 7.2 2.5 3.15 9.45 0 3.15 9.45 2.5" texcoord="2.3 0 2.3 1.25 2.325 0 2.325 1.25 3.925 0 3.925 1.25 3.95 0 3.95 1.25 4.65 0 4.65 1.25 4.675 0 4.675 1.25 6.275 0 6.275 1.25 6.3 0 6.3 1.25 2.3 0 2.3 1.25 4.725 0 4.725 1.25 2.325 0 2.325 1.25 4.75 0 4.75 1.25 3.85 0 3.85 1.25 4.1215 0 4.1215 1.25 3.875 0 3.875 1.25 4.1465 0 4.1465 1.25 4.5715 0 4.5715 1.25 5.2 0 5.2 1.25 4.5965 0 4.5965 1.25 5.225 0 5.225 1.25 4.0965 1.05 4.0965 1.25 4.5965 1.05 4.5965 1.25 4.1215 1.05 4.1215 1.25 4.6215 1.05 4.6215 1.25 5.15 0 5.15 1.25 6.275 0 6.275 1.25 5.175 0 5.175 1.25 6.3 0 6.3 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room5/walls" vertex="-0.05 1.25 0 -0.05 1.25 2.5 -0.05 1.3 0 -0.05 1.3 2.5 3.2 1.25 0 3.2 1.25 2.5 3.2 1.3 0 3.2 1.3 2.5 -0.05 4.6 0 -0.05 4.6 2.5 -0.05 4.65 0 -0.05 4.65 2.5 3.2 4.6 0 3.2 4.6 2.5 3.2 4.65 0 3.2 4.65 2.5 0 1.2 0 0 1.2 2.5 0 4.7 0 0 4.7 2.5 0.05 1.2 0 0.05 1.2 2.5 0.05 4.7 0 0.05 4.7 2.5 3.1 1.2 0 3.1 1.2 2.5 3.1 2.722 0 3.1 2.722 2.5 3.15 1.2 0 3.15 1.2 2.5 3.15 2.722 0 3.15 2.722 2.5 3.1 3.622 0 3.1 3.622 2.5 3.1 4.7 0 3.1 4.7 2.5 3.15 3.622 0 3.15 3.622 2.5 3.15 4.7 0 3.15 4.7 2.5 3.1 2.672 2.1 3.1 2.672 2.5 3.1 3.672 2.1 3.1 3.672 2.5 3.15 2.672 2.1 3.15 2.672 2.5 3.15 3.672 2.1 3.15 3.672 2.5" texcoord="0.6 0 0.6 1.25 0.625 0 0.625 1.25 2.225 0 2.225 1.25 2.25 0 2.25 1.25 2.275 0 2.275 1.25 2.3 0 2.3 1.25 3.9 0 3.9 1.25 3.925 0 3.925 1.25 0.6 0 0.6 1.25 2.35 0 2.35 1.25 0.625 0 0.625 1.25 2.375 0 2.375 1.25 2.15 0 2.15 1.25 2.911 0 2.911 1.25 2.175 0 2.175 1.25 2.936 0 2.936 1.25 3.361 0 3.361 1.25 3.9 0 3.9 1.25 3.386 0 3.386 1.25 3.925 0 3.925 1.25 2.886 1.05 2.886 1.25 3.386 1.05 3.386 1.25 2.911 1.05 2.911 1.25 3.411 1.05 3.411 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room6/walls" vertex="3.1 0 0 3.1 0 2.5 3.1 0.05 0 3.1 0.05 2.5 4.45 0 0 4.45 0 2.5 4.45 0.05 0 4.45 0.05 2.5 3.1 7.2 0 3.1 7.2 2.5 3.1 7.25 0 3.1 7.25 2.5 3.25 7.2 0 3.25 7.2 2.5 3.25 7.25 0 3.25 7.25 2.5 4.3 7.2 0 4.3 7.2 2.5 4.3 7.25 0 4.3 7.25 2.5 4.45 7.2 0 4.45 7.2 2.5 4.45 7.25 0 4.45 7.25 2.5 3.15 -0.05 0 3.15 -0.05 2.5 3.15 1.3 0 3.15 1.3 2.5 3.2 -0.05 0 3.2 -0.05 2.5 3.2 1.3 0 3.2 1.3 2.5 3.15 1.2 0 3.15 1.2 2.5 3.15 2.722 0 3.15 2.722 2.5 3.2 1.2 0 3.2 1.2 2.5 3.2 2.722 0 3.2 2.722 2.5 3.15 3.622 0 3.15 3.622 2.5 3.15 4.7 0 3.15 4.7 2.5 3.2 3.622 0 3.2 3.622 2.5 3.2 4.7 0 3.2 4.7 2.5 3.15 2.672 2.1 3.15 2.672 2.5 3.15 3.672 2.1 3.15 3.672 2.5 3.2 2.672 2.1 3.2 2.672 2.5 3.2 3.672 2.1 3.2 3.672 2.5 3.15 4.6 0 3.15 4.6 2.5 3.15 5.143 0 3.15 5.143 2.5 3.2 4.6 0 3.2 4.6 2.5 3.2 5.143 0 3.2 5.143 2.5 3.15 6.043 0 3.15 6.043 2.5 3.15 7.3 0 3.15 7.3 2.5 3.2 6.043 0 3.2 6.043 2.5 3.2 7.3 0 3.2 7.3 2.5 3.15 5.093 2.1 3.15 5.093 2.5 3.15 6.093 2.1 3.15 6.093 2.5 3.2 5.093 2.1 3.2 5.093 2.5 3.2 6.093 2.1 3.2 6.093 2.5 4.35 -0.05 0 4.35 -0.05 2.5 4.35 0.596 0 4.35 0.596 2.5 4.4 -0.05 0 4.4 -0.05 2.5 4.4 0.596 0 4.4 0.596 2.5 4.35 1.496 0 4.35 1.496 2.5 4.35 2.85 0 4.35 2.85 2.5 4.4 1.496 0 4.4 1.496 2.5 4.4 2.85 0 4.4 2.85 2.5 4.35 0.546 2.1 4.35 0.546 2.5 4.35 1.546 2.1 4.35 1.546 2.5 4.4 0.546 2.1 4.4 0.546 2.5 4.4 1.546 2.1 4.4 1.546 2.5 4.35 2.75 0 4.35 2.75 2.5 4.35 4.45 0 4.35 4.45 2.5 4.4 2.75 0 4.4 2.75 2.5 4.4 4.45 0 4.4 4.45 2.5 4.35 4.35 0 4.35 4.35 2.5 4.35 5.564 0 4.35 5.564 2.5 4.4 4.35 0 4.4 4.35 2.5 4.4 5.564 0 4.4 5.564 2.5 4.35 6.464 0 4.35 6.464 2.5 4.35 7.3 0 4.35 7.3 2.5 4.4 6.464 0 4.4 6.464 2.5 4.4 7.3 0 4.4 7.3 2.5 4.35 5.514 2.1 4.35 5.514 2.5 4.35 6.514 2.1 4.35 6.514 2.5 4.4 5.514 2.1 4.4 5.514 2.5 4.4 6.514 2.1 4.4 6.514 2.5" texcoord="1.55 0 1.55 1.25 1.575 0 1.575 1.25 2.225 0 2.225 1.25 2.25 0 2.25 1.25 5.15 0 5.15 1.25 5.175 0 5.175 1.25 5.225 0 5.225 1.25 5.25 0 5.25 1.25 5.75 0 5.75 1.25 5.775 0 5.775 1.25 5.825 0 5.825 1.25 5.85 0 5.85 1.25 1.55 0 1.55 1.25 2.225 0 2.225 1.25 1.575 0 1.575 1.25 2.25 0 2.25 1.25 2.175 0 2.175 1.25 2.936 0 2.936 1.25 2.2 0 2.2 1.25 2.961 0 2.961 1.25 3.386 0 3.386 1.25 3.925 0 3.925 1.25 3.411 0 3.411 1.25 3.95 0 3.95 1.25 2.911 1.05 2.911 1.25 3.411 1.05 3.411 1.25 2.936 1.05 2.936 1.25 3.436 1.05 3.436 1.25 3.875 0 3.875 1.25 4.1465 0 4.1465 1.25 3.9 0 3.9 1.25 4.1715 0 4.1715 1.25 4.5965 0 4.5965 1.25 5.225 0 5.225 1.25 4.6215 0 4.6215 1.25 5.25 0 5.25 1.25 4.1215 1.05 4.1215 1.25 4.6215 1.05 4.6215 1.25 4.1465 1.05 4.1465 1.25 4.6465 1.05 4.6465 1.25 2.15 0 2.15 1.25 2.473 0 2.473 1.25 2.175 0 2.175 1.25 2.498 0 2.498 1.25 2.923 0 2.923 1.25 3.6 0 3.6 1.25 2.948 0 2.948 1.25 3.625 0 3.625 1.25 2.448 1.05 2.448 1.25 2.948 1.05 2.948 1.25 2.473 1.05 2.473 1.25 2.973 1.05 2.973 1.25 3.55 0 3.55 1.25 4.4 0 4.4 1.25 3.575 0 3.575 1.25 4.425 0 4.425 1.25 4.35 0 4.35 1.25 4.957 0 4.957 1.25 4.375 0 4.375 1.25 4.982 0 4.982 1.25 5.407 0 5.407 1.25 5.825 0 5.825 1.25 5.432 0 5.432 1.25 5.85 0 5.85 1.25 4.932 1.05 4.932 1.25 5.432 1.05 5.432 1.25 4.957 1.05 4.957 1.25 5.457 1.05 5.457 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102 105 107 104 108 105 104 104 107 106 106 108 104 105 111 107 109 105 108 109 111 105 107 111 106 110 108 106 106 111 110 110 109 108 111 109 110 113 115 112 116 113 112 112 115 114 114 116 112 113 119 115 117 113 116 117 119 113 115 119 114 118 116 114 114 119 118 118 117 116 119 117 118 121 123 120 124 121 120 120 123 122 122 124 120 121 127 123 125 121 124 125 127 121 123 127 122 126 124 122 122 127 126 126 125 124 127 125 126 129 131 128 132 129 128 128 131 130 130 132 128 129 135 131 133 129 132 133 135 129 131 135 130 134 132 130 130 135 134 134 133 132 135 133 134"/>
    <mesh name="struct/exterior/walls" vertex="3.1 -0.05 0 3.1 -0.05 2.5 3.1 0 0 3.1 0 2.5 4.45 -0.05 0 4.45 -0.05 2.5 4.45 0 0 4.45 0 2.5 4.35 -0.05 0 4.35 -0.05 2.5 4.35 0 0 4.35 0 2.5 8.85 -0.05 0 8.85 -0.05 2.5 8.85 0 0 8.85 0 2.5 -0.05 1.2 0 -0.05 1.2 2.5 -0.05 1.25 0 -0.05 1.25 2.5 3.2 1.2 0 3.2 1.2 2.5 3.2 1.25 0 3.2 1.25 2.5 4.35 2.8 0 4.35 2.8 2.5 4.35 2.85 0 4.35 2.85 2.5 8.85 2.8 0 8.85 2.8 2.5 8.85 2.85 0 8.85 2.85 2.5 4.35 4.35 0 4.35 4.35 2.5 4.35 4.4 0 4.35 4.4 2.5 8.85 4.35 0 8.85 4.35 2.5 8.85 4.4 0 8.85 4.4 2.5 -0.05 11.1 0 -0.05 11.1 2.5 -0.05 11.15 0 -0.05 11.15 2.5 3.2 11.1 0 3.2 11.1 2.5 3.2 11.15 0 3.2 11.15 2.5 3.1 11.1 0 3.1 11.1 2.5 3.1 11.15 0 3.1 11.15 2.5 8.85 11.1 0 8.85 11.1 2.5 8.85 11.15 0 8.85 11.15 2.5 -0.05 1.2 0 -0.05 1.2 2.5 -0.05 4.7 0 -0.05 4.7 2.5 0 1.2 0 0 1.2 2.5 0 4.7 0 0 4.7 2.5 -0.05 4.6 0 -0.05 4.6 2.5 -0.05 9.45 0 -0.05 9.45 2.5 0 4.6 0 0 4.6 2.5 0 9.45 0 0 9.45 2.5 -0.05 9.35 0 -0.05 9.35 2.5 -0.05 11.15 0 -0.05 11.15 2.5 0 9.35 0 0 9.35 2.5 0 11.15 0 0 11.15 2.5 3.1 -0.05 0 3.1 -0.05 2.5 3.1 1.3 0 3.1 1.3 2.5 3.15 -0.05 0 3.15 -0.05 2.5 3.15 1.3 0 3.15 1.3 2.5 4.4 2.75 0 4.4 2.75 2.5 4.4 4.45 0 4.4 4.45 2.5 4.45 2.75 0 4.45 2.75 2.5 4.45 4.45 0 4.45 4.45 2.5 8.8 -0.05 0 8.8 -0.05 2.5 8.8 2.85 0 8.8 2.85 2.5 8.85 -0.05 0 8.85 -0.05 2.5 8.85 2.85 0 8.85 2.85 2.5 8.8 4.35 0 8.8 4.35 2.5 8.8 7.3 0 8.8 7.3 2.5 8.85 4.35 0 8.85 4.35 2.5 8.85 7.3 0 8.85 7.3 2.5 8.8 7.2 0 8.8 7.2 2.5 8.8 11.15 0 8.8 11.15 2.5 8.85 7.2 0 8.85 7.2 2.5 8.85 11.15 0 8.85 11.15 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102 105 107 104 108 105 104 104 107 106 106 108 104 105 111 107 109 105 108 109 111 105 107 111 106 110 108 106 106 111 110 110 109 108 111 109 110 113 115 112 116 113 112 112 115 114 114 116 112 113 119 115 117 113 116 117 119 113 115 119 114 118 116 114 114 119 118 118 117 116 119 117 118"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="clutter/coffee_table/0/visual0" content_type="model/obj" file="meshes/coffee_table_0_visual0.obj"/>
    <mesh name="clutter/coffee_table/0/visual1" content_type="model/obj" file="meshes/coffee_table_0_visual1.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/side_table/1/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/1/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/1/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="clutter/shelf/0/visual0" content_type="model/obj" file="meshes/shelf_0_visual0.obj"/>
    <mesh name="clutter/shelf/0/visual1" content_type="model/obj" file="meshes/shelf_0_visual1.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/dining_table/0/visual0" content_type="model/obj" file="meshes/dining_table_1_visual0.obj"/>
    <mesh name="obj/dining_table/0/visual1" content_type="model/obj" file="meshes/dining_table_1_visual1.obj"/>
    <mesh name="obj/chair/2/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/2/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/2/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="obj/chair/3/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/3/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/3/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="obj/chair/4/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/4/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/4/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="clutter/rug/0/visual0" content_type="model/obj" file="meshes/rug_1_visual0.obj"/>
    <mesh name="clutter/rug/0/visual1" content_type="model/obj" file="meshes/rug_1_visual1.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="clutter/side_table/2/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/2/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/wardrobe/0/visual0" content_type="model/obj" file="meshes/wardrobe_1_visual0.obj"/>
    <mesh name="clutter/wardrobe/0/visual1" content_type="model/obj" file="meshes/wardrobe_1_visual1.obj"/>
    <mesh name="clutter/wardrobe/0/visual2" content_type="model/obj" file="meshes/wardrobe_1_visual2.obj"/>
    <mesh name="clutter/dresser/0/visual0" content_type="model/obj" file="meshes/dresser_0_visual0.obj"/>
    <mesh name="clutter/dresser/0/visual1" content_type="model/obj" file="meshes/dresser_0_visual1.obj"/>
    <mesh name="clutter/floor_lamp/0/visual0" content_type="model/obj" file="meshes/floor_lamp_0_visual0.obj"/>
    <mesh name="clutter/floor_lamp/0/visual1" content_type="model/obj" file="meshes/floor_lamp_0_visual1.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/side_table/3/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/3/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/side_table/4/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/4/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/shelf/1/visual0" content_type="model/obj" file="meshes/shelf_0_visual0.obj"/>
    <mesh name="clutter/shelf/1/visual1" content_type="model/obj" file="meshes/shelf_0_visual1.obj"/>
    <mesh name="obj/potted_plant/3/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/3/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/0/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/potted_plant/4/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/4/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/0/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/cup/1/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/1/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/book/1/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/1/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/0/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="clutter/table_lamp/1/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/1/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/1/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/clock/0/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/0/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/vase/1/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/book/2/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/2/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/2/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/cup/2/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/2/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/vase/2/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/cup/3/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/3/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="5.4 6.55 0.1" pos="4.4 5.55 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="4.45 5.6 0.025" pos="4.4 5.55 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="0.675 0.05 1.25" pos="3.775 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="2.25 0.05 1.25" pos="6.6 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="1.625 0.05 1.25" pos="1.575 1.25 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="2.25 0.05 1.25" pos="6.6 2.8 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="2.25 0.05 1.25" pos="6.6 4.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="1.625 0.05 1.25" pos="1.575 4.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.075 0.05 1.25" pos="3.175 7.25 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.075 0.05 1.25" pos="4.375 7.25 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.8005 0.05 1.25" pos="5.1505 7.25 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.9995 0.05 1.25" pos="7.8505 7.25 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="1.625 0.05 1.25" pos="1.575 9.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="1.625 0.05 1.25" pos="1.575 11.1 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="2.875 0.05 1.25" pos="5.975 11.1 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 1.75 1.25" pos="0 2.95 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 2.425 1.25" pos="0 7.025 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 0.9 1.25" pos="0 10.25 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 0.675 1.25" pos="3.15 0.625 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 0.761 1.25" pos="3.15 1.961 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 0.539 1.25" pos="3.15 4.161 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 0.2715 1.25" pos="3.15 4.8715 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 0.6285 1.25" pos="3.15 6.6715 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="0.05 1.125 1.25" pos="3.15 8.325 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 0.2025 1.25" pos="3.15 9.5525 1.25" type="box" group="3"/>
    <geom name="struct/wall/col23" size="0.05 0.2475 1.25" pos="3.15 10.9025 1.25" type="box" group="3"/>
    <geom name="struct/wall/col24" size="0.05 0.323 1.25" pos="4.4 0.273 1.25" type="box" group="3"/>
    <geom name="struct/wall/col25" size="0.05 0.677 1.25" pos="4.4 2.173 1.25" type="box" group="3"/>
    <geom name="struct/wall/col26" size="0.05 0.85 1.25" pos="4.4 3.6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col27" size="0.05 0.607 1.25" pos="4.4 4.957 1.25" type="box" group="3"/>
    <geom name="struct/wall/col28" size="0.05 0.418 1.25" pos="4.4 6.882 1.25" type="box" group="3"/>
    <geom name="struct/wall/col29" size="0.05 1.45 1.25" pos="8.8 1.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col30" size="0.05 1.475 1.25" pos="8.8 5.825 1.25" type="box" group="3"/>
    <geom name="struct/wall/col31" size="0.05 1.975 1.25" pos="8.8 9.175 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="2.825 1.925 0.005" pos="5.975 9.175 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-5.9508e-14 -9.05942e-14 -1.24345e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.943 0.926 0.892 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="2.2 1.425 0.005" pos="6.6 5.825 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-5.32907e-14 -4.61853e-14 -1.02141e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.926 0.81 0.71 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="2.2 1.4 0.005" pos="6.6 1.4 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-6.57252e-14 -1.37668e-14 -1.24345e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.698 0.768 0.841 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="1.575 0.85 0.005" pos="1.575 10.25 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-6.66134e-15 -5.50671e-14 -6.88338e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.876 0.84 0.914 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="1.575 2.375 0.005" pos="1.575 7.025 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room4/floor"/>
    <geom name="struct/room4/walls" pos="-6.88338e-15 -3.10862e-14 -5.55112e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.891 0.843 0.827 1" material="struct/room4/walls" mesh="struct/room4/walls"/>
    <geom name="struct/room5/floor" size="1.575 1.7 0.005" pos="1.575 2.95 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room5/floor"/>
    <geom name="struct/room5/walls" pos="-9.54792e-15 -1.82077e-14 -7.77156e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.804 0.89 0.906 1" material="struct/room5/walls" mesh="struct/room5/walls"/>
    <geom name="struct/room6/floor" size="0.625 3.625 0.005" pos="3.775 3.625 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room6/floor"/>
    <geom name="struct/room6/walls" pos="-1.15463e-14 -8.88178e-15 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.796 0.834 0.844 1" material="struct/room6/walls" mesh="struct/room6/walls"/>
    <geom name="struct/exterior/walls" pos="-2.84217e-14 -3.55271e-14 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="4.4 5.55 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.48 0.446 0.394" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="4.4 5.55 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.48 0.446 0.394" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="7.0019 10.6025 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="3.05311e-16 0 -2.16493e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.436 0.454 0.476 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="-1.94289e-16 0 -3.21965e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.525 0.227 0.191 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="4.26205e-18 0 -4.02456e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.078 0.078 0.089 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.4275 0.7364 0.265" pos="0 0 0.265" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.09 0.5764 0.1447" pos="-0.3375 0 0.6747" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.4275 0.08 0.055" pos="0 -0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.4275 0.08 0.055" pos="0 0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.0019 9.3667 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/coffee_table/0/root">
        <geom name="clutter/coffee_table/0/visual0" pos="0 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.44 0.278 0.167 1" mesh="clutter/coffee_table/0/visual0"/>
        <geom name="clutter/coffee_table/0/visual1" pos="0 0 -1.02696e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.779 0.793 0.797 1" mesh="clutter/coffee_table/0/visual1"/>
        <geom name="clutter/coffee_table/0/col0" size="0.3083 0.5578 0.015" pos="0 0 0.4006" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col1" size="0.2683 0.5178 0.01" pos="0 0 0.11" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col2" size="0.0225 0.0225 0.1928" pos="-0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col3" size="0.0225 0.0225 0.1928" pos="-0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col4" size="0.0225 0.0225 0.1928" pos="0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col5" size="0.0225 0.0225 0.1928" pos="0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.0034 10.8362 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.844 0.713 0.554 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.797 0.804 0.846 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.0004 10.8362 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/1/root">
        <geom name="clutter/side_table/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.325 0.213 0.137 1" mesh="clutter/side_table/1/visual0"/>
        <geom name="clutter/side_table/1/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.298 0.291 0.313 1" mesh="clutter/side_table/1/visual1"/>
        <geom name="clutter/side_table/1/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.0288 7.5363 0" quat="0.707107 0 0 0.707107">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.323 0.217 0.138 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.216 0.215 0.231 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.072 0.081 0.1 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.5991 8.8915 0">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.302 0.427 0.326 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.307 0.437 0.328 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.669 0.496 0.318 1" mesh="obj/chair/0/visual2"/>
        <geom name="obj/chair/0/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.1517 7.6991 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.249 0.325 0.477 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.255 0.341 0.494 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.617 0.453 0.296 1" mesh="obj/chair/1/visual2"/>
        <geom name="obj/chair/1/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.5762 9.4256 0" quat="0 0 0 1">
      <body name="clutter/shelf/0/root">
        <geom name="clutter/shelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.958 0.951 0.94 1" mesh="clutter/shelf/0/visual0"/>
        <geom name="clutter/shelf/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.47 0.289 0.176 1" mesh="clutter/shelf/0/visual1"/>
        <geom name="clutter/shelf/0/col0" size="0.1538 0.0125 0.6658" pos="0 -0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col1" size="0.1538 0.0125 0.6658" pos="0 0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col2" size="0.1538 0.4876 0.05" pos="0 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col3" size="0.1538 0.4626 0.0125" pos="0 0 0.4897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col4" size="0.1538 0.4626 0.0125" pos="0 0 0.8918" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col5" size="0.1538 0.4626 0.0125" pos="0 0 1.319" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.0205 10.8023 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.852 0.821 0.762 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.176 0.368 0.164 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.0902 4.8015 0" quat="0.707107 0 0 0.707107">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.703 0.727 0.743 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.205 0.206 0.229 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.0617 4.78 0" quat="0.707107 0 0 0.707107">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.2 0.27 0.396 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.811 0.797 0.776 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.289 0.29 0.304 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.4723 4.7388 0">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.956 0.954 0.948 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.17 0.359 0.162 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.9402 1.6972 0">
      <body name="obj/dining_table/0/root">
        <geom name="obj/dining_table/0/visual0" pos="0 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.563 0.375 0.221 1" mesh="obj/dining_table/0/visual0"/>
        <geom name="obj/dining_table/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.687 0.545 0.294 1" mesh="obj/dining_table/0/visual1"/>
        <geom name="obj/dining_table/0/col0" size="0.4945 0.0325" pos="0 0 0.727" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col1" size="0.06 0.2722" pos="0 0 0.4222" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col2" size="0.28 0.075" pos="0 0 0.075" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.1335 1.6972 0">
      <body name="obj/chair/2/root">
        <geom name="obj/chair/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.243 0.315 0.46 1" mesh="obj/chair/2/visual0"/>
        <geom name="obj/chair/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.063 0.071 1" mesh="obj/chair/2/visual1"/>
        <geom name="obj/chair/2/visual2" pos="-1.38778e-16 0 -6.66134e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.757 0.767 0.777 1" mesh="obj/chair/2/visual2"/>
        <geom name="obj/chair/2/col0" size="0.2449 0.055" pos="0.0243 0 0.055" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col1" size="0.03 0.1477" pos="0.0243 0 0.2577" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col2" size="0.23 0.24 0.04" pos="0.0243 0 0.4454" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col3" size="0.03 0.22 0.2639" pos="-0.1957 0 0.7493" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col4" size="0.125 0.03 0.115" pos="-0.0007 -0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col5" size="0.125 0.03 0.115" pos="-0.0007 0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.7469 1.6972 0" quat="0 0 0 -1">
      <body name="obj/chair/3/root">
        <geom name="obj/chair/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.308 0.435 0.331 1" mesh="obj/chair/3/visual0"/>
        <geom name="obj/chair/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.853 0.859 0.844 1" mesh="obj/chair/3/visual1"/>
        <geom name="obj/chair/3/visual2" pos="-1.38778e-16 0 -6.66134e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.652 0.526 0.288 1" mesh="obj/chair/3/visual2"/>
        <geom name="obj/chair/3/col0" size="0.2449 0.055" pos="0.0243 0 0.055" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col1" size="0.03 0.1477" pos="0.0243 0 0.2577" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col2" size="0.23 0.24 0.04" pos="0.0243 0 0.4454" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col3" size="0.03 0.22 0.2639" pos="-0.1957 0 0.7493" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col4" size="0.125 0.03 0.115" pos="-0.0007 -0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col5" size="0.125 0.03 0.115" pos="-0.0007 0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.9402 0.8905 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/4/root">
        <geom name="obj/chair/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.519 0.224 0.186 1" mesh="obj/chair/4/visual0"/>
        <geom name="obj/chair/4/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.835 0.838 0.833 1" mesh="obj/chair/4/visual1"/>
        <geom name="obj/chair/4/visual2" pos="-1.38778e-16 0 -6.66134e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.296 0.296 0.32 1" mesh="obj/chair/4/visual2"/>
        <geom name="obj/chair/4/col0" size="0.2449 0.055" pos="0.0243 0 0.055" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col1" size="0.03 0.1477" pos="0.0243 0 0.2577" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col2" size="0.23 0.24 0.04" pos="0.0243 0 0.4454" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col3" size="0.03 0.22 0.2639" pos="-0.1957 0 0.7493" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col4" size="0.125 0.03 0.115" pos="-0.0007 -0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col5" size="0.125 0.03 0.115" pos="-0.0007 0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.9402 1.6972 0">
      <body name="clutter/rug/0/root">
        <geom name="clutter/rug/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.302 0.427 0.33 1" mesh="clutter/rug/0/visual0"/>
        <geom name="clutter/rug/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.566 0.486 0.243 1" mesh="clutter/rug/0/visual1"/>
      </body>
    </frame>
    <frame pos="4.6538 2.5462 0" quat="0 0 0 1">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.192 0.191 0.209 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.18 0.374 0.17 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.4132 10.7923 0">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="2.77556e-16 1.13659e-17 -1.16573e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.9 0.902 0.859 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" pos="-4.23273e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.991 0.982 0.934 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/col0" size="0.2483 0.1839 0.22" pos="0.09 0 0.22" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.0975 0.205 0.2041" pos="-0.2458 0 0.5841" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.8448 9.78 0" quat="0.707107 0 0 0.707107">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.798 0.75 0.629 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.209 0.212 0.22 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.715 0.735 0.748 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.0503 5.2284 0">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.626 0.458 0.295 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.975 0.949 0.935 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.244 0.318 0.466 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2638 5.9765 0">
      <body name="clutter/side_table/2/root">
        <geom name="clutter/side_table/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.341 0.232 0.146 1" mesh="clutter/side_table/2/visual0"/>
        <geom name="clutter/side_table/2/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.748 0.758 0.792 1" mesh="clutter/side_table/2/visual1"/>
        <geom name="clutter/side_table/2/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.3669 7.8573 0">
      <body name="clutter/wardrobe/0/root">
        <geom name="clutter/wardrobe/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.811 0.693 0.535 1" mesh="clutter/wardrobe/0/visual0"/>
        <geom name="clutter/wardrobe/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.287 0.315 0.344 1" mesh="clutter/wardrobe/0/visual1"/>
        <geom name="clutter/wardrobe/0/visual2" pos="-7.77156e-16 -4.16334e-17 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.663 0.527 0.291 1" mesh="clutter/wardrobe/0/visual2"/>
        <geom name="clutter/wardrobe/0/col0" size="0.2894 0.8257 1.0787" pos="-0.0075 0 1.0787" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.8538 7.4448 0" quat="0 0 0 1">
      <body name="clutter/dresser/0/root">
        <geom name="clutter/dresser/0/visual0" pos="-2.77556e-17 -1.15805e-23 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.851 0.733 0.57 1" mesh="clutter/dresser/0/visual0"/>
        <geom name="clutter/dresser/0/visual1" pos="-5.82867e-16 0 -1.27676e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.788 0.799 0.823 1" mesh="clutter/dresser/0/visual1"/>
        <geom name="clutter/dresser/0/col0" size="0.2137 0.5157 0.4409" pos="-0.0125 0 0.4409" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.364 9.155 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/floor_lamp/0/root">
        <geom name="clutter/floor_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.847 0.878 0.899 1" mesh="clutter/floor_lamp/0/visual0"/>
        <geom name="clutter/floor_lamp/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.972 0.946 0.925 1" mesh="clutter/floor_lamp/0/visual1"/>
        <geom name="clutter/floor_lamp/0/col0" size="0.14 0.015" pos="0 0 0.015" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/floor_lamp/0/col1" size="0.015 0.6224" pos="0 0 0.6524" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.575 2.332 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.858 0.715 0.566 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.923 0.908 0.87 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.621 0.507 0.253 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.6429 1.5138 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/side_table/3/root">
        <geom name="clutter/side_table/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.685 0.493 0.318 1" mesh="clutter/side_table/3/visual0"/>
        <geom name="clutter/side_table/3/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.3 0.301 0.328 1" mesh="clutter/side_table/3/visual1"/>
        <geom name="clutter/side_table/3/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/3/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/3/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/3/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/3/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.5071 1.5138 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/side_table/4/root">
        <geom name="clutter/side_table/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.614 0.451 0.288 1" mesh="clutter/side_table/4/visual0"/>
        <geom name="clutter/side_table/4/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.676 0.529 0.294 1" mesh="clutter/side_table/4/visual1"/>
        <geom name="clutter/side_table/4/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/4/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/4/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/4/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/4/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.7011 0.2238 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/shelf/1/root">
        <geom name="clutter/shelf/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.314 0.35 0.382 1" mesh="clutter/shelf/1/visual0"/>
        <geom name="clutter/shelf/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.571 0.376 0.227 1" mesh="clutter/shelf/1/visual1"/>
        <geom name="clutter/shelf/1/col0" size="0.1538 0.0125 0.6658" pos="0 -0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/1/col1" size="0.1538 0.0125 0.6658" pos="0 0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/1/col2" size="0.1538 0.4876 0.05" pos="0 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/1/col3" size="0.1538 0.4626 0.0125" pos="0 0 0.4897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/1/col4" size="0.1538 0.4626 0.0125" pos="0 0 0.8918" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/1/col5" size="0.1538 0.4626 0.0125" pos="0 0 1.319" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.3738 4.5722 0">
      <body name="obj/potted_plant/3/root">
        <geom name="obj/potted_plant/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.182 0.179 0.202 1" mesh="obj/potted_plant/3/visual0"/>
        <geom name="obj/potted_plant/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.197 0.391 0.273 1" mesh="obj/potted_plant/3/visual1"/>
        <geom name="obj/potted_plant/3/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/3/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.9512 9.3262 0.4156" quat="0.83979 0 0 0.542911">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.158 0.214 0.341 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.078 0.069 0.068 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.948 0.938 0.918 1" mesh="obj/book/0/visual2"/>
        <geom name="obj/book/0/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.3766 9.4483 0.4156" quat="0.921392 0 0 0.388635">
      <body name="obj/potted_plant/4/root">
        <geom name="obj/potted_plant/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.189 0.331 0.562 1" mesh="obj/potted_plant/4/visual0"/>
        <geom name="obj/potted_plant/4/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.234 0.474 0.188 1" mesh="obj/potted_plant/4/visual1"/>
        <geom name="obj/potted_plant/4/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/4/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.9903 10.8335 0.5462" quat="0.997783 0 0 0.0665508">
      <body name="clutter/table_lamp/0/root">
        <geom name="clutter/table_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.608 0.25 0.204 1" mesh="clutter/table_lamp/0/visual0"/>
        <geom name="clutter/table_lamp/0/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.849 0.814 0.781 1" mesh="clutter/table_lamp/0/visual1"/>
        <geom name="clutter/table_lamp/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.747 0.77 0.78 1" mesh="clutter/table_lamp/0/visual2"/>
        <geom name="clutter/table_lamp/0/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/0/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.5899 9.0544 0.9043" quat="-3.67321e-06 0 0 -1">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.673 0.357 0.228 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.237 0.133 0.068 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.6324 9.6851 0.5022">
      <body name="obj/cup/1/root">
        <geom name="obj/cup/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.797 0.778 0.713 1" mesh="obj/cup/1/visual0"/>
        <geom name="obj/cup/1/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.177 0.098 0.049 1" mesh="obj/cup/1/visual1"/>
        <geom name="obj/cup/1/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.7789 4.6858 0.8879" quat="0.837885 0 0 -0.545847">
      <body name="obj/book/1/root">
        <geom name="obj/book/1/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.536 0.323 0.178 1" mesh="obj/book/1/visual0"/>
        <geom name="obj/book/1/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.937 0.901 0.813 1" mesh="obj/book/1/visual1"/>
        <geom name="obj/book/1/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2142 6.0444 0.5462" quat="0.783853 0 0 0.620947">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.315 0.469 0.398 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.199 0.391 0.274 1" mesh="obj/vase/0/visual1"/>
        <geom name="obj/vase/0/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.879 7.2579 0.8817" quat="0.0858904 0 0 -0.996305">
      <body name="clutter/table_lamp/1/root">
        <geom name="clutter/table_lamp/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.211 0.368 0.63 1" mesh="clutter/table_lamp/1/visual0"/>
        <geom name="clutter/table_lamp/1/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.856 0.877 0.899 1" mesh="clutter/table_lamp/1/visual1"/>
        <geom name="clutter/table_lamp/1/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.295 0.298 0.314 1" mesh="clutter/table_lamp/1/visual2"/>
        <geom name="clutter/table_lamp/1/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/1/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.9272 7.6962 0.8817" quat="0.908987 0 0 0.416825">
      <body name="obj/clock/0/root">
        <geom name="obj/clock/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.811 0.683 0.542 1" mesh="obj/clock/0/visual0"/>
        <geom name="obj/clock/0/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.914 0.851 0.751 1" mesh="obj/clock/0/visual1"/>
        <geom name="obj/clock/0/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.676 0.532 0.294 1" mesh="obj/clock/0/visual2"/>
        <geom name="obj/clock/0/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.5306 1.5819 0.5462" quat="0.542488 0 0 -0.840063">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.156 0.258 0.465 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.917 0.892 0.802 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.861 0.881 0.879 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.6879 1.4939 0.5462" quat="0.999949 0 0 -0.0100498">
      <body name="obj/vase/1/root">
        <geom name="obj/vase/1/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.311 0.466 0.394 1" mesh="obj/vase/1/visual0"/>
        <geom name="obj/vase/1/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.8268 0.225 1.3315" quat="0.931838 0 0 -0.362874">
      <body name="obj/book/2/root">
        <geom name="obj/book/2/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.577 0.344 0.191 1" mesh="obj/book/2/visual0"/>
        <geom name="obj/book/2/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.304 0.174 0.104 1" mesh="obj/book/2/visual1"/>
        <geom name="obj/book/2/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.928 0.926 0.906 1" mesh="obj/book/2/visual2"/>
        <geom name="obj/book/2/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.0481 0.2024 0.1" quat="0.707105 0 0 -0.707108">
      <body name="obj/cup/2/root">
        <geom name="obj/cup/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.208 0.365 0.628 1" mesh="obj/cup/2/visual0"/>
        <geom name="obj/cup/2/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.251 0.141 0.072 1" mesh="obj/cup/2/visual1"/>
        <geom name="obj/cup/2/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.539 0.1882 0.1" quat="0.707105 0 0 -0.707108">
      <body name="obj/vase/2/root">
        <geom name="obj/vase/2/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.727 0.385 0.245 1" mesh="obj/vase/2/visual0"/>
        <geom name="obj/vase/2/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.6233 0.285 0.5022" quat="0.707105 0 0 -0.707108">
      <body name="obj/cup/3/root">
        <geom name="obj/cup/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.63 0.263 0.212 1" mesh="obj/cup/3/visual0"/>
        <geom name="obj/cup/3/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.236 0.131 0.066 1" mesh="obj/cup/3/visual1"/>
        <geom name="obj/cup/3/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
