<mujoco model="Quorn">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.301 0.315 0.328" diffuse="0.395 0.395 0.395" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="clutter/coffee_table/0/main"/>
    <default class="clutter/rug/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/couch/1/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/oven/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/dining_table/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="obj/chair/2/main"/>
    <default class="obj/chair/3/main"/>
    <default class="clutter/floor_lamp/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="clutter/side_table/1/main"/>
    <default class="clutter/wardrobe/0/main"/>
    <default class="clutter/bookshelf/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/1/main"/>
    <default class="obj/bed/1/main"/>
    <default class="clutter/side_table/2/main"/>
    <default class="clutter/wardrobe/1/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/bed/2/main"/>
    <default class="clutter/rug/1/main"/>
    <default class="clutter/wardrobe/2/main"/>
    <default class="clutter/shelf/0/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/potted_plant/3/main"/>
    <default class="obj/book/1/main"/>
    <default class="obj/vase/0/main"/>
    <default class="clutter/table_lamp/0/main"/>
    <default class="obj/book/2/main"/>
    <default class="obj/clock/0/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/potted_plant/4/main"/>
    <default class="obj/book/3/main"/>
    <default class="obj/book/4/main"/>
    <default class="obj/book/5/main"/>
    <default class="obj/book/6/main"/>
    <default class="obj/book/7/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="wood_1" file="wood_1.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_0" file="tiles_0.png"/>
    <texture type="2d" colorspace="linear" name="wood_0" file="wood_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_1" file="tiles_1.png"/>
    <texture type="2d" colorspace="linear" name="carpet_0" file="carpet_0.png"/>
    <material name="struct/room0/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.838 0.672 0.483 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.956 0.97 0.951 1"/>
    <material name="struct/room1/floor" texture="tiles_0" texrepeat="0.833333 0.833333" texuniform="true" specular="0.1" shininess="0.2" rgba="0.651 0.735 0.829 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.85 0.901 0.833 1"/>
    <material name="struct/room2/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.608 0.445 0.301 1"/>
    <material name="struct/room2/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.699 0.759 0.857 1"/>
    <material name="struct/room3/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.881 0.662 0.484 1"/>
    <material name="struct/room3/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.832 0.888 0.905 1"/>
    <material name="struct/room4/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.665 0.724 0.796 1"/>
    <material name="struct/room4/walls" texture="tiles_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.968 0.943 0.944 1"/>
    <material name="struct/room5/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.807 0.78 0.659 1"/>
    <material name="struct/room5/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.73 0.805 0.748 1"/>
    <material name="struct/room6/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.37 0.36 0.4 1"/>
    <material name="struct/room6/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.911 0.865 0.781 1"/>
    <material name="struct/room7/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.716 0.697 0.739 1"/>
    <material name="struct/room7/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.918 0.905 0.816 1"/>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 3.25 0 0 3.25 0 2.5 3.25 0.05 0 3.25 0.05 2.5 -0.05 5.85 0 -0.05 5.85 2.5 -0.05 5.9 0 -0.05 5.9 2.5 1.15 5.85 0 1.15 5.85 2.5 1.15 5.9 0 1.15 5.9 2.5 2.05 5.85 0 2.05 5.85 2.5 2.05 5.9 0 2.05 5.9 2.5 3.25 5.85 0 3.25 5.85 2.5 3.25 5.9 0 3.25 5.9 2.5 1.1 5.85 2.1 1.1 5.85 2.5 1.1 5.9 2.1 1.1 5.9 2.5 2.1 5.85 2.1 2.1 5.85 2.5 2.1 5.9 2.1 2.1 5.9 2.5 0 -0.05 0 0 -0.05 2.5 0 5.95 0 0 5.95 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 5.95 0 0.05 5.95 2.5 3.15 -0.05 0 3.15 -0.05 2.5 3.15 0.3 0 3.15 0.3 2.5 3.2 -0.05 0 3.2 -0.05 2.5 3.2 0.3 0 3.2 0.3 2.5 3.15 4.3 0 3.15 4.3 2.5 3.15 4.65 0 3.15 4.65 2.5 3.2 4.3 0 3.2 4.3 2.5 3.2 4.65 0 3.2 4.65 2.5 3.15 4.55 0 3.15 4.55 2.5 3.15 4.7 0 3.15 4.7 2.5 3.2 4.55 0 3.2 4.55 2.5 3.2 4.7 0 3.2 4.7 2.5 3.15 5.8 0 3.15 5.8 2.5 3.15 5.95 0 3.15 5.95 2.5 3.2 5.8 0 3.2 5.8 2.5 3.2 5.95 0 3.2 5.95 2.5" texcoord="-0.025 0 -0.025 1.25 0 0 0 1.25 1.625 0 1.625 1.25 1.65 0 1.65 1.25 2.9 0 2.9 1.25 2.925 0 2.925 1.25 3.5 0 3.5 1.25 3.525 0 3.525 1.25 3.95 0 3.95 1.25 3.975 0 3.975 1.25 4.55 0 4.55 1.25 4.575 0 4.575 1.25 3.475 1.05 3.475 1.25 3.5 1.05 3.5 1.25 3.975 1.05 3.975 1.25 4 1.05 4 1.25 -0.025 0 -0.025 1.25 2.975 0 2.975 1.25 0 0 0 1.25 3 0 3 1.25 1.55 0 1.55 1.25 1.725 0 1.725 1.25 1.575 0 1.575 1.25 1.75 0 1.75 1.25 3.725 0 3.725 1.25 3.9 0 3.9 1.25 3.75 0 3.75 1.25 3.925 0 3.925 1.25 3.85 0 3.85 1.25 3.925 0 3.925 1.25 3.875 0 3.875 1.25 3.95 0 3.95 1.25 4.475 0 4.475 1.25 4.55 0 4.55 1.25 4.5 0 4.5 1.25 4.575 0 4.575 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="struct/room1/walls" vertex="3.15 0 0 3.15 0 2.5 3.15 0.05 0 3.15 0.05 2.5 5.95 0 0 5.95 0 2.5 5.95 0.05 0 5.95 0.05 2.5 3.15 4.55 0 3.15 4.55 2.5 3.15 4.6 0 3.15 4.6 2.5 4.314 4.55 0 4.314 4.55 2.5 4.314 4.6 0 4.314 4.6 2.5 5.214 4.55 0 5.214 4.55 2.5 5.214 4.6 0 5.214 4.6 2.5 5.95 4.55 0 5.95 4.55 2.5 5.95 4.6 0 5.95 4.6 2.5 4.264 4.55 2.1 4.264 4.55 2.5 4.264 4.6 2.1 4.264 4.6 2.5 5.264 4.55 2.1 5.264 4.55 2.5 5.264 4.6 2.1 5.264 4.6 2.5 3.2 -0.05 0 3.2 -0.05 2.5 3.2 0.3 0 3.2 0.3 2.5 3.25 -0.05 0 3.25 -0.05 2.5 3.25 0.3 0 3.25 0.3 2.5 3.2 4.3 0 3.2 4.3 2.5 3.2 4.65 0 3.2 4.65 2.5 3.25 4.3 0 3.25 4.3 2.5 3.25 4.65 0 3.25 4.65 2.5 5.85 -0.05 0 5.85 -0.05 2.5 5.85 4.65 0 5.85 4.65 2.5 5.9 -0.05 0 5.9 -0.05 2.5 5.9 4.65 0 5.9 4.65 2.5" texcoord="1.575 0 1.575 1.25 1.6 0 1.6 1.25 2.975 0 2.975 1.25 3 0 3 1.25 3.85 0 3.85 1.25 3.875 0 3.875 1.25 4.432 0 4.432 1.25 4.457 0 4.457 1.25 4.882 0 4.882 1.25 4.907 0 4.907 1.25 5.25 0 5.25 1.25 5.275 0 5.275 1.25 4.407 1.05 4.407 1.25 4.432 1.05 4.432 1.25 4.907 1.05 4.907 1.25 4.932 1.05 4.932 1.25 1.575 0 1.575 1.25 1.75 0 1.75 1.25 1.6 0 1.6 1.25 1.775 0 1.775 1.25 3.75 0 3.75 1.25 3.925 0 3.925 1.25 3.775 0 3.775 1.25 3.95 0 3.95 1.25 2.9 0 2.9 1.25 5.25 0 5.25 1.25 2.925 0 2.925 1.25 5.275 0 5.275 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room2/walls" vertex="7.95 0 0 7.95 0 2.5 7.95 0.05 0 7.95 0.05 2.5 10.85 0 0 10.85 0 2.5 10.85 0.05 0 10.85 0.05 2.5 7.95 4.55 0 7.95 4.55 2.5 7.95 4.6 0 7.95 4.6 2.5 8.622 4.55 0 8.622 4.55 2.5 8.622 4.6 0 8.622 4.6 2.5 9.522 4.55 0 9.522 4.55 2.5 9.522 4.6 0 9.522 4.6 2.5 10.85 4.55 0 10.85 4.55 2.5 10.85 4.6 0 10.85 4.6 2.5 8.572 4.55 2.1 8.572 4.55 2.5 8.572 4.6 2.1 8.572 4.6 2.5 9.572 4.55 2.1 9.572 4.55 2.5 9.572 4.6 2.1 9.572 4.6 2.5 8 -0.05 0 8 -0.05 2.5 8 4.65 0 8 4.65 2.5 8.05 -0.05 0 8.05 -0.05 2.5 8.05 4.65 0 8.05 4.65 2.5 10.75 -0.05 0 10.75 -0.05 2.5 10.75 4.65 0 10.75 4.65 2.5 10.8 -0.05 0 10.8 -0.05 2.5 10.8 4.65 0 10.8 4.65 2.5" texcoord="3.975 0 3.975 1.25 4 0 4 1.25 5.425 0 5.425 1.25 5.45 0 5.45 1.25 6.25 0 6.25 1.25 6.275 0 6.275 1.25 6.586 0 6.586 1.25 6.611 0 6.611 1.25 7.036 0 7.036 1.25 7.061 0 7.061 1.25 7.7 0 7.7 1.25 7.725 0 7.725 1.25 6.561 1.05 6.561 1.25 6.586 1.05 6.586 1.25 7.061 1.05 7.061 1.25 7.086 1.05 7.086 1.25 3.975 0 3.975 1.25 6.325 0 6.325 1.25 4 0 4 1.25 6.35 0 6.35 1.25 5.35 0 5.35 1.25 7.7 0 7.7 1.25 5.375 0 5.375 1.25 7.725 0 7.725 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="-0.05 5.9 0 -0.05 5.9 2.5 -0.05 5.95 0 -0.05 5.95 2.5 1.15 5.9 0 1.15 5.9 2.5 1.15 5.95 0 1.15 5.95 2.5 2.05 5.9 0 2.05 5.9 2.5 2.05 5.95 0 2.05 5.95 2.5 3.25 5.9 0 3.25 5.9 2.5 3.25 5.95 0 3.25 5.95 2.5 1.1 5.9 2.1 1.1 5.9 2.5 1.1 5.95 2.1 1.1 5.95 2.5 2.1 5.9 2.1 2.1 5.9 2.5 2.1 5.95 2.1 2.1 5.95 2.5 3.15 5.9 0 3.15 5.9 2.5 3.15 5.95 0 3.15 5.95 2.5 3.35 5.9 0 3.35 5.9 2.5 3.35 5.95 0 3.35 5.95 2.5 -0.05 9.9 0 -0.05 9.9 2.5 -0.05 9.95 0 -0.05 9.95 2.5 3.35 9.9 0 3.35 9.9 2.5 3.35 9.95 0 3.35 9.95 2.5 0 5.85 0 0 5.85 2.5 0 10 0 0 10 2.5 0.05 5.85 0 0.05 5.85 2.5 0.05 10 0 0.05 10 2.5 3.25 5.85 0 3.25 5.85 2.5 3.25 10 0 3.25 10 2.5 3.3 5.85 0 3.3 5.85 2.5 3.3 10 0 3.3 10 2.5" texcoord="2.925 0 2.925 1.25 2.95 0 2.95 1.25 3.525 0 3.525 1.25 3.55 0 3.55 1.25 3.975 0 3.975 1.25 4 0 4 1.25 4.575 0 4.575 1.25 4.6 0 4.6 1.25 3.5 1.05 3.5 1.25 3.525 1.05 3.525 1.25 4 1.05 4 1.25 4.025 1.05 4.025 1.25 4.525 0 4.525 1.25 4.55 0 4.55 1.25 4.625 0 4.625 1.25 4.65 0 4.65 1.25 4.925 0 4.925 1.25 4.95 0 4.95 1.25 6.625 0 6.625 1.25 6.65 0 6.65 1.25 2.925 0 2.925 1.25 5 0 5 1.25 2.95 0 2.95 1.25 5.025 0 5.025 1.25 4.55 0 4.55 1.25 6.625 0 6.625 1.25 4.575 0 4.575 1.25 6.65 0 6.65 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room4/walls" vertex="3.25 5.9 0 3.25 5.9 2.5 3.25 5.95 0 3.25 5.95 2.5 3.667 5.9 0 3.667 5.9 2.5 3.667 5.95 0 3.667 5.95 2.5 4.567 5.9 0 4.567 5.9 2.5 4.567 5.95 0 4.567 5.95 2.5 5.05 5.9 0 5.05 5.9 2.5 5.05 5.95 0 5.05 5.95 2.5 3.617 5.9 2.1 3.617 5.9 2.5 3.617 5.95 2.1 3.617 5.95 2.5 4.617 5.9 2.1 4.617 5.9 2.5 4.617 5.95 2.1 4.617 5.95 2.5 3.25 9.9 0 3.25 9.9 2.5 3.25 9.95 0 3.25 9.95 2.5 5.05 9.9 0 5.05 9.9 2.5 5.05 9.95 0 5.05 9.95 2.5 3.3 5.85 0 3.3 5.85 2.5 3.3 10 0 3.3 10 2.5 3.35 5.85 0 3.35 5.85 2.5 3.35 10 0 3.35 10 2.5 4.95 5.85 0 4.95 5.85 2.5 4.95 10 0 4.95 10 2.5 5 5.85 0 5 5.85 2.5 5 10 0 5 10 2.5" texcoord="15.25 0 15.25 4.1667 15.3333 0 15.3333 4.1667 15.945 0 15.945 4.1667 16.0283 0 16.0283 4.1667 17.445 0 17.445 4.1667 17.5283 0 17.5283 4.1667 18.25 0 18.25 4.1667 18.3333 0 18.3333 4.1667 15.8617 3.5 15.8617 4.1667 15.945 3.5 15.945 4.1667 17.5283 3.5 17.5283 4.1667 17.6117 3.5 17.6117 4.1667 21.9167 0 21.9167 4.1667 22 0 22 4.1667 24.9167 0 24.9167 4.1667 25 0 25 4.1667 15.25 0 15.25 4.1667 22.1667 0 22.1667 4.1667 15.3333 0 15.3333 4.1667 22.25 0 22.25 4.1667 18 0 18 4.1667 24.9167 0 24.9167 4.1667 18.0833 0 18.0833 4.1667 25 0 25 4.1667" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room5/walls" vertex="4.95 5.9 0 4.95 5.9 2.5 4.95 5.95 0 4.95 5.95 2.5 5.977 5.9 0 5.977 5.9 2.5 5.977 5.95 0 5.977 5.95 2.5 6.877 5.9 0 6.877 5.9 2.5 6.877 5.95 0 6.877 5.95 2.5 8.55 5.9 0 8.55 5.9 2.5 8.55 5.95 0 8.55 5.95 2.5 5.927 5.9 2.1 5.927 5.9 2.5 5.927 5.95 2.1 5.927 5.95 2.5 6.927 5.9 2.1 6.927 5.9 2.5 6.927 5.95 2.1 6.927 5.95 2.5 4.95 9.9 0 4.95 9.9 2.5 4.95 9.95 0 4.95 9.95 2.5 8.55 9.9 0 8.55 9.9 2.5 8.55 9.95 0 8.55 9.95 2.5 5 5.85 0 5 5.85 2.5 5 10 0 5 10 2.5 5.05 5.85 0 5.05 5.85 2.5 5.05 10 0 5.05 10 2.5 8.45 5.85 0 8.45 5.85 2.5 8.45 10 0 8.45 10 2.5 8.5 5.85 0 8.5 5.85 2.5 8.5 10 0 8.5 10 2.5" texcoord="5.425 0 5.425 1.25 5.45 0 5.45 1.25 5.9385 0 5.9385 1.25 5.9635 0 5.9635 1.25 6.3885 0 6.3885 1.25 6.4135 0 6.4135 1.25 7.225 0 7.225 1.25 7.25 0 7.25 1.25 5.9135 1.05 5.9135 1.25 5.9385 1.05 5.9385 1.25 6.4135 1.05 6.4135 1.25 6.4385 1.05 6.4385 1.25 7.425 0 7.425 1.25 7.45 0 7.45 1.25 9.225 0 9.225 1.25 9.25 0 9.25 1.25 5.425 0 5.425 1.25 7.5 0 7.5 1.25 5.45 0 5.45 1.25 7.525 0 7.525 1.25 7.15 0 7.15 1.25 9.225 0 9.225 1.25 7.175 0 7.175 1.25 9.25 0 9.25 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room6/walls" vertex="8.45 5.9 0 8.45 5.9 2.5 8.45 5.95 0 8.45 5.95 2.5 9.946 5.9 0 9.946 5.9 2.5 9.946 5.95 0 9.946 5.95 2.5 10.846 5.9 0 10.846 5.9 2.5 10.846 5.95 0 10.846 5.95 2.5 11.35 5.9 0 11.35 5.9 2.5 11.35 5.95 0 11.35 5.95 2.5 9.896 5.9 2.1 9.896 5.9 2.5 9.896 5.95 2.1 9.896 5.95 2.5 10.896 5.9 2.1 10.896 5.9 2.5 10.896 5.95 2.1 10.896 5.95 2.5 8.45 9.9 0 8.45 9.9 2.5 8.45 9.95 0 8.45 9.95 2.5 11.35 9.9 0 11.35 9.9 2.5 11.35 9.95 0 11.35 9.95 2.5 8.5 5.85 0 8.5 5.85 2.5 8.5 10 0 8.5 10 2.5 8.55 5.85 0 8.55 5.85 2.5 8.55 10 0 8.55 10 2.5 11.25 5.85 0 11.25 5.85 2.5 11.25 10 0 11.25 10 2.5 11.3 5.85 0 11.3 5.85 2.5 11.3 10 0 11.3 10 2.5" texcoord="7.175 0 7.175 1.25 7.2 0 7.2 1.25 7.923 0 7.923 1.25 7.948 0 7.948 1.25 8.373 0 8.373 1.25 8.398 0 8.398 1.25 8.625 0 8.625 1.25 8.65 0 8.65 1.25 7.898 1.05 7.898 1.25 7.923 1.05 7.923 1.25 8.398 1.05 8.398 1.25 8.423 1.05 8.423 1.25 9.175 0 9.175 1.25 9.2 0 9.2 1.25 10.625 0 10.625 1.25 10.65 0 10.65 1.25 7.175 0 7.175 1.25 9.25 0 9.25 1.25 7.2 0 7.2 1.25 9.275 0 9.275 1.25 8.55 0 8.55 1.25 10.625 0 10.625 1.25 8.575 0 8.575 1.25 10.65 0 10.65 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room7/walls" vertex="3.15 4.6 0 3.15 4.6 2.5 3.15 4.65 0 3.15 4.65 2.5 4.314 4.6 0 4.314 4.6 2.5 4.314 4.65 0 4.314 4.65 2.5 5.214 4.6 0 5.214 4.6 2.5 5.214 4.65 0 5.214 4.65 2.5 5.95 4.6 0 5.95 4.6 2.5 5.95 4.65 0 5.95 4.65 2.5 4.264 4.6 2.1 4.264 4.6 2.5 4.264 4.65 2.1 4.264 4.65 2.5 5.264 4.6 2.1 5.264 4.6 2.5 5.264 4.65 2.1 5.264 4.65 2.5 5.85 4.6 0 5.85 4.6 2.5 5.85 4.65 0 5.85 4.65 2.5 8.05 4.6 0 8.05 4.6 2.5 8.05 4.65 0 8.05 4.65 2.5 7.95 4.6 0 7.95 4.6 2.5 7.95 4.65 0 7.95 4.65 2.5 8.622 4.6 0 8.622 4.6 2.5 8.622 4.65 0 8.622 4.65 2.5 9.522 4.6 0 9.522 4.6 2.5 9.522 4.65 0 9.522 4.65 2.5 10.85 4.6 0 10.85 4.6 2.5 10.85 4.65 0 10.85 4.65 2.5 8.572 4.6 2.1 8.572 4.6 2.5 8.572 4.65 2.1 8.572 4.65 2.5 9.572 4.6 2.1 9.572 4.6 2.5 9.572 4.65 2.1 9.572 4.65 2.5 10.75 4.6 0 10.75 4.6 2.5 10.75 4.65 0 10.75 4.65 2.5 11.35 4.6 0 11.35 4.6 2.5 11.35 4.65 0 11.35 4.65 2.5 3.15 5.85 0 3.15 5.85 2.5 3.15 5.9 0 3.15 5.9 2.5 3.35 5.85 0 3.35 5.85 2.5 3.35 5.9 0 3.35 5.9 2.5 3.25 5.85 0 3.25 5.85 2.5 3.25 5.9 0 3.25 5.9 2.5 3.667 5.85 0 3.667 5.85 2.5 3.667 5.9 0 3.667 5.9 2.5 4.567 5.85 0 4.567 5.85 2.5 4.567 5.9 0 4.567 5.9 2.5 5.05 5.85 0 5.05 5.85 2.5 5.05 5.9 0 5.05 5.9 2.5 3.617 5.85 2.1 3.617 5.85 2.5 3.617 5.9 2.1 3.617 5.9 2.5 4.617 5.85 2.1 4.617 5.85 2.5 4.617 5.9 2.1 4.617 5.9 2.5 4.95 5.85 0 4.95 5.85 2.5 4.95 5.9 0 4.95 5.9 2.5 5.977 5.85 0 5.977 5.85 2.5 5.977 5.9 0 5.977 5.9 2.5 6.877 5.85 0 6.877 5.85 2.5 6.877 5.9 0 6.877 5.9 2.5 8.55 5.85 0 8.55 5.85 2.5 8.55 5.9 0 8.55 5.9 2.5 5.927 5.85 2.1 5.927 5.85 2.5 5.927 5.9 2.1 5.927 5.9 2.5 6.927 5.85 2.1 6.927 5.85 2.5 6.927 5.9 2.1 6.927 5.9 2.5 8.45 5.85 0 8.45 5.85 2.5 8.45 5.9 0 8.45 5.9 2.5 9.946 5.85 0 9.946 5.85 2.5 9.946 5.9 0 9.946 5.9 2.5 10.846 5.85 0 10.846 5.85 2.5 10.846 5.9 0 10.846 5.9 2.5 11.35 5.85 0 11.35 5.85 2.5 11.35 5.9 0 11.35 5.9 2.5 9.896 5.85 2.1 9.896 5.85 2.5 9.896 5.9 2.1 9.896 5.9 2.5 10.896 5.85 2.1 10.896 5.85 2.5 10.896 5.9 2.1 10.896 5.9 2.5 3.2 4.55 0 3.2 4.55 2.5 3.2 4.7 0 3.2 4.7 2.5 3.25 4.55 0 3.25 4.55 2.5 3.25 4.7 0 3.25 4.7 2.5 3.2 5.8 0 3.2 5.8 2.5 3.2 5.95 0 3.2 5.95 2.5 3.25 5.8 0 3.25 5.8 2.5 3.25 5.95 0 3.25 5.95 2.5 11.25 4.55 0 11.25 4.55 2.5 11.25 5.95 0 11.25 5.95 2.5 11.3 4.55 0 11.3 4.55 2.5 11.3 5.95 0 11.3 5.95 2.5" texcoord="3.875 0 3.875 1.25 3.9 0 3.9 1.25 4.457 0 4.457 1.25 4.482 0 4.482 1.25 4.907 0 4.907 1.25 4.932 0 4.932 1.25 5.275 0 5.275 1.25 5.3 0 5.3 1.25 4.432 1.05 4.432 1.25 4.457 1.05 4.457 1.25 4.932 1.05 4.932 1.25 4.957 1.05 4.957 1.25 5.225 0 5.225 1.25 5.25 0 5.25 1.25 6.325 0 6.325 1.25 6.35 0 6.35 1.25 6.275 0 6.275 1.25 6.3 0 6.3 1.25 6.611 0 6.611 1.25 6.636 0 6.636 1.25 7.061 0 7.061 1.25 7.086 0 7.086 1.25 7.725 0 7.725 1.25 7.75 0 7.75 1.25 6.586 1.05 6.586 1.25 6.611 1.05 6.611 1.25 7.086 1.05 7.086 1.25 7.111 1.05 7.111 1.25 7.675 0 7.675 1.25 7.7 0 7.7 1.25 7.975 0 7.975 1.25 8 0 8 1.25 4.5 0 4.5 1.25 4.525 0 4.525 1.25 4.6 0 4.6 1.25 4.625 0 4.625 1.25 4.55 0 4.55 1.25 4.575 0 4.575 1.25 4.7585 0 4.7585 1.25 4.7835 0 4.7835 1.25 5.2085 0 5.2085 1.25 5.2335 0 5.2335 1.25 5.45 0 5.45 1.25 5.475 0 5.475 1.25 4.7335 1.05 4.7335 1.25 4.7585 1.05 4.7585 1.25 5.2335 1.05 5.2335 1.25 5.2585 1.05 5.2585 1.25 5.4 0 5.4 1.25 5.425 0 5.425 1.25 5.9135 0 5.9135 1.25 5.9385 0 5.9385 1.25 6.3635 0 6.3635 1.25 6.3885 0 6.3885 1.25 7.2 0 7.2 1.25 7.225 0 7.225 1.25 5.8885 1.05 5.8885 1.25 5.9135 1.05 5.9135 1.25 6.3885 1.05 6.3885 1.25 6.4135 1.05 6.4135 1.25 7.15 0 7.15 1.25 7.175 0 7.175 1.25 7.898 0 7.898 1.25 7.923 0 7.923 1.25 8.348 0 8.348 1.25 8.373 0 8.373 1.25 8.6 0 8.6 1.25 8.625 0 8.625 1.25 7.873 1.05 7.873 1.25 7.898 1.05 7.898 1.25 8.373 1.05 8.373 1.25 8.398 1.05 8.398 1.25 3.875 0 3.875 1.25 3.95 0 3.95 1.25 3.9 0 3.9 1.25 3.975 0 3.975 1.25 4.5 0 4.5 1.25 4.575 0 4.575 1.25 4.525 0 4.525 1.25 4.6 0 4.6 1.25 7.9 0 7.9 1.25 8.6 0 8.6 1.25 7.925 0 7.925 1.25 8.625 0 8.625 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102 105 107 104 108 105 104 104 107 106 106 108 104 105 111 107 109 105 108 109 111 105 107 111 106 110 108 106 106 111 110 110 109 108 111 109 110 113 115 112 116 113 112 112 115 114 114 116 112 113 119 115 117 113 116 117 119 113 115 119 114 118 116 114 114 119 118 118 117 116 119 117 118 121 123 120 124 121 120 120 123 122 122 124 120 121 127 123 125 121 124 125 127 121 123 127 122 126 124 122 122 127 126 126 125 124 127 125 126 129 131 128 132 129 128 128 131 130 130 132 128 129 135 131 133 129 132 133 135 129 131 135 130 134 132 130 130 135 134 134 133 132 135 133 134 137 139 136 140 137 136 136 139 138 138 140 136 137 143 139 141 137 140 141 143 137 139 143 138 142 140 138 138 143 142 142 141 140 143 141 142 145 147 144 148 145 144 144 147 146 146 148 144 145 151 147 149 145 148 149 151 145 147 151 146 150 148 146 146 151 150 150 149 148 151 149 150 153 155 152 156 153 152 152 155 154 154 156 152 153 159 155 157 153 156 157 159 153 155 159 154 158 156 154 154 159 158 158 157 156 159 157 158 161 163 160 164 161 160 160 163 162 162 164 160 161 167 163 165 161 164 165 167 161 163 167 162 166 164 162 162 167 166 166 165 164 167 165 166"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 3.25 -0.05 0 3.25 -0.05 2.5 3.25 0 0 3.25 0 2.5 3.15 -0.05 0 3.15 -0.05 2.5 3.15 0 0 3.15 0 2.5 5.95 -0.05 0 5.95 -0.05 2.5 5.95 0 0 5.95 0 2.5 7.95 -0.05 0 7.95 -0.05 2.5 7.95 0 0 7.95 0 2.5 10.85 -0.05 0 10.85 -0.05 2.5 10.85 0 0 10.85 0 2.5 5.85 4.55 0 5.85 4.55 2.5 5.85 4.6 0 5.85 4.6 2.5 8.05 4.55 0 8.05 4.55 2.5 8.05 4.6 0 8.05 4.6 2.5 10.75 4.55 0 10.75 4.55 2.5 10.75 4.6 0 10.75 4.6 2.5 11.35 4.55 0 11.35 4.55 2.5 11.35 4.6 0 11.35 4.6 2.5 -0.05 9.95 0 -0.05 9.95 2.5 -0.05 10 0 -0.05 10 2.5 3.35 9.95 0 3.35 9.95 2.5 3.35 10 0 3.35 10 2.5 3.25 9.95 0 3.25 9.95 2.5 3.25 10 0 3.25 10 2.5 5.05 9.95 0 5.05 9.95 2.5 5.05 10 0 5.05 10 2.5 4.95 9.95 0 4.95 9.95 2.5 4.95 10 0 4.95 10 2.5 8.55 9.95 0 8.55 9.95 2.5 8.55 10 0 8.55 10 2.5 8.45 9.95 0 8.45 9.95 2.5 8.45 10 0 8.45 10 2.5 11.35 9.95 0 11.35 9.95 2.5 11.35 10 0 11.35 10 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 5.95 0 -0.05 5.95 2.5 0 -0.05 0 0 -0.05 2.5 0 5.95 0 0 5.95 2.5 -0.05 5.85 0 -0.05 5.85 2.5 -0.05 10 0 -0.05 10 2.5 0 5.85 0 0 5.85 2.5 0 10 0 0 10 2.5 5.9 -0.05 0 5.9 -0.05 2.5 5.9 4.65 0 5.9 4.65 2.5 5.95 -0.05 0 5.95 -0.05 2.5 5.95 4.65 0 5.95 4.65 2.5 7.95 -0.05 0 7.95 -0.05 2.5 7.95 4.65 0 7.95 4.65 2.5 8 -0.05 0 8 -0.05 2.5 8 4.65 0 8 4.65 2.5 10.8 -0.05 0 10.8 -0.05 2.5 10.8 4.65 0 10.8 4.65 2.5 10.85 -0.05 0 10.85 -0.05 2.5 10.85 4.65 0 10.85 4.65 2.5 11.3 4.55 0 11.3 4.55 2.5 11.3 5.95 0 11.3 5.95 2.5 11.35 4.55 0 11.35 4.55 2.5 11.35 5.95 0 11.35 5.95 2.5 11.3 5.85 0 11.3 5.85 2.5 11.3 10 0 11.3 10 2.5 11.35 5.85 0 11.35 5.85 2.5 11.35 10 0 11.35 10 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102 105 107 104 108 105 104 104 107 106 106 108 104 105 111 107 109 105 108 109 111 105 107 111 106 110 108 106 106 111 110 110 109 108 111 109 110 113 115 112 116 113 112 112 115 114 114 116 112 113 119 115 117 113 116 117 119 113 115 119 114 118 116 114 114 119 118 118 117 116 119 117 118 121 123 120 124 121 120 120 123 122 122 124 120 121 127 123 125 121 124 125 127 121 123 127 122 126 124 122 122 127 126 126 125 124 127 125 126"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="clutter/coffee_table/0/visual0" content_type="model/obj" file="meshes/coffee_table_0_visual0.obj"/>
    <mesh name="clutter/coffee_table/0/visual1" content_type="model/obj" file="meshes/coffee_table_0_visual1.obj"/>
    <mesh name="clutter/rug/0/visual0" content_type="model/obj" file="meshes/rug_0_visual0.obj"/>
    <mesh name="clutter/rug/0/visual1" content_type="model/obj" file="meshes/rug_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/couch/1/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/1/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/1/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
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
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/2/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/2/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/3/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/3/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="clutter/floor_lamp/0/visual0" content_type="model/obj" file="meshes/floor_lamp_0_visual0.obj"/>
    <mesh name="clutter/floor_lamp/0/visual1" content_type="model/obj" file="meshes/floor_lamp_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/side_table/1/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/1/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/wardrobe/0/visual0" content_type="model/obj" file="meshes/wardrobe_1_visual0.obj"/>
    <mesh name="clutter/wardrobe/0/visual1" content_type="model/obj" file="meshes/wardrobe_1_visual1.obj"/>
    <mesh name="clutter/wardrobe/0/visual2" content_type="model/obj" file="meshes/wardrobe_1_visual2.obj"/>
    <mesh name="clutter/bookshelf/0/visual0" content_type="model/obj" file="meshes/bookshelf_1_visual0.obj"/>
    <mesh name="clutter/bookshelf/0/visual1" content_type="model/obj" file="meshes/bookshelf_1_visual1.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/1/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/1/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/side_table/2/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/2/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/wardrobe/1/visual0" content_type="model/obj" file="meshes/wardrobe_0_visual0.obj"/>
    <mesh name="clutter/wardrobe/1/visual1" content_type="model/obj" file="meshes/wardrobe_0_visual1.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/bed/2/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/2/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/2/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="clutter/rug/1/visual0" content_type="model/obj" file="meshes/rug_0_visual0.obj"/>
    <mesh name="clutter/rug/1/visual1" content_type="model/obj" file="meshes/rug_0_visual1.obj"/>
    <mesh name="clutter/wardrobe/2/visual0" content_type="model/obj" file="meshes/wardrobe_0_visual0.obj"/>
    <mesh name="clutter/wardrobe/2/visual1" content_type="model/obj" file="meshes/wardrobe_0_visual1.obj"/>
    <mesh name="clutter/shelf/0/visual0" content_type="model/obj" file="meshes/shelf_0_visual0.obj"/>
    <mesh name="clutter/shelf/0/visual1" content_type="model/obj" file="meshes/shelf_0_visual1.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/0/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/potted_plant/3/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/3/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/book/1/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/1/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/0/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/0/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/book/2/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/2/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/2/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/clock/0/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/0/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/potted_plant/4/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/4/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/book/3/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/3/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/4/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/4/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/5/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/5/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/6/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/6/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/6/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/7/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/7/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/7/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="6.65 5.975 0.1" pos="5.65 4.975 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="5.7 5.025 0.025" pos="5.65 4.975 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.65 0.05 1.25" pos="1.6 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.4 0.05 1.25" pos="4.55 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="1.45 0.05 1.25" pos="9.4 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="0.582 0.05 1.25" pos="3.732 4.6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.368 0.05 1.25" pos="5.582 4.6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="1.1 0.05 1.25" pos="6.95 4.6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.336 0.05 1.25" pos="8.286 4.6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.664 0.05 1.25" pos="10.186 4.6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.3 0.05 1.25" pos="11.05 4.6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.6 0.05 1.25" pos="0.55 5.9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.6 0.05 1.25" pos="2.65 5.9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.1 0.05 1.25" pos="3.25 5.9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.2085 0.05 1.25" pos="3.4585 5.9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.2415 0.05 1.25" pos="4.8085 5.9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.5135 0.05 1.25" pos="5.4635 5.9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.8365 0.05 1.25" pos="7.7135 5.9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.748 0.05 1.25" pos="9.198 5.9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.252 0.05 1.25" pos="11.098 5.9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="1.7 0.05 1.25" pos="1.65 9.95 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.9 0.05 1.25" pos="4.15 9.95 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="1.8 0.05 1.25" pos="6.75 9.95 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="1.45 0.05 1.25" pos="9.9 9.95 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 3 1.25" pos="0 2.95 1.25" type="box" group="3"/>
    <geom name="struct/wall/col23" size="0.05 2.075 1.25" pos="0 7.925 1.25" type="box" group="3"/>
    <geom name="struct/wall/col24" size="0.05 0.175 1.25" pos="3.2 0.125 1.25" type="box" group="3"/>
    <geom name="struct/wall/col25" size="0.05 0.175 1.25" pos="3.2 4.475 1.25" type="box" group="3"/>
    <geom name="struct/wall/col26" size="0.05 0.075 1.25" pos="3.2 4.625 1.25" type="box" group="3"/>
    <geom name="struct/wall/col27" size="0.05 0.075 1.25" pos="3.2 5.875 1.25" type="box" group="3"/>
    <geom name="struct/wall/col28" size="0.05 2.075 1.25" pos="3.3 7.925 1.25" type="box" group="3"/>
    <geom name="struct/wall/col29" size="0.05 2.075 1.25" pos="5 7.925 1.25" type="box" group="3"/>
    <geom name="struct/wall/col30" size="0.05 2.35 1.25" pos="5.9 2.3 1.25" type="box" group="3"/>
    <geom name="struct/wall/col31" size="0.05 2.35 1.25" pos="8 2.3 1.25" type="box" group="3"/>
    <geom name="struct/wall/col32" size="0.05 2.075 1.25" pos="8.5 7.925 1.25" type="box" group="3"/>
    <geom name="struct/wall/col33" size="0.05 2.35 1.25" pos="10.8 2.3 1.25" type="box" group="3"/>
    <geom name="struct/wall/col34" size="0.05 0.7 1.25" pos="11.3 5.25 1.25" type="box" group="3"/>
    <geom name="struct/wall/col35" size="0.05 2.075 1.25" pos="11.3 7.925 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="1.6 2.95 0.005" pos="1.6 2.95 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-6.88338e-15 -1.5099e-14 -6.66134e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.956 0.97 0.951 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.35 2.3 0.005" pos="4.55 2.3 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-2.75335e-14 -1.24345e-14 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.85 0.901 0.833 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.4 2.3 0.005" pos="9.4 2.3 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-5.50671e-14 -1.28786e-14 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.699 0.759 0.857 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="1.65 2.025 0.005" pos="1.65 7.925 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-8.21565e-15 -3.90799e-14 -6.21725e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.832 0.888 0.905 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="0.85 2.025 0.005" pos="4.15 7.925 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room4/floor"/>
    <geom name="struct/room4/walls" pos="-1.06581e-14 -2.13163e-14 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.968 0.943 0.944 1" material="struct/room4/walls" mesh="struct/room4/walls"/>
    <geom name="struct/room5/floor" size="1.75 2.025 0.005" pos="6.75 7.925 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room5/floor"/>
    <geom name="struct/room5/walls" pos="-2.66454e-14 -3.19744e-14 -5.10703e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.73 0.805 0.748 1" material="struct/room5/walls" mesh="struct/room5/walls"/>
    <geom name="struct/room6/floor" size="1.4 2.025 0.005" pos="9.9 7.925 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room6/floor"/>
    <geom name="struct/room6/walls" pos="-6.57252e-14 -5.32907e-14 -8.88178e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.911 0.865 0.781 1" material="struct/room6/walls" mesh="struct/room6/walls"/>
    <geom name="struct/room7/floor" size="4.05 0.65 0.005" pos="7.25 5.25 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room7/floor"/>
    <geom name="struct/room7/walls" pos="-4.61853e-14 -3.01981e-14 -7.54952e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.918 0.905 0.816 1" material="struct/room7/walls" mesh="struct/room7/walls"/>
    <geom name="struct/exterior/walls" pos="-3.90799e-14 -3.64153e-14 -9.54792e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="5.65 4.975 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.367 0.382 0.398" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="5.65 4.975 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.367 0.382 0.398" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="0.4975 2.4775 0">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="3.05311e-16 0 -2.16493e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.534 0.228 0.196 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="-1.94289e-16 0 -3.21965e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.434 0.451 0.471 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="4.26205e-18 0 -4.02456e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.291 0.292 0.306 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.4275 0.7364 0.265" pos="0 0 0.265" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.09 0.5764 0.1447" pos="-0.3375 0 0.6747" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.4275 0.08 0.055" pos="0 -0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.4275 0.08 0.055" pos="0 0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.7333 2.4775 0">
      <body name="clutter/coffee_table/0/root">
        <geom name="clutter/coffee_table/0/visual0" pos="0 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.55 0.379 0.225 1" mesh="clutter/coffee_table/0/visual0"/>
        <geom name="clutter/coffee_table/0/visual1" pos="0 0 -1.02696e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.081 0.081 0.09 1" mesh="clutter/coffee_table/0/visual1"/>
        <geom name="clutter/coffee_table/0/col0" size="0.3083 0.5578 0.015" pos="0 0 0.4006" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col1" size="0.2683 0.5178 0.01" pos="0 0 0.11" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col2" size="0.0225 0.0225 0.1928" pos="-0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col3" size="0.0225 0.0225 0.1928" pos="-0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col4" size="0.0225 0.0225 0.1928" pos="0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col5" size="0.0225 0.0225 0.1928" pos="0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.5118 2.8822 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/rug/0/root">
        <geom name="clutter/rug/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.348 0.354 0.374 1" mesh="clutter/rug/0/visual0"/>
        <geom name="clutter/rug/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.582 0.249 0.207 1" mesh="clutter/rug/0/visual1"/>
      </body>
    </frame>
    <frame pos="0.27 4.8769 0">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.695 0.544 0.294 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.214 0.215 0.235 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.072 0.082 0.101 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.1068 0.527 0" quat="0.707107 0 0 0.707107">
      <body name="obj/couch/1/root">
        <geom name="obj/couch/1/visual0" pos="4.02456e-16 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.299 0.422 0.325 1" mesh="obj/couch/1/visual0"/>
        <geom name="obj/couch/1/visual1" pos="1.51788e-17 0 -2.88658e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.348 0.488 0.365 1" mesh="obj/couch/1/visual1"/>
        <geom name="obj/couch/1/visual2" pos="0 0 -2.63678e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.584 0.393 0.232 1" mesh="obj/couch/1/visual2"/>
        <geom name="obj/couch/1/col0" size="0.457 1.0234 0.26" pos="0 0 0.26" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col1" size="0.175 0.8434 0.158" pos="-0.282 0 0.678" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col2" size="0.457 0.09 0.055" pos="0 -0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col3" size="0.457 0.09 0.055" pos="0 0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.4985 0.668 0" quat="0 0 0 1">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.847 0.86 0.845 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.533 0.541 0.561 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.52 1.6395 0" quat="0 0 0 1">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.305 0.336 0.367 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.191 0.193 0.203 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.083 0.082 0.092 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.509 2.5343 0" quat="0 0 0 1">
      <body name="obj/oven/0/root">
        <geom name="obj/oven/0/visual0" pos="-3.98986e-17 8.47033e-21 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.117 0.118 0.125 1" mesh="obj/oven/0/visual0"/>
        <geom name="obj/oven/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.533 0.55 0.571 1" mesh="obj/oven/0/visual1"/>
        <geom name="obj/oven/0/col0" size="0.31 0.2962 0.4583" pos="-0.011 0 0.4583" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.52 3.2386 0" quat="0 0 0 1">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.296 0.327 0.358 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.206 0.205 0.215 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.858 0.868 0.896 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.4053 1.6434 0" quat="0.707107 0 0 0.707107">
      <body name="obj/dining_table/0/root">
        <geom name="obj/dining_table/0/visual0" pos="0 0 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.524 0.347 0.209 1" mesh="obj/dining_table/0/visual0"/>
        <geom name="obj/dining_table/0/col0" size="0.4399 0.6821 0.0575" pos="0 0 0.6732" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col1" size="0.03 0.03 0.3078" pos="-0.3699 -0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col2" size="0.03 0.03 0.3078" pos="-0.3699 0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col3" size="0.03 0.03 0.3078" pos="0.3699 -0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col4" size="0.03 0.03 0.3078" pos="0.3699 0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.7463 0.9517 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.427 0.268 0.163 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.302 0.426 0.318 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.0643 2.3351 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.433 0.27 0.168 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.634 0.557 0.46 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.0642 0.9517 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/2/root">
        <geom name="obj/chair/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.575 0.393 0.232 1" mesh="obj/chair/2/visual0"/>
        <geom name="obj/chair/2/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.587 0.476 0.242 1" mesh="obj/chair/2/visual1"/>
        <geom name="obj/chair/2/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.7464 2.3351 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/chair/3/root">
        <geom name="obj/chair/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.545 0.373 0.22 1" mesh="obj/chair/3/visual0"/>
        <geom name="obj/chair/3/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.619 0.536 0.449 1" mesh="obj/chair/3/visual1"/>
        <geom name="obj/chair/3/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.525 4.325 0">
      <body name="clutter/floor_lamp/0/root">
        <geom name="clutter/floor_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.085 0.084 0.094 1" mesh="clutter/floor_lamp/0/visual0"/>
        <geom name="clutter/floor_lamp/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.892 0.789 1" mesh="clutter/floor_lamp/0/visual1"/>
        <geom name="clutter/floor_lamp/0/col0" size="0.14 0.015" pos="0 0 0.015" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/floor_lamp/0/col1" size="0.015 0.6224" pos="0 0 0.6524" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.0999 8.8997 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.72 0.566 0.404 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.931 0.898 0.886 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.573 0.472 0.241 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.3518 9.6862 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.637 0.466 0.299 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.734 0.57 0.315 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.848 9.6862 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/1/root">
        <geom name="clutter/side_table/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.785 0.67 0.519 1" mesh="clutter/side_table/1/visual0"/>
        <geom name="clutter/side_table/1/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.855 0.857 0.884 1" mesh="clutter/side_table/1/visual1"/>
        <geom name="clutter/side_table/1/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.3669 8.9606 0">
      <body name="clutter/wardrobe/0/root">
        <geom name="clutter/wardrobe/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.762 0.6 0.424 1" mesh="clutter/wardrobe/0/visual0"/>
        <geom name="clutter/wardrobe/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.923 0.934 0.921 1" mesh="clutter/wardrobe/0/visual1"/>
        <geom name="clutter/wardrobe/0/visual2" pos="-7.77156e-16 -4.16334e-17 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.687 0.535 0.298 1" mesh="clutter/wardrobe/0/visual2"/>
        <geom name="clutter/wardrobe/0/col0" size="0.2894 0.8257 1.0787" pos="-0.0075 0 1.0787" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.062 6.9049 0" quat="0 0 0 1">
      <body name="clutter/bookshelf/0/root">
        <geom name="clutter/bookshelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.339 0.23 0.144 1" mesh="clutter/bookshelf/0/visual0"/>
        <geom name="clutter/bookshelf/0/visual1" pos="2.60209e-18 0 -4.44089e-16" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.079 0.078 0.088 1" mesh="clutter/bookshelf/0/visual1"/>
        <geom name="clutter/bookshelf/0/col0" size="0.168 0.0125 0.9269" pos="0 -0.4791 0.9269" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col1" size="0.168 0.0125 0.9269" pos="0 0.4791 0.9269" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col2" size="0.168 0.4866 0.0125" pos="0 0 0.1075" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col3" size="0.168 0.4866 0.0125" pos="0 0 0.5347" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col4" size="0.168 0.4866 0.0125" pos="0 0 0.9619" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col5" size="0.168 0.4866 0.0125" pos="0 0 1.3891" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col6" size="0.168 0.4866 0.0125" pos="0 0 1.8413" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2538 6.1538 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.623 0.26 0.202 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.301 0.507 0.221 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.6738 8.6342 0">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.915 0.887 0.868 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.885 0.86 0.796 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.081 0.082 0.092 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.62 7.1832 0" quat="0 0 0 1">
      <body name="obj/sink/1/root">
        <geom name="obj/sink/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.209 0.286 0.416 1" mesh="obj/sink/1/visual0"/>
        <geom name="obj/sink/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.577 0.567 0.552 1" mesh="obj/sink/1/visual1"/>
        <geom name="obj/sink/1/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.677 0.53 0.291 1" mesh="obj/sink/1/visual2"/>
        <geom name="obj/sink/1/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/1/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.0625 8.868 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.785 0.627 0.445 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.856 0.829 0.803 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.568 0.249 0.205 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.9946 9.6862 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/2/root">
        <geom name="clutter/side_table/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.341 0.227 0.144 1" mesh="clutter/side_table/2/visual0"/>
        <geom name="clutter/side_table/2/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.687 0.529 0.293 1" mesh="clutter/side_table/2/visual1"/>
        <geom name="clutter/side_table/2/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.1313 6.8123 0" quat="0 0 0 1">
      <body name="clutter/wardrobe/1/root">
        <geom name="clutter/wardrobe/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.654 0.476 0.3 1" mesh="clutter/wardrobe/1/visual0"/>
        <geom name="clutter/wardrobe/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.734 0.739 0.752 1" mesh="clutter/wardrobe/1/visual1"/>
        <geom name="clutter/wardrobe/1/col0" size="0.2912 0.5148 1.0424" pos="-0.0075 0 1.0424" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.2538 6.1538 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.308 0.464 0.391 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.288 0.484 0.215 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.5503 9.4086 0">
      <body name="obj/bed/2/root">
        <geom name="obj/bed/2/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.349 0.232 0.15 1" mesh="obj/bed/2/visual0"/>
        <geom name="obj/bed/2/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.982 0.976 0.935 1" mesh="obj/bed/2/visual1"/>
        <geom name="obj/bed/2/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.47 0.492 0.519 1" mesh="obj/bed/2/visual2"/>
        <geom name="obj/bed/2/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/2/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.371 8.3396 0">
      <body name="clutter/rug/1/root">
        <geom name="clutter/rug/1/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.584 0.252 0.213 1" mesh="clutter/rug/1/visual0"/>
        <geom name="clutter/rug/1/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.319 0.44 0.34 1" mesh="clutter/rug/1/visual1"/>
      </body>
    </frame>
    <frame pos="10.9313 7.7194 0" quat="0 0 0 1">
      <body name="clutter/wardrobe/2/root">
        <geom name="clutter/wardrobe/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.543 0.364 0.218 1" mesh="clutter/wardrobe/2/visual0"/>
        <geom name="clutter/wardrobe/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.665 0.537 0.291 1" mesh="clutter/wardrobe/2/visual1"/>
        <geom name="clutter/wardrobe/2/col0" size="0.2912 0.5148 1.0424" pos="-0.0075 0 1.0424" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.2802 4.8238 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/shelf/0/root">
        <geom name="clutter/shelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.99 0.954 0.889 1" mesh="clutter/shelf/0/visual0"/>
        <geom name="clutter/shelf/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.54 0.365 0.219 1" mesh="clutter/shelf/0/visual1"/>
        <geom name="clutter/shelf/0/col0" size="0.1538 0.0125 0.6658" pos="0 -0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col1" size="0.1538 0.0125 0.6658" pos="0 0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col2" size="0.1538 0.4876 0.05" pos="0 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col3" size="0.1538 0.4626 0.0125" pos="0 0 0.4897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col4" size="0.1538 0.4626 0.0125" pos="0 0 0.8918" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col5" size="0.1538 0.4626 0.0125" pos="0 0 1.319" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.8287 2.1046 0.4156" quat="0.66586 0 0 0.746076">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.176 0.172 0.191 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.174 0.366 0.161 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.5509 1.8667 0.8879" quat="0.0878828 0 0 -0.996131">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.148 0.199 0.317 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.754 0.603 0.434 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.998 0.98 0.943 1" mesh="obj/book/0/visual2"/>
        <geom name="obj/book/0/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.8818 1.6723 0.7307" quat="0.609037 0 0 0.793142">
      <body name="obj/potted_plant/3/root">
        <geom name="obj/potted_plant/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.673 0.366 0.227 1" mesh="obj/potted_plant/3/visual0"/>
        <geom name="obj/potted_plant/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.223 0.45 0.182 1" mesh="obj/potted_plant/3/visual1"/>
        <geom name="obj/potted_plant/3/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/3/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.2919 9.6749 0.1" quat="0.707105 0 0 0.707108">
      <body name="obj/book/1/root">
        <geom name="obj/book/1/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.605 0.102 0.101 1" mesh="obj/book/1/visual0"/>
        <geom name="obj/book/1/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.953 0.905 0.799 1" mesh="obj/book/1/visual1"/>
        <geom name="obj/book/1/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.3419 9.6704 0.5462" quat="0.975327 0 0 0.220766">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.706 0.393 0.248 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.223 0.449 0.18 1" mesh="obj/vase/0/visual1"/>
        <geom name="obj/vase/0/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.8834 9.6808 0.5462" quat="0.999894 0 0 -0.0145495">
      <body name="clutter/table_lamp/0/root">
        <geom name="clutter/table_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.7 0.379 0.237 1" mesh="clutter/table_lamp/0/visual0"/>
        <geom name="clutter/table_lamp/0/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.916 0.871 0.782 1" mesh="clutter/table_lamp/0/visual1"/>
        <geom name="clutter/table_lamp/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.747 0.754 0.767 1" mesh="clutter/table_lamp/0/visual2"/>
        <geom name="clutter/table_lamp/0/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/0/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.8555 9.7382 0.1" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/2/root">
        <geom name="obj/book/2/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.148 0.194 0.312 1" mesh="obj/book/2/visual0"/>
        <geom name="obj/book/2/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.754 0.592 0.435 1" mesh="obj/book/2/visual1"/>
        <geom name="obj/book/2/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.916 0.916 0.869 1" mesh="obj/book/2/visual2"/>
        <geom name="obj/book/2/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.056 7.1319 1.4016" quat="-3.67321e-06 0 0 -1">
      <body name="obj/clock/0/root">
        <geom name="obj/clock/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.691 0.543 1" mesh="obj/clock/0/visual0"/>
        <geom name="obj/clock/0/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.915 0.874 0.767 1" mesh="obj/clock/0/visual1"/>
        <geom name="obj/clock/0/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.082 0.083 0.093 1" mesh="obj/clock/0/visual2"/>
        <geom name="obj/clock/0/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.0436 6.588 0.12">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.17 0.173 0.192 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.25 0.138 0.069 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.0604 6.6437 1.8538" quat="0.839899 0 0 -0.542743">
      <body name="obj/potted_plant/4/root">
        <geom name="obj/potted_plant/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.611 0.251 0.205 1" mesh="obj/potted_plant/4/visual0"/>
        <geom name="obj/potted_plant/4/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.19 0.387 0.27 1" mesh="obj/potted_plant/4/visual1"/>
        <geom name="obj/potted_plant/4/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/4/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.0423 7.1087 1.8538" quat="0.99921 0 0 0.0397395">
      <body name="obj/book/3/root">
        <geom name="obj/book/3/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.698 0.562 0.418 1" mesh="obj/book/3/visual0"/>
        <geom name="obj/book/3/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.968 0.937 0.838 1" mesh="obj/book/3/visual1"/>
        <geom name="obj/book/3/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.0269 7.0914 0.5472" quat="-3.67321e-06 0 0 -1">
      <body name="obj/book/4/root">
        <geom name="obj/book/4/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.146 0.198 0.315 1" mesh="obj/book/4/visual0"/>
        <geom name="obj/book/4/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.958 0.965 0.915 1" mesh="obj/book/4/visual1"/>
        <geom name="obj/book/4/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.0408 6.6597 0.5472">
      <body name="obj/book/5/root">
        <geom name="obj/book/5/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.608 0.099 0.101 1" mesh="obj/book/5/visual0"/>
        <geom name="obj/book/5/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.916 0.869 0.769 1" mesh="obj/book/5/visual1"/>
        <geom name="obj/book/5/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.1394 4.802 0.9043" quat="0.707105 0 0 -0.707108">
      <body name="obj/book/6/root">
        <geom name="obj/book/6/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.667 0.541 0.397 1" mesh="obj/book/6/visual0"/>
        <geom name="obj/book/6/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.553 0.325 0.176 1" mesh="obj/book/6/visual1"/>
        <geom name="obj/book/6/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.992 0.949 0.864 1" mesh="obj/book/6/visual2"/>
        <geom name="obj/book/6/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.2213 4.8127 1.3315" quat="0.991221 0 0 -0.132212">
      <body name="obj/book/7/root">
        <geom name="obj/book/7/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.077 0.067 0.068 1" mesh="obj/book/7/visual0"/>
        <geom name="obj/book/7/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.142 0.19 0.306 1" mesh="obj/book/7/visual1"/>
        <geom name="obj/book/7/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.876 0.782 1" mesh="obj/book/7/visual2"/>
        <geom name="obj/book/7/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
