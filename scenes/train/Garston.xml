<mujoco model="Garston">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.316 0.316 0.316" diffuse="0.389 0.389 0.389" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="clutter/coffee_table/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="clutter/bookshelf/0/main"/>
    <default class="clutter/cabinet/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/dining_table/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="obj/chair/2/main"/>
    <default class="obj/chair/3/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="obj/potted_plant/3/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/counter/1/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="clutter/rug/0/main"/>
    <default class="obj/chair/4/main"/>
    <default class="obj/chair/5/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/book/1/main"/>
    <default class="obj/potted_plant/4/main"/>
    <default class="obj/book/2/main"/>
    <default class="obj/potted_plant/5/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/vase/1/main"/>
    <default class="obj/book/3/main"/>
    <default class="obj/book/4/main"/>
    <default class="obj/clock/0/main"/>
    <default class="obj/book/5/main"/>
    <default class="obj/vase/2/main"/>
    <default class="obj/potted_plant/6/main"/>
    <default class="obj/potted_plant/7/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="obj/potted_plant/8/main"/>
    <default class="obj/bottle/1/main"/>
    <default class="obj/clock/1/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="wood_1" file="wood_1.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="wood_0" file="wood_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_1" file="tiles_1.png"/>
    <texture type="2d" colorspace="linear" name="tiles_0" file="tiles_0.png"/>
    <material name="struct/room0/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.895 0.834 0.663 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.964 0.986 0.951 1"/>
    <material name="struct/room1/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.604 0.447 0.299 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.963 0.917 0.876 1"/>
    <material name="struct/room2/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.902 0.811 0.756 1"/>
    <material name="struct/room2/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.749 0.784 0.751 1"/>
    <material name="struct/room3/floor" texture="tiles_0" texrepeat="0.833333 0.833333" texuniform="true" specular="0.1" shininess="0.2" rgba="0.675 0.703 0.765 1"/>
    <material name="struct/room3/walls" texture="tiles_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.702 0.718 0.743 1"/>
    <material name="struct/room4/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.604 0.434 0.302 1"/>
    <material name="struct/room4/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.949 0.871 0.773 1"/>
    <material name="struct/room5/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.484 0.37 0.255 1"/>
    <material name="struct/room5/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.807 0.826 0.859 1"/>
    <mesh name="struct/room0/walls" vertex="-0.05 5.4 0 -0.05 5.4 2.5 -0.05 5.45 0 -0.05 5.45 2.5 3.55 5.4 0 3.55 5.4 2.5 3.55 5.45 0 3.55 5.45 2.5 3.45 5.4 0 3.45 5.4 2.5 3.45 5.45 0 3.45 5.45 2.5 3.6 5.4 0 3.6 5.4 2.5 3.6 5.45 0 3.6 5.45 2.5 4.7 5.4 0 4.7 5.4 2.5 4.7 5.45 0 4.7 5.45 2.5 4.85 5.4 0 4.85 5.4 2.5 4.85 5.45 0 4.85 5.45 2.5 4.75 5.4 0 4.75 5.4 2.5 4.75 5.45 0 4.75 5.45 2.5 7.118 5.4 0 7.118 5.4 2.5 7.118 5.45 0 7.118 5.45 2.5 8.018 5.4 0 8.018 5.4 2.5 8.018 5.45 0 8.018 5.45 2.5 9.55 5.4 0 9.55 5.4 2.5 9.55 5.45 0 9.55 5.45 2.5 7.068 5.4 2.1 7.068 5.4 2.5 7.068 5.45 2.1 7.068 5.45 2.5 8.068 5.4 2.1 8.068 5.4 2.5 8.068 5.45 2.1 8.068 5.45 2.5 -0.05 8.55 0 -0.05 8.55 2.5 -0.05 8.6 0 -0.05 8.6 2.5 9.55 8.55 0 9.55 8.55 2.5 9.55 8.6 0 9.55 8.6 2.5 0 5.35 0 0 5.35 2.5 0 8.65 0 0 8.65 2.5 0.05 5.35 0 0.05 5.35 2.5 0.05 8.65 0 0.05 8.65 2.5 9.45 5.35 0 9.45 5.35 2.5 9.45 8.65 0 9.45 8.65 2.5 9.5 5.35 0 9.5 5.35 2.5 9.5 8.65 0 9.5 8.65 2.5" texcoord="2.675 0 2.675 1.25 2.7 0 2.7 1.25 4.475 0 4.475 1.25 4.5 0 4.5 1.25 4.425 0 4.425 1.25 4.45 0 4.45 1.25 4.5 0 4.5 1.25 4.525 0 4.525 1.25 5.05 0 5.05 1.25 5.075 0 5.075 1.25 5.125 0 5.125 1.25 5.15 0 5.15 1.25 5.075 0 5.075 1.25 5.1 0 5.1 1.25 6.259 0 6.259 1.25 6.284 0 6.284 1.25 6.709 0 6.709 1.25 6.734 0 6.734 1.25 7.475 0 7.475 1.25 7.5 0 7.5 1.25 6.234 1.05 6.234 1.25 6.259 1.05 6.259 1.25 6.734 1.05 6.734 1.25 6.759 1.05 6.759 1.25 4.25 0 4.25 1.25 4.275 0 4.275 1.25 9.05 0 9.05 1.25 9.075 0 9.075 1.25 2.675 0 2.675 1.25 4.325 0 4.325 1.25 2.7 0 2.7 1.25 4.35 0 4.35 1.25 7.4 0 7.4 1.25 9.05 0 9.05 1.25 7.425 0 7.425 1.25 9.075 0 9.075 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="struct/room1/walls" vertex="4.75 2.6 0 4.75 2.6 2.5 4.75 2.65 0 4.75 2.65 2.5 5.1 2.6 0 5.1 2.6 2.5 5.1 2.65 0 5.1 2.65 2.5 9.2 2.6 0 9.2 2.6 2.5 9.2 2.65 0 9.2 2.65 2.5 9.55 2.6 0 9.55 2.6 2.5 9.55 2.65 0 9.55 2.65 2.5 4.75 5.35 0 4.75 5.35 2.5 4.75 5.4 0 4.75 5.4 2.5 7.118 5.35 0 7.118 5.35 2.5 7.118 5.4 0 7.118 5.4 2.5 8.018 5.35 0 8.018 5.35 2.5 8.018 5.4 0 8.018 5.4 2.5 9.55 5.35 0 9.55 5.35 2.5 9.55 5.4 0 9.55 5.4 2.5 7.068 5.35 2.1 7.068 5.35 2.5 7.068 5.4 2.1 7.068 5.4 2.5 8.068 5.35 2.1 8.068 5.35 2.5 8.068 5.4 2.1 8.068 5.4 2.5 4.8 2.55 0 4.8 2.55 2.5 4.8 3.866 0 4.8 3.866 2.5 4.85 2.55 0 4.85 2.55 2.5 4.85 3.866 0 4.85 3.866 2.5 4.8 4.766 0 4.8 4.766 2.5 4.8 5.45 0 4.8 5.45 2.5 4.85 4.766 0 4.85 4.766 2.5 4.85 5.45 0 4.85 5.45 2.5 4.8 3.816 2.1 4.8 3.816 2.5 4.8 4.816 2.1 4.8 4.816 2.5 4.85 3.816 2.1 4.85 3.816 2.5 4.85 4.816 2.1 4.85 4.816 2.5 9.45 2.55 0 9.45 2.55 2.5 9.45 5.45 0 9.45 5.45 2.5 9.5 2.55 0 9.5 2.55 2.5 9.5 5.45 0 9.5 5.45 2.5" texcoord="3.675 0 3.675 1.25 3.7 0 3.7 1.25 3.85 0 3.85 1.25 3.875 0 3.875 1.25 5.9 0 5.9 1.25 5.925 0 5.925 1.25 6.075 0 6.075 1.25 6.1 0 6.1 1.25 5.05 0 5.05 1.25 5.075 0 5.075 1.25 6.234 0 6.234 1.25 6.259 0 6.259 1.25 6.684 0 6.684 1.25 6.709 0 6.709 1.25 7.45 0 7.45 1.25 7.475 0 7.475 1.25 6.209 1.05 6.209 1.25 6.234 1.05 6.234 1.25 6.709 1.05 6.709 1.25 6.734 1.05 6.734 1.25 3.675 0 3.675 1.25 4.333 0 4.333 1.25 3.7 0 3.7 1.25 4.358 0 4.358 1.25 4.783 0 4.783 1.25 5.125 0 5.125 1.25 4.808 0 4.808 1.25 5.15 0 5.15 1.25 4.308 1.05 4.308 1.25 4.808 1.05 4.808 1.25 4.333 1.05 4.333 1.25 4.833 1.05 4.833 1.25 6 0 6 1.25 7.45 0 7.45 1.25 6.025 0 6.025 1.25 7.475 0 7.475 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="struct/room2/walls" vertex="4.75 0 0 4.75 0 2.5 4.75 0.05 0 4.75 0.05 2.5 9.55 0 0 9.55 0 2.5 9.55 0.05 0 9.55 0.05 2.5 4.75 2.55 0 4.75 2.55 2.5 4.75 2.6 0 4.75 2.6 2.5 5.1 2.55 0 5.1 2.55 2.5 5.1 2.6 0 5.1 2.6 2.5 9.2 2.55 0 9.2 2.55 2.5 9.2 2.6 0 9.2 2.6 2.5 9.55 2.55 0 9.55 2.55 2.5 9.55 2.6 0 9.55 2.6 2.5 4.8 -0.05 0 4.8 -0.05 2.5 4.8 0.668 0 4.8 0.668 2.5 4.85 -0.05 0 4.85 -0.05 2.5 4.85 0.668 0 4.85 0.668 2.5 4.8 1.568 0 4.8 1.568 2.5 4.8 2.65 0 4.8 2.65 2.5 4.85 1.568 0 4.85 1.568 2.5 4.85 2.65 0 4.85 2.65 2.5 4.8 0.618 2.1 4.8 0.618 2.5 4.8 1.618 2.1 4.8 1.618 2.5 4.85 0.618 2.1 4.85 0.618 2.5 4.85 1.618 2.1 4.85 1.618 2.5 9.45 -0.05 0 9.45 -0.05 2.5 9.45 2.65 0 9.45 2.65 2.5 9.5 -0.05 0 9.5 -0.05 2.5 9.5 2.65 0 9.5 2.65 2.5" texcoord="2.375 0 2.375 1.25 2.4 0 2.4 1.25 4.775 0 4.775 1.25 4.8 0 4.8 1.25 3.65 0 3.65 1.25 3.675 0 3.675 1.25 3.825 0 3.825 1.25 3.85 0 3.85 1.25 5.875 0 5.875 1.25 5.9 0 5.9 1.25 6.05 0 6.05 1.25 6.075 0 6.075 1.25 2.375 0 2.375 1.25 2.734 0 2.734 1.25 2.4 0 2.4 1.25 2.759 0 2.759 1.25 3.184 0 3.184 1.25 3.725 0 3.725 1.25 3.209 0 3.209 1.25 3.75 0 3.75 1.25 2.709 1.05 2.709 1.25 3.209 1.05 3.209 1.25 2.734 1.05 2.734 1.25 3.234 1.05 3.234 1.25 4.7 0 4.7 1.25 6.05 0 6.05 1.25 4.725 0 4.725 1.25 6.075 0 6.075 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room3/walls" vertex="-0.05 3.7 0 -0.05 3.7 2.5 -0.05 3.75 0 -0.05 3.75 2.5 3.55 3.7 0 3.55 3.7 2.5 3.55 3.75 0 3.55 3.75 2.5 -0.05 5.35 0 -0.05 5.35 2.5 -0.05 5.4 0 -0.05 5.4 2.5 3.55 5.35 0 3.55 5.35 2.5 3.55 5.4 0 3.55 5.4 2.5 0 3.65 0 0 3.65 2.5 0 5.45 0 0 5.45 2.5 0.05 3.65 0 0.05 3.65 2.5 0.05 5.45 0 0.05 5.45 2.5 3.45 3.65 0 3.45 3.65 2.5 3.45 4.129 0 3.45 4.129 2.5 3.5 3.65 0 3.5 3.65 2.5 3.5 4.129 0 3.5 4.129 2.5 3.45 5.029 0 3.45 5.029 2.5 3.45 5.45 0 3.45 5.45 2.5 3.5 5.029 0 3.5 5.029 2.5 3.5 5.45 0 3.5 5.45 2.5 3.45 4.079 2.1 3.45 4.079 2.5 3.45 5.079 2.1 3.45 5.079 2.5 3.5 4.079 2.1 3.5 4.079 2.5 3.5 5.079 2.1 3.5 5.079 2.5" texcoord="6.0833 0 6.0833 4.1667 6.1667 0 6.1667 4.1667 12.0833 0 12.0833 4.1667 12.1667 0 12.1667 4.1667 8.8333 0 8.8333 4.1667 8.9167 0 8.9167 4.1667 14.8333 0 14.8333 4.1667 14.9167 0 14.9167 4.1667 6.0833 0 6.0833 4.1667 9.0833 0 9.0833 4.1667 6.1667 0 6.1667 4.1667 9.1667 0 9.1667 4.1667 11.8333 0 11.8333 4.1667 12.6317 0 12.6317 4.1667 11.9167 0 11.9167 4.1667 12.715 0 12.715 4.1667 14.1317 0 14.1317 4.1667 14.8333 0 14.8333 4.1667 14.215 0 14.215 4.1667 14.9167 0 14.9167 4.1667 12.5483 3.5 12.5483 4.1667 14.215 3.5 14.215 4.1667 12.6317 3.5 12.6317 4.1667 14.2983 3.5 14.2983 4.1667" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room4/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 3.55 0 0 3.55 0 2.5 3.55 0.05 0 3.55 0.05 2.5 -0.05 3.65 0 -0.05 3.65 2.5 -0.05 3.7 0 -0.05 3.7 2.5 3.55 3.65 0 3.55 3.65 2.5 3.55 3.7 0 3.55 3.7 2.5 0 -0.05 0 0 -0.05 2.5 0 3.75 0 0 3.75 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 3.75 0 0.05 3.75 2.5 3.45 -0.05 0 3.45 -0.05 2.5 3.45 1.186 0 3.45 1.186 2.5 3.5 -0.05 0 3.5 -0.05 2.5 3.5 1.186 0 3.5 1.186 2.5 3.45 2.086 0 3.45 2.086 2.5 3.45 3.75 0 3.45 3.75 2.5 3.5 2.086 0 3.5 2.086 2.5 3.5 3.75 0 3.5 3.75 2.5 3.45 1.136 2.1 3.45 1.136 2.5 3.45 2.136 2.1 3.45 2.136 2.5 3.5 1.136 2.1 3.5 1.136 2.5 3.5 2.136 2.1 3.5 2.136 2.5" texcoord="-0.025 0 -0.025 1.25 0 0 0 1.25 1.775 0 1.775 1.25 1.8 0 1.8 1.25 1.8 0 1.8 1.25 1.825 0 1.825 1.25 3.6 0 3.6 1.25 3.625 0 3.625 1.25 -0.025 0 -0.025 1.25 1.875 0 1.875 1.25 0 0 0 1.25 1.9 0 1.9 1.25 1.7 0 1.7 1.25 2.318 0 2.318 1.25 1.725 0 1.725 1.25 2.343 0 2.343 1.25 2.768 0 2.768 1.25 3.6 0 3.6 1.25 2.793 0 2.793 1.25 3.625 0 3.625 1.25 2.293 1.05 2.293 1.25 2.793 1.05 2.793 1.25 2.318 1.05 2.318 1.25 2.818 1.05 2.818 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room5/walls" vertex="3.45 0 0 3.45 0 2.5 3.45 0.05 0 3.45 0.05 2.5 4.85 0 0 4.85 0 2.5 4.85 0.05 0 4.85 0.05 2.5 3.45 5.35 0 3.45 5.35 2.5 3.45 5.4 0 3.45 5.4 2.5 3.6 5.35 0 3.6 5.35 2.5 3.6 5.4 0 3.6 5.4 2.5 4.7 5.35 0 4.7 5.35 2.5 4.7 5.4 0 4.7 5.4 2.5 4.85 5.35 0 4.85 5.35 2.5 4.85 5.4 0 4.85 5.4 2.5 3.5 -0.05 0 3.5 -0.05 2.5 3.5 1.186 0 3.5 1.186 2.5 3.55 -0.05 0 3.55 -0.05 2.5 3.55 1.186 0 3.55 1.186 2.5 3.5 2.086 0 3.5 2.086 2.5 3.5 3.75 0 3.5 3.75 2.5 3.55 2.086 0 3.55 2.086 2.5 3.55 3.75 0 3.55 3.75 2.5 3.5 1.136 2.1 3.5 1.136 2.5 3.5 2.136 2.1 3.5 2.136 2.5 3.55 1.136 2.1 3.55 1.136 2.5 3.55 2.136 2.1 3.55 2.136 2.5 3.5 3.65 0 3.5 3.65 2.5 3.5 4.129 0 3.5 4.129 2.5 3.55 3.65 0 3.55 3.65 2.5 3.55 4.129 0 3.55 4.129 2.5 3.5 5.029 0 3.5 5.029 2.5 3.5 5.45 0 3.5 5.45 2.5 3.55 5.029 0 3.55 5.029 2.5 3.55 5.45 0 3.55 5.45 2.5 3.5 4.079 2.1 3.5 4.079 2.5 3.5 5.079 2.1 3.5 5.079 2.5 3.55 4.079 2.1 3.55 4.079 2.5 3.55 5.079 2.1 3.55 5.079 2.5 4.75 -0.05 0 4.75 -0.05 2.5 4.75 0.668 0 4.75 0.668 2.5 4.8 -0.05 0 4.8 -0.05 2.5 4.8 0.668 0 4.8 0.668 2.5 4.75 1.568 0 4.75 1.568 2.5 4.75 2.65 0 4.75 2.65 2.5 4.8 1.568 0 4.8 1.568 2.5 4.8 2.65 0 4.8 2.65 2.5 4.75 0.618 2.1 4.75 0.618 2.5 4.75 1.618 2.1 4.75 1.618 2.5 4.8 0.618 2.1 4.8 0.618 2.5 4.8 1.618 2.1 4.8 1.618 2.5 4.75 2.55 0 4.75 2.55 2.5 4.75 3.866 0 4.75 3.866 2.5 4.8 2.55 0 4.8 2.55 2.5 4.8 3.866 0 4.8 3.866 2.5 4.75 4.766 0 4.75 4.766 2.5 4.75 5.45 0 4.75 5.45 2.5 4.8 4.766 0 4.8 4.766 2.5 4.8 5.45 0 4.8 5.45 2.5 4.75 3.816 2.1 4.75 3.816 2.5 4.75 4.816 2.1 4.75 4.816 2.5 4.8 3.816 2.1 4.8 3.816 2.5 4.8 4.816 2.1 4.8 4.816 2.5" texcoord="1.725 0 1.725 1.25 1.75 0 1.75 1.25 2.425 0 2.425 1.25 2.45 0 2.45 1.25 4.4 0 4.4 1.25 4.425 0 4.425 1.25 4.475 0 4.475 1.25 4.5 0 4.5 1.25 5.025 0 5.025 1.25 5.05 0 5.05 1.25 5.1 0 5.1 1.25 5.125 0 5.125 1.25 1.725 0 1.725 1.25 2.343 0 2.343 1.25 1.75 0 1.75 1.25 2.368 0 2.368 1.25 2.793 0 2.793 1.25 3.625 0 3.625 1.25 2.818 0 2.818 1.25 3.65 0 3.65 1.25 2.318 1.05 2.318 1.25 2.818 1.05 2.818 1.25 2.343 1.05 2.343 1.25 2.843 1.05 2.843 1.25 3.575 0 3.575 1.25 3.8145 0 3.8145 1.25 3.6 0 3.6 1.25 3.8395 0 3.8395 1.25 4.2645 0 4.2645 1.25 4.475 0 4.475 1.25 4.2895 0 4.2895 1.25 4.5 0 4.5 1.25 3.7895 1.05 3.7895 1.25 4.2895 1.05 4.2895 1.25 3.8145 1.05 3.8145 1.25 4.3145 1.05 4.3145 1.25 2.35 0 2.35 1.25 2.709 0 2.709 1.25 2.375 0 2.375 1.25 2.734 0 2.734 1.25 3.159 0 3.159 1.25 3.7 0 3.7 1.25 3.184 0 3.184 1.25 3.725 0 3.725 1.25 2.684 1.05 2.684 1.25 3.184 1.05 3.184 1.25 2.709 1.05 2.709 1.25 3.209 1.05 3.209 1.25 3.65 0 3.65 1.25 4.308 0 4.308 1.25 3.675 0 3.675 1.25 4.333 0 4.333 1.25 4.758 0 4.758 1.25 5.1 0 5.1 1.25 4.783 0 4.783 1.25 5.125 0 5.125 1.25 4.283 1.05 4.283 1.25 4.783 1.05 4.783 1.25 4.308 1.05 4.308 1.25 4.808 1.05 4.808 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102 105 107 104 108 105 104 104 107 106 106 108 104 105 111 107 109 105 108 109 111 105 107 111 106 110 108 106 106 111 110 110 109 108 111 109 110 113 115 112 116 113 112 112 115 114 114 116 112 113 119 115 117 113 116 117 119 113 115 119 114 118 116 114 114 119 118 118 117 116 119 117 118"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 3.55 -0.05 0 3.55 -0.05 2.5 3.55 0 0 3.55 0 2.5 3.45 -0.05 0 3.45 -0.05 2.5 3.45 0 0 3.45 0 2.5 4.85 -0.05 0 4.85 -0.05 2.5 4.85 0 0 4.85 0 2.5 4.75 -0.05 0 4.75 -0.05 2.5 4.75 0 0 4.75 0 2.5 9.55 -0.05 0 9.55 -0.05 2.5 9.55 0 0 9.55 0 2.5 -0.05 8.6 0 -0.05 8.6 2.5 -0.05 8.65 0 -0.05 8.65 2.5 9.55 8.6 0 9.55 8.6 2.5 9.55 8.65 0 9.55 8.65 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 3.75 0 -0.05 3.75 2.5 0 -0.05 0 0 -0.05 2.5 0 3.75 0 0 3.75 2.5 -0.05 3.65 0 -0.05 3.65 2.5 -0.05 5.45 0 -0.05 5.45 2.5 0 3.65 0 0 3.65 2.5 0 5.45 0 0 5.45 2.5 -0.05 5.35 0 -0.05 5.35 2.5 -0.05 8.65 0 -0.05 8.65 2.5 0 5.35 0 0 5.35 2.5 0 8.65 0 0 8.65 2.5 9.5 -0.05 0 9.5 -0.05 2.5 9.5 2.65 0 9.5 2.65 2.5 9.55 -0.05 0 9.55 -0.05 2.5 9.55 2.65 0 9.55 2.65 2.5 9.5 2.55 0 9.5 2.55 2.5 9.5 5.45 0 9.5 5.45 2.5 9.55 2.55 0 9.55 2.55 2.5 9.55 5.45 0 9.55 5.45 2.5 9.5 5.35 0 9.5 5.35 2.5 9.5 8.65 0 9.5 8.65 2.5 9.55 5.35 0 9.55 5.35 2.5 9.55 8.65 0 9.55 8.65 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="clutter/coffee_table/0/visual0" content_type="model/obj" file="meshes/coffee_table_0_visual0.obj"/>
    <mesh name="clutter/coffee_table/0/visual1" content_type="model/obj" file="meshes/coffee_table_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="clutter/bookshelf/0/visual0" content_type="model/obj" file="meshes/bookshelf_1_visual0.obj"/>
    <mesh name="clutter/bookshelf/0/visual1" content_type="model/obj" file="meshes/bookshelf_1_visual1.obj"/>
    <mesh name="clutter/cabinet/0/visual0" content_type="model/obj" file="meshes/cabinet_0_visual0.obj"/>
    <mesh name="clutter/cabinet/0/visual1" content_type="model/obj" file="meshes/cabinet_0_visual1.obj"/>
    <mesh name="clutter/cabinet/0/visual2" content_type="model/obj" file="meshes/cabinet_0_visual2.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/dining_table/0/visual0" content_type="model/obj" file="meshes/dining_table_0_visual0.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/2/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/2/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/chair/3/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/3/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/potted_plant/3/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/3/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/counter/1/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/1/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/1/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/rug/0/visual0" content_type="model/obj" file="meshes/rug_0_visual0.obj"/>
    <mesh name="clutter/rug/0/visual1" content_type="model/obj" file="meshes/rug_0_visual1.obj"/>
    <mesh name="obj/chair/4/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/4/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/4/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="obj/chair/5/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/5/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/0/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/1/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/1/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/1/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/potted_plant/4/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/4/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/book/2/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/2/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/2/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/potted_plant/5/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/5/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_1_visual0.obj"/>
    <mesh name="obj/vase/0/visual1" content_type="model/obj" file="meshes/vase_1_visual1.obj"/>
    <mesh name="obj/vase/1/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/book/3/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/3/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/3/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/4/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/4/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/0/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/book/5/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/5/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/5/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/vase/2/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/potted_plant/6/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/6/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/potted_plant/7/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/7/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/potted_plant/8/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/8/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/bottle/1/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/1/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/1/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/clock/1/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/1/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/1/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="5.75 5.3 0.1" pos="4.75 4.3 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="4.8 4.35 0.025" pos="4.75 4.3 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.8 0.05 1.25" pos="1.75 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="0.7 0.05 1.25" pos="4.15 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="2.4 0.05 1.25" pos="7.15 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="0.175 0.05 1.25" pos="4.925 2.6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.175 0.05 1.25" pos="9.375 2.6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="1.8 0.05 1.25" pos="1.75 3.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="1.8 0.05 1.25" pos="1.75 5.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.075 0.05 1.25" pos="3.525 5.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.075 0.05 1.25" pos="4.775 5.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="1.184 0.05 1.25" pos="5.934 5.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.766 0.05 1.25" pos="8.784 5.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="4.8 0.05 1.25" pos="4.75 8.6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 1.9 1.25" pos="0 1.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 0.9 1.25" pos="0 4.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 1.65 1.25" pos="0 7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 0.618 1.25" pos="3.5 0.568 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 0.832 1.25" pos="3.5 2.918 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 0.2395 1.25" pos="3.5 3.8895 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 0.2105 1.25" pos="3.5 5.2395 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 0.359 1.25" pos="4.8 0.309 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 0.541 1.25" pos="4.8 2.109 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="0.05 0.658 1.25" pos="4.8 3.208 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 0.342 1.25" pos="4.8 5.108 1.25" type="box" group="3"/>
    <geom name="struct/wall/col23" size="0.05 1.35 1.25" pos="9.5 1.3 1.25" type="box" group="3"/>
    <geom name="struct/wall/col24" size="0.05 1.45 1.25" pos="9.5 4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col25" size="0.05 1.65 1.25" pos="9.5 7 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="4.75 1.6 0.005" pos="4.75 7 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-4.61853e-14 -6.83897e-14 -1.22125e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.964 0.986 0.951 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="2.35 1.4 0.005" pos="7.15 4 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-6.4837e-14 -3.73035e-14 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.963 0.917 0.876 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="2.35 1.3 0.005" pos="7.15 1.3 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-6.83897e-14 -9.76996e-15 -1.19904e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.749 0.784 0.751 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="1.75 0.85 0.005" pos="1.75 4.55 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-9.32587e-15 -2.66454e-14 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.702 0.718 0.743 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="1.75 1.85 0.005" pos="1.75 1.85 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room4/floor"/>
    <geom name="struct/room4/walls" pos="-7.54952e-15 -8.21565e-15 -5.55112e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.949 0.871 0.773 1" material="struct/room4/walls" mesh="struct/room4/walls"/>
    <geom name="struct/room5/floor" size="0.65 2.7 0.005" pos="4.15 2.7 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room5/floor"/>
    <geom name="struct/room5/walls" pos="-1.06581e-14 -5.77316e-15 -3.55271e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.807 0.826 0.859 1" material="struct/room5/walls" mesh="struct/room5/walls"/>
    <geom name="struct/exterior/walls" pos="-3.9968e-14 -3.64153e-14 -1.04361e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="4.75 4.3 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.375 0.375 0.375" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="4.75 4.3 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.375 0.375 0.375" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="5.9591 8.073 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="4.02456e-16 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.73 0.654 0.574 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="1.51788e-17 0 -2.88658e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.829 0.758 0.636 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="0 0 -2.63678e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.353 0.233 0.149 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.457 1.0234 0.26" pos="0 0 0.26" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.175 0.8434 0.158" pos="-0.282 0 0.678" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.457 0.09 0.055" pos="0 -0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.457 0.09 0.055" pos="0 0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.9591 6.8077 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/coffee_table/0/root">
        <geom name="clutter/coffee_table/0/visual0" pos="0 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.322 0.212 0.135 1" mesh="clutter/coffee_table/0/visual0"/>
        <geom name="clutter/coffee_table/0/visual1" pos="0 0 -1.02696e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.715 0.739 0.749 1" mesh="clutter/coffee_table/0/visual1"/>
        <geom name="clutter/coffee_table/0/col0" size="0.3083 0.5578 0.015" pos="0 0 0.4006" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col1" size="0.2683 0.5178 0.01" pos="0 0 0.11" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col2" size="0.0225 0.0225 0.1928" pos="-0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col3" size="0.0225 0.0225 0.1928" pos="-0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col4" size="0.0225 0.0225 0.1928" pos="0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col5" size="0.0225 0.0225 0.1928" pos="0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.0939 5.6863 0" quat="0.707107 0 0 0.707107">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.464 0.289 0.178 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.062 0.073 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.102 0.114 0.155 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.262 7.0519 0" quat="0 0 0 1">
      <body name="clutter/bookshelf/0/root">
        <geom name="clutter/bookshelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.657 0.482 0.308 1" mesh="clutter/bookshelf/0/visual0"/>
        <geom name="clutter/bookshelf/0/visual1" pos="2.60209e-18 0 -4.44089e-16" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.696 0.708 0.723 1" mesh="clutter/bookshelf/0/visual1"/>
        <geom name="clutter/bookshelf/0/col0" size="0.168 0.0125 0.9269" pos="0 -0.4791 0.9269" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col1" size="0.168 0.0125 0.9269" pos="0 0.4791 0.9269" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col2" size="0.168 0.4866 0.0125" pos="0 0 0.1075" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col3" size="0.168 0.4866 0.0125" pos="0 0 0.5347" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col4" size="0.168 0.4866 0.0125" pos="0 0 0.9619" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col5" size="0.168 0.4866 0.0125" pos="0 0 1.3891" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/bookshelf/0/col6" size="0.168 0.4866 0.0125" pos="0 0 1.8413" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2968 7.1392 0">
      <body name="clutter/cabinet/0/root">
        <geom name="clutter/cabinet/0/visual0" pos="4.51028e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.788 0.623 0.427 1" mesh="clutter/cabinet/0/visual0"/>
        <geom name="clutter/cabinet/0/visual1" pos="-5.27356e-16 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.916 0.917 0.918 1" mesh="clutter/cabinet/0/visual1"/>
        <geom name="clutter/cabinet/0/visual2" pos="-1.59595e-16 4.3944e-25 -6.10623e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.077 0.078 0.088 1" mesh="clutter/cabinet/0/visual2"/>
        <geom name="clutter/cabinet/0/col0" size="0.2193 0.837 0.3458" pos="-0.0075 0 0.3458" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.1723 8.2611 0">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.288 0.426 0.363 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.17 0.362 0.161 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.1723 5.7388 0" quat="0 0 0 1">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.62 0.256 0.202 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.194 0.396 0.277 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.6139 3.9351 0">
      <body name="obj/dining_table/0/root">
        <geom name="obj/dining_table/0/visual0" pos="0 0 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.769 0.602 0.419 1" mesh="obj/dining_table/0/visual0"/>
        <geom name="obj/dining_table/0/col0" size="0.4399 0.6821 0.0575" pos="0 0 0.6732" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col1" size="0.03 0.03 0.3078" pos="-0.3699 -0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col2" size="0.03 0.03 0.3078" pos="-0.3699 0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col3" size="0.03 0.03 0.3078" pos="0.3699 -0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col4" size="0.03 0.03 0.3078" pos="0.3699 0.6121 0.3078" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.9222 3.5941 0">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.623 0.463 0.297 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.687 0.628 0.539 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.3056 4.2761 0" quat="0 0 0 -1">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.605 0.447 0.285 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.364 0.364 0.39 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.9222 4.2761 0">
      <body name="obj/chair/2/root">
        <geom name="obj/chair/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.613 0.449 0.285 1" mesh="obj/chair/2/visual0"/>
        <geom name="obj/chair/2/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.617 0.517 0.258 1" mesh="obj/chair/2/visual1"/>
        <geom name="obj/chair/2/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.3056 3.5941 0" quat="0 0 0 -1">
      <body name="obj/chair/3/root">
        <geom name="obj/chair/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.613 0.45 0.285 1" mesh="obj/chair/3/visual0"/>
        <geom name="obj/chair/3/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.718 0.675 0.565 1" mesh="obj/chair/3/visual1"/>
        <geom name="obj/chair/3/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.8959 5.1024 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.615 0.259 0.208 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.198 0.397 0.28 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.0976 3.3191 0">
      <body name="obj/potted_plant/3/root">
        <geom name="obj/potted_plant/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.202 0.348 0.602 1" mesh="obj/potted_plant/3/visual0"/>
        <geom name="obj/potted_plant/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.232 0.467 0.189 1" mesh="obj/potted_plant/3/visual1"/>
        <geom name="obj/potted_plant/3/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/3/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.0985 0.4248 0" quat="0 0 0 1">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.693 0.696 0.724 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.835 0.82 0.826 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.12 1.3963 0" quat="0 0 0 1">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.547 0.62 0.526 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.881 0.891 0.831 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.305 0.305 0.323 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.1031 0.38 0" quat="0.707107 0 0 0.707107">
      <body name="obj/counter/1/root">
        <geom name="obj/counter/1/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.744 0.687 0.592 1" mesh="obj/counter/1/visual0"/>
        <geom name="obj/counter/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.899 0.894 0.844 1" mesh="obj/counter/1/visual1"/>
        <geom name="obj/counter/1/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.836 0.841 0.86 1" mesh="obj/counter/1/visual2"/>
        <geom name="obj/counter/1/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.4132 4.0636 0">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="2.77556e-16 1.13659e-17 -1.16573e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.897 0.915 0.919 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" pos="-4.23273e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.948 0.95 0.969 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/col0" size="0.2483 0.1839 0.22" pos="0.09 0 0.22" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.0975 0.205 0.2041" pos="-0.2458 0 0.5841" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.8186 4.08 0" quat="0.707107 0 0 0.707107">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.614 0.635 0.652 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.885 0.885 0.839 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.32 0.317 0.339 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.0503 0.9326 0">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.846 0.724 0.567 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.821 0.8 0.749 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.577 0.494 0.243 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2638 1.6807 0">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.516 0.346 0.204 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.699 0.716 0.729 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.5257 1.9159 0">
      <body name="clutter/rug/0/root">
        <geom name="clutter/rug/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.553 0.243 0.204 1" mesh="clutter/rug/0/visual0"/>
        <geom name="clutter/rug/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.571 0.48 0.241 1" mesh="clutter/rug/0/visual1"/>
      </body>
    </frame>
    <frame pos="2.929 0.4491 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/4/root">
        <geom name="obj/chair/4/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.609 0.5 0.251 1" mesh="obj/chair/4/visual0"/>
        <geom name="obj/chair/4/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.648 0.531 0.265 1" mesh="obj/chair/4/visual1"/>
        <geom name="obj/chair/4/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.724 0.566 0.396 1" mesh="obj/chair/4/visual2"/>
        <geom name="obj/chair/4/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/4/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.7918 2.8468 0">
      <body name="obj/chair/5/root">
        <geom name="obj/chair/5/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.635 0.467 0.296 1" mesh="obj/chair/5/visual0"/>
        <geom name="obj/chair/5/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.715 0.66 0.567 1" mesh="obj/chair/5/visual1"/>
        <geom name="obj/chair/5/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/5/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/5/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/5/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/5/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/5/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.7666 6.6797 0.4156" quat="0.00389632 0 0 -0.999992">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.399 0.117 0.098 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.306 0.172 0.101 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.897 0.9 0.878 1" mesh="obj/book/0/visual2"/>
        <geom name="obj/book/0/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.0453 6.8045 0.4156" quat="0.458224 0 0 -0.888837">
      <body name="obj/book/1/root">
        <geom name="obj/book/1/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.157 0.367 0.211 1" mesh="obj/book/1/visual0"/>
        <geom name="obj/book/1/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.152 0.203 0.321 1" mesh="obj/book/1/visual1"/>
        <geom name="obj/book/1/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.917 0.892 0.859 1" mesh="obj/book/1/visual2"/>
        <geom name="obj/book/1/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.2956 6.9676 0.12" quat="-3.67321e-06 0 0 -1">
      <body name="obj/potted_plant/4/root">
        <geom name="obj/potted_plant/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.828 0.809 0.741 1" mesh="obj/potted_plant/4/visual0"/>
        <geom name="obj/potted_plant/4/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.211 0.42 0.297 1" mesh="obj/potted_plant/4/visual1"/>
        <geom name="obj/potted_plant/4/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/4/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.2334 7.2146 1.4016">
      <body name="obj/book/2/root">
        <geom name="obj/book/2/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.313 0.175 0.104 1" mesh="obj/book/2/visual0"/>
        <geom name="obj/book/2/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.069 0.068 1" mesh="obj/book/2/visual1"/>
        <geom name="obj/book/2/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.924 0.915 0.805 1" mesh="obj/book/2/visual2"/>
        <geom name="obj/book/2/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.2713 6.8704 0.9744">
      <body name="obj/potted_plant/5/root">
        <geom name="obj/potted_plant/5/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.876 0.828 0.767 1" mesh="obj/potted_plant/5/visual0"/>
        <geom name="obj/potted_plant/5/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.17 0.352 0.159 1" mesh="obj/potted_plant/5/visual1"/>
        <geom name="obj/potted_plant/5/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/5/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.2831 6.8734 1.8538" quat="0.661709 0 0 -0.74976">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.878 0.854 0.793 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/visual1" pos="1.30104e-18 -2.1684e-19 -2.77556e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.203 0.401 0.284 1" mesh="obj/vase/0/visual1"/>
        <geom name="obj/vase/0/col0" size="0.0598 0.1108" pos="-0.0054 -0.0057 0.1108" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.3128 7.379 0.9744" quat="-3.67321e-06 0 0 -1">
      <body name="obj/vase/1/root">
        <geom name="obj/vase/1/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.848 0.815 0.749 1" mesh="obj/vase/1/visual0"/>
        <geom name="obj/vase/1/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.2572 7.2928 0.12" quat="-3.67321e-06 0 0 -1">
      <body name="obj/book/3/root">
        <geom name="obj/book/3/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.316 0.178 0.104 1" mesh="obj/book/3/visual0"/>
        <geom name="obj/book/3/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.397 0.12 0.1 1" mesh="obj/book/3/visual1"/>
        <geom name="obj/book/3/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.986 0.956 0.857 1" mesh="obj/book/3/visual2"/>
        <geom name="obj/book/3/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.2914 7.1267 0.5472" quat="-3.67321e-06 0 0 -1">
      <body name="obj/book/4/root">
        <geom name="obj/book/4/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.634 0.104 0.105 1" mesh="obj/book/4/visual0"/>
        <geom name="obj/book/4/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.981 0.969 0.918 1" mesh="obj/book/4/visual1"/>
        <geom name="obj/book/4/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.3525 7.4828 0.6916" quat="0.660584 0 0 -0.750752">
      <body name="obj/clock/0/root">
        <geom name="obj/clock/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.461 0.289 0.175 1" mesh="obj/clock/0/visual0"/>
        <geom name="obj/clock/0/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.91 0.895 0.795 1" mesh="obj/clock/0/visual1"/>
        <geom name="obj/clock/0/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.66 0.526 0.285 1" mesh="obj/clock/0/visual2"/>
        <geom name="obj/clock/0/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.3437 6.8666 0.6916" quat="0.989607 0 0 -0.1438">
      <body name="obj/book/5/root">
        <geom name="obj/book/5/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.144 0.34 0.195 1" mesh="obj/book/5/visual0"/>
        <geom name="obj/book/5/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.388 0.115 0.096 1" mesh="obj/book/5/visual1"/>
        <geom name="obj/book/5/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.858 0.833 0.724 1" mesh="obj/book/5/visual2"/>
        <geom name="obj/book/5/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.502 4.3784 0.7307" quat="0.970932 0 0 0.239354">
      <body name="obj/vase/2/root">
        <geom name="obj/vase/2/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.305 0.465 0.387 1" mesh="obj/vase/2/visual0"/>
        <geom name="obj/vase/2/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.8232 4.2852 0.7307" quat="0.0943558 0 0 0.995539">
      <body name="obj/potted_plant/6/root">
        <geom name="obj/potted_plant/6/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.734 0.4 0.249 1" mesh="obj/potted_plant/6/visual0"/>
        <geom name="obj/potted_plant/6/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.175 0.374 0.165 1" mesh="obj/potted_plant/6/visual1"/>
        <geom name="obj/potted_plant/6/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/6/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.6898 3.6507 0.7307" quat="0.139886 0 0 -0.990168">
      <body name="obj/potted_plant/7/root">
        <geom name="obj/potted_plant/7/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.666 0.36 0.228 1" mesh="obj/potted_plant/7/visual0"/>
        <geom name="obj/potted_plant/7/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.174 0.368 0.166 1" mesh="obj/potted_plant/7/visual1"/>
        <geom name="obj/potted_plant/7/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/7/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.253 0.8987 0.8879" quat="0.520594 0 0 0.853804">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.15 0.399 0.199 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="1 0.981 0.947 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.819 0.84 0.838 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.8182 0.3103 0.8879" quat="0.942421 0 0 -0.33443">
      <body name="obj/potted_plant/8/root">
        <geom name="obj/potted_plant/8/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.183 0.183 0.202 1" mesh="obj/potted_plant/8/visual0"/>
        <geom name="obj/potted_plant/8/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.208 0.423 0.172 1" mesh="obj/potted_plant/8/visual1"/>
        <geom name="obj/potted_plant/8/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/8/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.4074 0.4422 0.8879" quat="0.955823 0 0 -0.293943">
      <body name="obj/bottle/1/root">
        <geom name="obj/bottle/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.416 0.224 0.082 1" mesh="obj/bottle/1/visual0"/>
        <geom name="obj/bottle/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.997 0.968 0.936 1" mesh="obj/bottle/1/visual1"/>
        <geom name="obj/bottle/1/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.845 0.843 0.882 1" mesh="obj/bottle/1/visual2"/>
        <geom name="obj/bottle/1/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2884 1.6464 0.5462" quat="0.780332 0 0 0.625366">
      <body name="obj/clock/1/root">
        <geom name="obj/clock/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.444 0.28 0.169 1" mesh="obj/clock/1/visual0"/>
        <geom name="obj/clock/1/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.936 0.9 0.797 1" mesh="obj/clock/1/visual1"/>
        <geom name="obj/clock/1/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.766 0.778 0.8 1" mesh="obj/clock/1/visual2"/>
        <geom name="obj/clock/1/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
