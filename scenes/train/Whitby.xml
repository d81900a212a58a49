<mujoco model="Whitby">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.315 0.293 0.258" diffuse="0.358 0.358 0.358" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="clutter/coffee_table/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="clutter/side_table/1/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="clutter/floor_lamp/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/oven/0/main"/>
    <default class="obj/dining_table/0/main"/>
    <default class="obj/chair/2/main"/>
    <default class="obj/chair/3/main"/>
    <default class="clutter/washing_machine/0/main"/>
    <default class="clutter/cabinet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/2/main"/>
    <default class="clutter/rug/0/main"/>
    <default class="clutter/wardrobe/0/main"/>
    <default class="clutter/floor_lamp/1/main"/>
    <default class="obj/bed/1/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/1/main"/>
    <default class="clutter/shower/0/main"/>
    <default class="obj/bed/2/main"/>
    <default class="clutter/shelf/0/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="clutter/table_lamp/0/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/vase/1/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="obj/cup/1/main"/>
    <default class="obj/book/1/main"/>
    <default class="obj/book/2/main"/>
    <default class="obj/book/3/main"/>
    <default class="obj/vase/2/main"/>
    <default class="obj/cup/2/main"/>
    <default class="obj/book/4/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="wood_1" file="wood_1.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_1" file="tiles_1.png"/>
    <texture type="2d" colorspace="linear" name="tiles_0" file="tiles_0.png"/>
    <texture type="2d" colorspace="linear" name="wood_0" file="wood_0.png"/>
    <texture type="2d" colorspace="linear" name="carpet_0" file="carpet_0.png"/>
    <material name="struct/room0/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.779 0.774 0.684 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.917 0.851 0.841 1"/>
    <material name="struct/room1/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.642 0.744 0.781 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.938 0.945 0.879 1"/>
    <material name="struct/room2/floor" texture="tiles_0" texrepeat="0.833333 0.833333" texuniform="true" specular="0.1" shininess="0.2" rgba="0.925 0.945 0.925 1"/>
    <material name="struct/room2/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.728 0.805 0.753 1"/>
    <material name="struct/room3/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.804 0.763 0.724 1"/>
    <material name="struct/room3/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.916 0.91 0.814 1"/>
    <material name="struct/room4/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.901 0.842 0.686 1"/>
    <material name="struct/room4/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.982 0.968 0.959 1"/>
    <material name="struct/room5/floor" texture="tiles_0" texrepeat="0.833333 0.833333" texuniform="true" specular="0.1" shininess="0.2" rgba="0.888 0.814 0.748 1"/>
    <material name="struct/room5/walls" texture="tiles_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.708 0.709 0.73 1"/>
    <material name="struct/room6/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.456 0.501 0.645 1"/>
    <material name="struct/room6/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.895 0.857 0.931 1"/>
    <material name="struct/room7/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.956 0.98 0.908 1"/>
    <material name="struct/room7/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.788 0.832 0.858 1"/>
    <mesh name="struct/room0/walls" vertex="3.2 0 0 3.2 0 2.5 3.2 0.05 0 3.2 0.05 2.5 8.5 0 0 8.5 0 2.5 8.5 0.05 0 8.5 0.05 2.5 3.2 3.9 0 3.2 3.9 2.5 3.2 3.95 0 3.2 3.95 2.5 3.35 3.9 0 3.35 3.9 2.5 3.35 3.95 0 3.35 3.95 2.5 4.4 3.9 0 4.4 3.9 2.5 4.4 3.95 0 4.4 3.95 2.5 4.55 3.9 0 4.55 3.9 2.5 4.55 3.95 0 4.55 3.95 2.5 4.45 3.9 0 4.45 3.9 2.5 4.45 3.95 0 4.45 3.95 2.5 8.5 3.9 0 8.5 3.9 2.5 8.5 3.95 0 8.5 3.95 2.5 3.25 -0.05 0 3.25 -0.05 2.5 3.25 0.925 0 3.25 0.925 2.5 3.3 -0.05 0 3.3 -0.05 2.5 3.3 0.925 0 3.3 0.925 2.5 3.25 1.825 0 3.25 1.825 2.5 3.25 3.4 0 3.25 3.4 2.5 3.3 1.825 0 3.3 1.825 2.5 3.3 3.4 0 3.3 3.4 2.5 3.25 0.875 2.1 3.25 0.875 2.5 3.25 1.875 2.1 3.25 1.875 2.5 3.3 0.875 2.1 3.3 0.875 2.5 3.3 1.875 2.1 3.3 1.875 2.5 3.25 3.3 0 3.25 3.3 2.5 3.25 4 0 3.25 4 2.5 3.3 3.3 0 3.3 3.3 2.5 3.3 4 0 3.3 4 2.5 8.4 -0.05 0 8.4 -0.05 2.5 8.4 4 0 8.4 4 2.5 8.45 -0.05 0 8.45 -0.05 2.5 8.45 4 0 8.45 4 2.5" texcoord="1.6 0 1.6 1.25 1.625 0 1.625 1.25 4.25 0 4.25 1.25 4.275 0 4.275 1.25 3.55 0 3.55 1.25 3.575 0 3.575 1.25 3.625 0 3.625 1.25 3.65 0 3.65 1.25 4.15 0 4.15 1.25 4.175 0 4.175 1.25 4.225 0 4.225 1.25 4.25 0 4.25 1.25 4.175 0 4.175 1.25 4.2 0 4.2 1.25 6.2 0 6.2 1.25 6.225 0 6.225 1.25 1.6 0 1.6 1.25 2.0875 0 2.0875 1.25 1.625 0 1.625 1.25 2.1125 0 2.1125 1.25 2.5375 0 2.5375 1.25 3.325 0 3.325 1.25 2.5625 0 2.5625 1.25 3.35 0 3.35 1.25 2.0625 1.05 2.0625 1.25 2.5625 1.05 2.5625 1.25 2.0875 1.05 2.0875 1.25 2.5875 1.05 2.5875 1.25 3.275 0 3.275 1.25 3.625 0 3.625 1.25 3.3 0 3.3 1.25 3.65 0 3.65 1.25 4.175 0 4.175 1.25 6.2 0 6.2 1.25 4.2 0 4.2 1.25 6.225 0 6.225 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="struct/room1/walls" vertex="4.45 3.95 0 4.45 3.95 2.5 4.45 4 0 4.45 4 2.5 8.5 3.95 0 8.5 3.95 2.5 8.5 4 0 8.5 4 2.5 4.45 6.75 0 4.45 6.75 2.5 4.45 6.8 0 4.45 6.8 2.5 8.5 6.75 0 8.5 6.75 2.5 8.5 6.8 0 8.5 6.8 2.5 4.5 3.9 0 4.5 3.9 2.5 4.5 5.51 0 4.5 5.51 2.5 4.55 3.9 0 4.55 3.9 2.5 4.55 5.51 0 4.55 5.51 2.5 4.5 6.41 0 4.5 6.41 2.5 4.5 6.85 0 4.5 6.85 2.5 4.55 6.41 0 4.55 6.41 2.5 4.55 6.85 0 4.55 6.85 2.5 4.5 5.46 2.1 4.5 5.46 2.5 4.5 6.46 2.1 4.5 6.46 2.5 4.55 5.46 2.1 4.55 5.46 2.5 4.55 6.46 2.1 4.55 6.46 2.5 8.4 3.9 0 8.4 3.9 2.5 8.4 6.85 0 8.4 6.85 2.5 8.45 3.9 0 8.45 3.9 2.5 8.45 6.85 0 8.45 6.85 2.5" texcoord="4.2 0 4.2 1.25 4.225 0 4.225 1.25 6.225 0 6.225 1.25 6.25 0 6.25 1.25 5.6 0 5.6 1.25 5.625 0 5.625 1.25 7.625 0 7.625 1.25 7.65 0 7.65 1.25 4.2 0 4.2 1.25 5.005 0 5.005 1.25 4.225 0 4.225 1.25 5.03 0 5.03 1.25 5.455 0 5.455 1.25 5.675 0 5.675 1.25 5.48 0 5.48 1.25 5.7 0 5.7 1.25 4.98 1.05 4.98 1.25 5.48 1.05 5.48 1.25 5.005 1.05 5.005 1.25 5.505 1.05 5.505 1.25 6.15 0 6.15 1.25 7.625 0 7.625 1.25 6.175 0 6.175 1.25 7.65 0 7.65 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="4.45 6.8 0 4.45 6.8 2.5 4.45 6.85 0 4.45 6.85 2.5 8.5 6.8 0 8.5 6.8 2.5 8.5 6.85 0 8.5 6.85 2.5 4.45 8.45 0 4.45 8.45 2.5 4.45 8.5 0 4.45 8.5 2.5 8.5 8.45 0 8.5 8.45 2.5 8.5 8.5 0 8.5 8.5 2.5 4.5 6.75 0 4.5 6.75 2.5 4.5 7.201 0 4.5 7.201 2.5 4.55 6.75 0 4.55 6.75 2.5 4.55 7.201 0 4.55 7.201 2.5 4.5 8.101 0 4.5 8.101 2.5 4.5 8.55 0 4.5 8.55 2.5 4.55 8.101 0 4.55 8.101 2.5 4.55 8.55 0 4.55 8.55 2.5 4.5 7.151 2.1 4.5 7.151 2.5 4.5 8.151 2.1 4.5 8.151 2.5 4.55 7.151 2.1 4.55 7.151 2.5 4.55 8.151 2.1 4.55 8.151 2.5 8.4 6.75 0 8.4 6.75 2.5 8.4 8.55 0 8.4 8.55 2.5 8.45 6.75 0 8.45 6.75 2.5 8.45 8.55 0 8.45 8.55 2.5" texcoord="5.625 0 5.625 1.25 5.65 0 5.65 1.25 7.65 0 7.65 1.25 7.675 0 7.675 1.25 6.45 0 6.45 1.25 6.475 0 6.475 1.25 8.475 0 8.475 1.25 8.5 0 8.5 1.25 5.625 0 5.625 1.25 5.8505 0 5.8505 1.25 5.65 0 5.65 1.25 5.8755 0 5.8755 1.25 6.3005 0 6.3005 1.25 6.525 0 6.525 1.25 6.3255 0 6.3255 1.25 6.55 0 6.55 1.25 5.8255 1.05 5.8255 1.25 6.3255 1.05 6.3255 1.25 5.8505 1.05 5.8505 1.25 6.3505 1.05 6.3505 1.25 7.575 0 7.575 1.25 8.475 0 8.475 1.25 7.6 0 7.6 1.25 8.5 0 8.5 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="4.45 10.35 0 4.45 10.35 2.5 4.45 10.4 0 4.45 10.4 2.5 8.5 10.35 0 8.5 10.35 2.5 8.5 10.4 0 8.5 10.4 2.5 4.45 13.1 0 4.45 13.1 2.5 4.45 13.15 0 4.45 13.15 2.5 8.5 13.1 0 8.5 13.1 2.5 8.5 13.15 0 8.5 13.15 2.5 4.5 10.3 0 4.5 10.3 2.5 4.5 11.264 0 4.5 11.264 2.5 4.55 10.3 0 4.55 10.3 2.5 4.55 11.264 0 4.55 11.264 2.5 4.5 12.164 0 4.5 12.164 2.5 4.5 13.2 0 4.5 13.2 2.5 4.55 12.164 0 4.55 12.164 2.5 4.55 13.2 0 4.55 13.2 2.5 4.5 11.214 2.1 4.5 11.214 2.5 4.5 12.214 2.1 4.5 12.214 2.5 4.55 11.214 2.1 4.55 11.214 2.5 4.55 12.214 2.1 4.55 12.214 2.5 8.4 10.3 0 8.4 10.3 2.5 8.4 13.2 0 8.4 13.2 2.5 8.45 10.3 0 8.45 10.3 2.5 8.45 13.2 0 8.45 13.2 2.5" texcoord="7.4 0 7.4 1.25 7.425 0 7.425 1.25 9.425 0 9.425 1.25 9.45 0 9.45 1.25 8.775 0 8.775 1.25 8.8 0 8.8 1.25 10.8 0 10.8 1.25 10.825 0 10.825 1.25 7.4 0 7.4 1.25 7.882 0 7.882 1.25 7.425 0 7.425 1.25 7.907 0 7.907 1.25 8.332 0 8.332 1.25 8.85 0 8.85 1.25 8.357 0 8.357 1.25 8.875 0 8.875 1.25 7.857 1.05 7.857 1.25 8.357 1.05 8.357 1.25 7.882 1.05 7.882 1.25 8.382 1.05 8.382 1.25 9.35 0 9.35 1.25 10.8 0 10.8 1.25 9.375 0 9.375 1.25 10.825 0 10.825 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room4/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 3.3 0 0 3.3 0 2.5 3.3 0.05 0 3.3 0.05 2.5 -0.05 3.3 0 -0.05 3.3 2.5 -0.05 3.35 0 -0.05 3.35 2.5 0.998 3.3 0 0.998 3.3 2.5 0.998 3.35 0 0.998 3.35 2.5 1.898 3.3 0 1.898 3.3 2.5 1.898 3.35 0 1.898 3.35 2.5 3.3 3.3 0 3.3 3.3 2.5 3.3 3.35 0 3.3 3.35 2.5 0.948 3.3 2.1 0.948 3.3 2.5 0.948 3.35 2.1 0.948 3.35 2.5 1.948 3.3 2.1 1.948 3.3 2.5 1.948 3.35 2.1 1.948 3.35 2.5 0 -0.05 0 0 -0.05 2.5 0 3.4 0 0 3.4 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 3.4 0 0.05 3.4 2.5 3.2 -0.05 0 3.2 -0.05 2.5 3.2 0.925 0 3.2 0.925 2.5 3.25 -0.05 0 3.25 -0.05 2.5 3.25 0.925 0 3.25 0.925 2.5 3.2 1.825 0 3.2 1.825 2.5 3.2 3.4 0 3.2 3.4 2.5 3.25 1.825 0 3.25 1.825 2.5 3.25 3.4 0 3.25 3.4 2.5 3.2 0.875 2.1 3.2 0.875 2.5 3.2 1.875 2.1 3.2 1.875 2.5 3.25 0.875 2.1 3.25 0.875 2.5 3.25 1.875 2.1 3.25 1.875 2.5" texcoord="-0.025 0 -0.025 1.25 0 0 0 1.25 1.65 0 1.65 1.25 1.675 0 1.675 1.25 1.625 0 1.625 1.25 1.65 0 1.65 1.25 2.149 0 2.149 1.25 2.174 0 2.174 1.25 2.599 0 2.599 1.25 2.624 0 2.624 1.25 3.3 0 3.3 1.25 3.325 0 3.325 1.25 2.124 1.05 2.124 1.25 2.149 1.05 2.149 1.25 2.624 1.05 2.624 1.25 2.649 1.05 2.649 1.25 -0.025 0 -0.025 1.25 1.7 0 1.7 1.25 0 0 0 1.25 1.725 0 1.725 1.25 1.575 0 1.575 1.25 2.0625 0 2.0625 1.25 1.6 0 1.6 1.25 2.0875 0 2.0875 1.25 2.5125 0 2.5125 1.25 3.3 0 3.3 1.25 2.5375 0 2.5375 1.25 3.325 0 3.325 1.25 2.0375 1.05 2.0375 1.25 2.5375 1.05 2.5375 1.25 2.0625 1.05 2.0625 1.25 2.5625 1.05 2.5625 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room5/walls" vertex="-0.05 3.35 0 -0.05 3.35 2.5 -0.05 3.4 0 -0.05 3.4 2.5 0.998 3.35 0 0.998 3.35 2.5 0.998 3.4 0 0.998 3.4 2.5 1.898 3.35 0 1.898 3.35 2.5 1.898 3.4 0 1.898 3.4 2.5 3.3 3.35 0 3.3 3.35 2.5 3.3 3.4 0 3.3 3.4 2.5 0.948 3.35 2.1 0.948 3.35 2.5 0.948 3.4 2.1 0.948 3.4 2.5 1.948 3.35 2.1 1.948 3.35 2.5 1.948 3.4 2.1 1.948 3.4 2.5 -0.05 5 0 -0.05 5 2.5 -0.05 5.05 0 -0.05 5.05 2.5 3.3 5 0 3.3 5 2.5 3.3 5.05 0 3.3 5.05 2.5 0 3.3 0 0 3.3 2.5 0 5.1 0 0 5.1 2.5 0.05 3.3 0 0.05 3.3 2.5 0.05 5.1 0 0.05 5.1 2.5 3.2 3.3 0 3.2 3.3 2.5 3.2 4 0 3.2 4 2.5 3.25 3.3 0 3.25 3.3 2.5 3.25 4 0 3.25 4 2.5 3.2 3.9 0 3.2 3.9 2.5 3.2 5.1 0 3.2 5.1 2.5 3.25 3.9 0 3.25 3.9 2.5 3.25 5.1 0 3.25 5.1 2.5" texcoord="2.75 0 2.75 2.0833 2.7917 0 2.7917 2.0833 3.6233 0 3.6233 2.0833 3.665 0 3.665 2.0833 4.3733 0 4.3733 2.0833 4.415 0 4.415 2.0833 5.5417 0 5.5417 2.0833 5.5833 0 5.5833 2.0833 3.5817 1.75 3.5817 2.0833 3.6233 1.75 3.6233 2.0833 4.415 1.75 4.415 2.0833 4.4567 1.75 4.4567 2.0833 4.125 0 4.125 2.0833 4.1667 0 4.1667 2.0833 6.9167 0 6.9167 2.0833 6.9583 0 6.9583 2.0833 2.75 0 2.75 2.0833 4.25 0 4.25 2.0833 2.7917 0 2.7917 2.0833 4.2917 0 4.2917 2.0833 5.4167 0 5.4167 2.0833 6 0 6 2.0833 5.4583 0 5.4583 2.0833 6.0417 0 6.0417 2.0833 5.9167 0 5.9167 2.0833 6.9167 0 6.9167 2.0833 5.9583 0 5.9583 2.0833 6.9583 0 6.9583 2.0833" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room6/walls" vertex="-0.05 5.05 0 -0.05 5.05 2.5 -0.05 5.1 0 -0.05 5.1 2.5 3.3 5.05 0 3.3 5.05 2.5 3.3 5.1 0 3.3 5.1 2.5 -0.05 8.2 0 -0.05 8.2 2.5 -0.05 8.25 0 -0.05 8.25 2.5 3.3 8.2 0 3.3 8.2 2.5 3.3 8.25 0 3.3 8.25 2.5 0 5 0 0 5 2.5 0 8.3 0 0 8.3 2.5 0.05 5 0 0.05 5 2.5 0.05 8.3 0 0.05 8.3 2.5 3.2 5 0 3.2 5 2.5 3.2 6.133 0 3.2 6.133 2.5 3.25 5 0 3.25 5 2.5 3.25 6.133 0 3.25 6.133 2.5 3.2 7.033 0 3.2 7.033 2.5 3.2 8.3 0 3.2 8.3 2.5 3.25 7.033 0 3.25 7.033 2.5 3.25 8.3 0 3.25 8.3 2.5 3.2 6.083 2.1 3.2 6.083 2.5 3.2 7.083 2.1 3.2 7.083 2.5 3.25 6.083 2.1 3.25 6.083 2.5 3.25 7.083 2.1 3.25 7.083 2.5" texcoord="2.5 0 2.5 1.25 2.525 0 2.525 1.25 4.175 0 4.175 1.25 4.2 0 4.2 1.25 4.075 0 4.075 1.25 4.1 0 4.1 1.25 5.75 0 5.75 1.25 5.775 0 5.775 1.25 2.5 0 2.5 1.25 4.15 0 4.15 1.25 2.525 0 2.525 1.25 4.175 0 4.175 1.25 4.1 0 4.1 1.25 4.6665 0 4.6665 1.25 4.125 0 4.125 1.25 4.6915 0 4.6915 1.25 5.1165 0 5.1165 1.25 5.75 0 5.75 1.25 5.1415 0 5.1415 1.25 5.775 0 5.775 1.25 4.6415 1.05 4.6415 1.25 5.1415 1.05 5.1415 1.25 4.6665 1.05 4.6665 1.25 5.1665 1.05 5.1665 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room7/walls" vertex="3.2 3.95 0 3.2 3.95 2.5 3.2 4 0 3.2 4 2.5 3.35 3.95 0 3.35 3.95 2.5 3.35 4 0 3.35 4 2.5 4.4 3.95 0 4.4 3.95 2.5 4.4 4 0 4.4 4 2.5 4.55 3.95 0 4.55 3.95 2.5 4.55 4 0 4.55 4 2.5 3.2 13.1 0 3.2 13.1 2.5 3.2 13.15 0 3.2 13.15 2.5 4.55 13.1 0 4.55 13.1 2.5 4.55 13.15 0 4.55 13.15 2.5 3.25 3.9 0 3.25 3.9 2.5 3.25 5.1 0 3.25 5.1 2.5 3.3 3.9 0 3.3 3.9 2.5 3.3 5.1 0 3.3 5.1 2.5 3.25 5 0 3.25 5 2.5 3.25 6.133 0 3.25 6.133 2.5 3.3 5 0 3.3 5 2.5 3.3 6.133 0 3.3 6.133 2.5 3.25 7.033 0 3.25 7.033 2.5 3.25 8.3 0 3.25 8.3 2.5 3.3 7.033 0 3.3 7.033 2.5 3.3 8.3 0 3.3 8.3 2.5 3.25 6.083 2.1 3.25 6.083 2.5 3.25 7.083 2.1 3.25 7.083 2.5 3.3 6.083 2.1 3.3 6.083 2.5 3.3 7.083 2.1 3.3 7.083 2.5 3.25 8.2 0 3.25 8.2 2.5 3.25 13.2 0 3.25 13.2 2.5 3.3 8.2 0 3.3 8.2 2.5 3.3 13.2 0 3.3 13.2 2.5 4.45 3.9 0 4.45 3.9 2.5 4.45 5.51 0 4.45 5.51 2.5 4.5 3.9 0 4.5 3.9 2.5 4.5 5.51 0 4.5 5.51 2.5 4.45 6.41 0 4.45 6.41 2.5 4.45 6.85 0 4.45 6.85 2.5 4.5 6.41 0 4.5 6.41 2.5 4.5 6.85 0 4.5 6.85 2.5 4.45 5.46 2.1 4.45 5.46 2.5 4.45 6.46 2.1 4.45 6.46 2.5 4.5 5.46 2.1 4.5 5.46 2.5 4.5 6.46 2.1 4.5 6.46 2.5 4.45 6.75 0 4.45 6.75 2.5 4.45 7.201 0 4.45 7.201 2.5 4.5 6.75 0 4.5 6.75 2.5 4.5 7.201 0 4.5 7.201 2.5 4.45 8.101 0 4.45 8.101 2.5 4.45 8.55 0 4.45 8.55 2.5 4.5 8.101 0 4.5 8.101 2.5 4.5 8.55 0 4.5 8.55 2.5 4.45 7.151 2.1 4.45 7.151 2.5 4.45 8.151 2.1 4.45 8.151 2.5 4.5 7.151 2.1 4.5 7.151 2.5 4.5 8.151 2.1 4.5 8.151 2.5 4.45 8.45 0 4.45 8.45 2.5 4.45 10.4 0 4.45 10.4 2.5 4.5 8.45 0 4.5 8.45 2.5 4.5 10.4 0 4.5 10.4 2.5 4.45 10.3 0 4.45 10.3 2.5 4.45 11.264 0 4.45 11.264 2.5 4.5 10.3 0 4.5 10.3 2.5 4.5 11.264 0 4.5 11.264 2.5 4.45 12.164 0 4.45 12.164 2.5 4.45 13.2 0 4.45 13.2 2.5 4.5 12.164 0 4.5 12.164 2.5 4.5 13.2 0 4.5 13.2 2.5 4.45 11.214 2.1 4.45 11.214 2.5 4.45 12.214 2.1 4.45 12.214 2.5 4.5 11.214 2.1 4.5 11.214 2.5 4.5 12.214 2.1 4.5 12.214 2.5" texcoord="3.575 0 3.575 1.25 3.6 0 3.6 1.25 3.65 0 3.65 1.25 3.675 0 3.675 1.25 4.175 0 4.175 1.25 4.2 0 4.2 1.25 4.25 0 4.25 1.25 4.275 0 4.275 1.25 8.15 0 8.15 1.25 8.175 0 8.175 1.25 8.825 0 8.825 1.25 8.85 0 8.85 1.25 3.575 0 3.575 1.25 4.175 0 4.175 1.25 3.6 0 3.6 1.25 4.2 0 4.2 1.25 4.125 0 4.125 1.25 4.6915 0 4.6915 1.25 4.15 0 4.15 1.25 4.7165 0 4.7165 1.25 5.1415 0 5.1415 1.25 5.775 0 5.775 1.25 5.1665 0 5.1665 1.25 5.8 0 5.8 1.25 4.6665 1.05 4.6665 1.25 5.1665 1.05 5.1665 1.25 4.6915 1.05 4.6915 1.25 5.1915 1.05 5.1915 1.25 5.725 0 5.725 1.25 8.225 0 8.225 1.25 5.75 0 5.75 1.25 8.25 0 8.25 1.25 4.175 0 4.175 1.25 4.98 0 4.98 1.25 4.2 0 4.2 1.25 5.005 0 5.005 1.25 5.43 0 5.43 1.25 5.65 0 5.65 1.25 5.455 0 5.455 1.25 5.675 0 5.675 1.25 4.955 1.05 4.955 1.25 5.455 1.05 5.455 1.25 4.98 1.05 4.98 1.25 5.48 1.05 5.48 1.25 5.6 0 5.6 1.25 5.8255 0 5.8255 1.25 5.625 0 5.625 1.25 5.8505 0 5.8505 1.25 6.2755 0 6.2755 1.25 6.5 0 6.5 1.25 6.3005 0 6.3005 1.25 6.525 0 6.525 1.25 5.8005 1.05 5.8005 1.25 6.3005 1.05 6.3005 1.25 5.8255 1.05 5.8255 1.25 6.3255 1.05 6.3255 1.25 6.45 0 6.45 1.25 7.425 0 7.425 1.25 6.475 0 6.475 1.25 7.45 0 7.45 1.25 7.375 0 7.375 1.25 7.857 0 7.857 1.25 7.4 0 7.4 1.25 7.882 0 7.882 1.25 8.307 0 8.307 1.25 8.825 0 8.825 1.25 8.332 0 8.332 1.25 8.85 0 8.85 1.25 7.832 1.05 7.832 1.25 8.332 1.05 8.332 1.25 7.857 1.05 7.857 1.25 8.357 1.05 8.357 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102 105 107 104 108 105 104 104 107 106 106 108 104 105 111 107 109 105 108 109 111 105 107 111 106 110 108 106 106 111 110 110 109 108 111 109 110 113 115 112 116 113 112 112 115 114 114 116 112 113 119 115 117 113 116 117 119 113 115 119 114 118 116 114 114 119 118 118 117 116 119 117 118 121 123 120 124 121 120 120 123 122 122 124 120 121 127 123 125 121 124 125 127 121 123 127 122 126 124 122 122 127 126 126 125 124 127 125 126 129 131 128 132 129 128 128 131 130 130 132 128 129 135 131 133 129 132 133 135 129 131 135 130 134 132 130 130 135 134 134 133 132 135 133 134 137 139 136 140 137 136 136 139 138 138 140 136 137 143 139 141 137 140 141 143 137 139 143 138 142 140 138 138 143 142 142 141 140 143 141 142"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 3.3 -0.05 0 3.3 -0.05 2.5 3.3 0 0 3.3 0 2.5 3.2 -0.05 0 3.2 -0.05 2.5 3.2 0 0 3.2 0 2.5 8.5 -0.05 0 8.5 -0.05 2.5 8.5 0 0 8.5 0 2.5 -0.05 8.25 0 -0.05 8.25 2.5 -0.05 8.3 0 -0.05 8.3 2.5 3.3 8.25 0 3.3 8.25 2.5 3.3 8.3 0 3.3 8.3 2.5 4.45 8.5 0 4.45 8.5 2.5 4.45 8.55 0 4.45 8.55 2.5 8.5 8.5 0 8.5 8.5 2.5 8.5 8.55 0 8.5 8.55 2.5 4.45 10.3 0 4.45 10.3 2.5 4.45 10.35 0 4.45 10.35 2.5 8.5 10.3 0 8.5 10.3 2.5 8.5 10.35 0 8.5 10.35 2.5 3.2 13.15 0 3.2 13.15 2.5 3.2 13.2 0 3.2 13.2 2.5 4.55 13.15 0 4.55 13.15 2.5 4.55 13.2 0 4.55 13.2 2.5 4.45 13.15 0 4.45 13.15 2.5 4.45 13.2 0 4.45 13.2 2.5 8.5 13.15 0 8.5 13.15 2.5 8.5 13.2 0 8.5 13.2 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 3.4 0 -0.05 3.4 2.5 0 -0.05 0 0 -0.05 2.5 0 3.4 0 0 3.4 2.5 -0.05 3.3 0 -0.05 3.3 2.5 -0.05 5.1 0 -0.05 5.1 2.5 0 3.3 0 0 3.3 2.5 0 5.1 0 0 5.1 2.5 -0.05 5 0 -0.05 5 2.5 -0.05 8.3 0 -0.05 8.3 2.5 0 5 0 0 5 2.5 0 8.3 0 0 8.3 2.5 3.2 8.2 0 3.2 8.2 2.5 3.2 13.2 0 3.2 13.2 2.5 3.25 8.2 0 3.25 8.2 2.5 3.25 13.2 0 3.25 13.2 2.5 4.5 8.45 0 4.5 8.45 2.5 4.5 10.4 0 4.5 10.4 2.5 4.55 8.45 0 4.55 8.45 2.5 4.55 10.4 0 4.55 10.4 2.5 8.45 -0.05 0 8.45 -0.05 2.5 8.45 4 0 8.45 4 2.5 8.5 -0.05 0 8.5 -0.05 2.5 8.5 4 0 8.5 4 2.5 8.45 3.9 0 8.45 3.9 2.5 8.45 6.85 0 8.45 6.85 2.5 8.5 3.9 0 8.5 3.9 2.5 8.5 6.85 0 8.5 6.85 2.5 8.45 6.75 0 8.45 6.75 2.5 8.45 8.55 0 8.45 8.55 2.5 8.5 6.75 0 8.5 6.75 2.5 8.5 8.55 0 8.5 8.55 2.5 8.45 10.3 0 8.45 10.3 2.5 8.45 13.2 0 8.45 13.2 2.5 8.5 10.3 0 8.5 10.3 2.5 8.5 13.2 0 8.5 13.2 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102 105 107 104 108 105 104 104 107 106 106 108 104 105 111 107 109 105 108 109 111 105 107 111 106 110 108 106 106 111 110 110 109 108 111 109 110 113 115 112 116 113 112 112 115 114 114 116 112 113 119 115 117 113 116 117 119 113 115 119 114 118 116 114 114 119 118 118 117 116 119 117 118 121 123 120 124 121 120 120 123 122 122 124 120 121 127 123 125 121 124 125 127 121 123 127 122 126 124 122 122 127 126 126 125 124 127 125 126"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="clutter/coffee_table/0/visual0" content_type="model/obj" file="meshes/coffee_table_0_visual0.obj"/>
    <mesh name="clutter/coffee_table/0/visual1" content_type="model/obj" file="meshes/coffee_table_0_visual1.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_1_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_1_visual1.obj"/>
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
    <mesh name="clutter/floor_lamp/0/visual0" content_type="model/obj" file="meshes/floor_lamp_0_visual0.obj"/>
    <mesh name="clutter/floor_lamp/0/visual1" content_type="model/obj" file="meshes/floor_lamp_0_visual1.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/oven/0/visual0" content_type="model/obj" file="meshes/oven_0_visual0.obj"/>
    <mesh name="obj/oven/0/visual1" content_type="model/obj" file="meshes/oven_0_visual1.obj"/>
    <mesh name="obj/dining_table/0/visual0" content_type="model/obj" file="meshes/dining_table_1_visual0.obj"/>
    <mesh name="obj/dining_table/0/visual1" content_type="model/obj" file="meshes/dining_table_1_visual1.obj"/>
    <mesh name="obj/chair/2/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/2/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/2/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="obj/chair/3/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/3/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/3/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="clutter/washing_machine/0/visual0" content_type="model/obj" file="meshes/washing_machine_0_visual0.obj"/>
    <mesh name="clutter/washing_machine/0/visual1" content_type="model/obj" file="meshes/washing_machine_0_visual1.obj"/>
    <mesh name="clutter/washing_machine/0/visual2" content_type="model/obj" file="meshes/washing_machine_0_visual2.obj"/>
    <mesh name="clutter/cabinet/0/visual0" content_type="model/obj" file="meshes/cabinet_1_visual0.obj"/>
    <mesh name="clutter/cabinet/0/visual1" content_type="model/obj" file="meshes/cabinet_1_visual1.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/side_table/2/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/2/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/rug/0/visual0" content_type="model/obj" file="meshes/rug_1_visual0.obj"/>
    <mesh name="clutter/rug/0/visual1" content_type="model/obj" file="meshes/rug_1_visual1.obj"/>
    <mesh name="clutter/wardrobe/0/visual0" content_type="model/obj" file="meshes/wardrobe_0_visual0.obj"/>
    <mesh name="clutter/wardrobe/0/visual1" content_type="model/obj" file="meshes/wardrobe_0_visual1.obj"/>
    <mesh name="clutter/floor_lamp/1/visual0" content_type="model/obj" file="meshes/floor_lamp_0_visual0.obj"/>
    <mesh name="clutter/floor_lamp/1/visual1" content_type="model/obj" file="meshes/floor_lamp_0_visual1.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/1/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="clutter/shower/0/visual0" content_type="model/obj" file="meshes/shower_0_visual0.obj"/>
    <mesh name="clutter/shower/0/visual1" content_type="model/obj" file="meshes/shower_0_visual1.obj"/>
    <mesh name="clutter/shower/0/visual2" content_type="model/obj" file="meshes/shower_0_visual2.obj"/>
    <mesh name="obj/bed/2/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/2/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/2/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/shelf/0/visual0" content_type="model/obj" file="meshes/shelf_0_visual0.obj"/>
    <mesh name="clutter/shelf/0/visual1" content_type="model/obj" file="meshes/shelf_0_visual1.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/0/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/0/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/vase/1/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/cup/1/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/1/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/book/1/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/1/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/book/2/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/2/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/2/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/3/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/3/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/3/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/vase/2/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/cup/2/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/2/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/book/4/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/4/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/4/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="5.225 7.575 0.1" pos="4.225 6.575 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="4.275 6.625 0.025" pos="4.225 6.575 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.675 0.05 1.25" pos="1.625 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="2.65 0.05 1.25" pos="5.85 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="0.524 0.05 1.25" pos="0.474 3.35 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="0.701 0.05 1.25" pos="2.599 3.35 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.075 0.05 1.25" pos="3.275 3.95 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.075 0.05 1.25" pos="4.475 3.95 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="2.025 0.05 1.25" pos="6.475 3.95 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="1.675 0.05 1.25" pos="1.625 5.05 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="2.025 0.05 1.25" pos="6.475 6.8 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="1.675 0.05 1.25" pos="1.625 8.25 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="2.025 0.05 1.25" pos="6.475 8.5 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="2.025 0.05 1.25" pos="6.475 10.35 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.675 0.05 1.25" pos="3.875 13.15 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="2.025 0.05 1.25" pos="6.475 13.15 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 1.725 1.25" pos="0 1.675 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 0.9 1.25" pos="0 4.2 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 1.65 1.25" pos="0 6.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 0.4875 1.25" pos="3.25 0.4375 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 0.7875 1.25" pos="3.25 2.6125 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 0.35 1.25" pos="3.25 3.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 0.6 1.25" pos="3.25 4.5 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="0.05 0.5665 1.25" pos="3.25 5.5665 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 0.6335 1.25" pos="3.25 7.6665 1.25" type="box" group="3"/>
    <geom name="struct/wall/col23" size="0.05 2.5 1.25" pos="3.25 10.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col24" size="0.05 0.805 1.25" pos="4.5 4.705 1.25" type="box" group="3"/>
    <geom name="struct/wall/col25" size="0.05 0.22 1.25" pos="4.5 6.63 1.25" type="box" group="3"/>
    <geom name="struct/wall/col26" size="0.05 0.2255 1.25" pos="4.5 6.9755 1.25" type="box" group="3"/>
    <geom name="struct/wall/col27" size="0.05 0.2245 1.25" pos="4.5 8.3255 1.25" type="box" group="3"/>
    <geom name="struct/wall/col28" size="0.05 0.975 1.25" pos="4.5 9.425 1.25" type="box" group="3"/>
    <geom name="struct/wall/col29" size="0.05 0.482 1.25" pos="4.5 10.782 1.25" type="box" group="3"/>
    <geom name="struct/wall/col30" size="0.05 0.518 1.25" pos="4.5 12.682 1.25" type="box" group="3"/>
    <geom name="struct/wall/col31" size="0.05 2.025 1.25" pos="8.45 1.975 1.25" type="box" group="3"/>
    <geom name="struct/wall/col32" size="0.05 1.475 1.25" pos="8.45 5.375 1.25" type="box" group="3"/>
    <geom name="struct/wall/col33" size="0.05 0.9 1.25" pos="8.45 7.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col34" size="0.05 1.45 1.25" pos="8.45 11.75 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="2.6 1.975 0.005" pos="5.85 1.975 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-5.32907e-14 -1.73195e-14 -1.11022e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.917 0.851 0.841 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.975 1.425 0.005" pos="6.475 5.375 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-6.12843e-14 -4.9738e-14 -1.17684e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.938 0.945 0.879 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.975 0.85 0.005" pos="6.475 7.65 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-4.08562e-14 -4.79616e-14 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.728 0.805 0.753 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="1.975 1.4 0.005" pos="6.475 11.75 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-5.86198e-14 -1.04805e-13 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.916 0.91 0.814 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="1.625 1.675 0.005" pos="1.625 1.675 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room4/floor"/>
    <geom name="struct/room4/walls" pos="-9.76996e-15 -9.99201e-15 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.982 0.968 0.959 1" material="struct/room4/walls" mesh="struct/room4/walls"/>
    <geom name="struct/room5/floor" size="1.625 0.85 0.005" pos="1.625 4.2 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room5/floor"/>
    <geom name="struct/room5/walls" pos="-9.99201e-15 -2.66454e-14 -7.77156e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.708 0.709 0.73 1" material="struct/room5/walls" mesh="struct/room5/walls"/>
    <geom name="struct/room6/floor" size="1.625 1.6 0.005" pos="1.625 6.65 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room6/floor"/>
    <geom name="struct/room6/walls" pos="-7.54952e-15 -3.28626e-14 -6.21725e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.895 0.857 0.931 1" material="struct/room6/walls" mesh="struct/room6/walls"/>
    <geom name="struct/room7/floor" size="0.625 4.6 0.005" pos="3.875 8.55 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room7/floor"/>
    <geom name="struct/room7/walls" pos="-1.37668e-14 -3.37508e-14 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.788 0.832 0.858 1" material="struct/room7/walls" mesh="struct/room7/walls"/>
    <geom name="struct/exterior/walls" pos="-2.93099e-14 -3.73035e-14 -7.77156e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="4.225 6.575 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.524 0.488 0.43" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="4.225 6.575 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.524 0.488 0.43" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="6.7869 3.423 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="4.02456e-16 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.645 0.571 0.468 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="1.51788e-17 0 -2.88658e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.708 0.619 0.512 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="0 0 -2.63678e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.451 0.282 0.17 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.457 1.0234 0.26" pos="0 0 0.26" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.175 0.8434 0.158" pos="-0.282 0 0.678" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.457 0.09 0.055" pos="0 -0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.457 0.09 0.055" pos="0 0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.7869 2.1577 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/coffee_table/0/root">
        <geom name="clutter/coffee_table/0/visual0" pos="0 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.648 0.476 0.309 1" mesh="clutter/coffee_table/0/visual0"/>
        <geom name="clutter/coffee_table/0/visual1" pos="0 0 -1.02696e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.295 0.289 0.307 1" mesh="clutter/coffee_table/0/visual1"/>
        <geom name="clutter/coffee_table/0/col0" size="0.3083 0.5578 0.015" pos="0 0 0.4006" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col1" size="0.2683 0.5178 0.01" pos="0 0 0.11" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col2" size="0.0225 0.0225 0.1928" pos="-0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col3" size="0.0225 0.0225 0.1928" pos="-0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col4" size="0.0225 0.0225 0.1928" pos="0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col5" size="0.0225 0.0225 0.1928" pos="0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.4576 3.6241 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" pos="0 0 -2.77556e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.551 0.374 0.223 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.082 0.092 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.2559 0.0125" pos="0 0 0.5208" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.02 0.2441" pos="0 0 0.2641" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.18 0.01" pos="0 0 0.01" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.0724 3.6862 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/1/root">
        <geom name="clutter/side_table/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.428 0.268 0.162 1" mesh="clutter/side_table/1/visual0"/>
        <geom name="clutter/side_table/1/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.29 0.296 0.307 1" mesh="clutter/side_table/1/visual1"/>
        <geom name="clutter/side_table/1/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.85 0.2863 0" quat="0.707107 0 0 0.707107">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.787 0.636 0.441 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.059 0.058 0.069 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.098 0.108 0.146 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.0009 0.8364 0" quat="0 0 0 1">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.243 0.317 0.461 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.262 0.348 0.503 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.443 0.271 0.168 1" mesh="obj/chair/0/visual2"/>
        <geom name="obj/chair/0/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.6991 2.77 0">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.298 0.418 0.324 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.321 0.453 0.339 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.53 0.354 0.213 1" mesh="obj/chair/1/visual2"/>
        <geom name="obj/chair/1/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.525 0.275 0">
      <body name="clutter/floor_lamp/0/root">
        <geom name="clutter/floor_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.304 0.304 0.324 1" mesh="clutter/floor_lamp/0/visual0"/>
        <geom name="clutter/floor_lamp/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.844 0.803 0.72 1" mesh="clutter/floor_lamp/0/visual1"/>
        <geom name="clutter/floor_lamp/0/col0" size="0.14 0.015" pos="0 0 0.015" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/floor_lamp/0/col1" size="0.015 0.6224" pos="0 0 0.6524" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.3957 0.2977 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.877 0.838 0.767 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.177 0.372 0.165 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.7582 6.3985 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.113 0.114 0.122 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.559 0.569 0.582 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.7297 6.42 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.282 0.311 0.346 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.411 0.393 0.375 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.704 0.711 0.734 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.6245 6.409 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/oven/0/root">
        <geom name="obj/oven/0/visual0" pos="-3.98986e-17 8.47033e-21 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.715 0.719 0.76 1" mesh="obj/oven/0/visual0"/>
        <geom name="obj/oven/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.059 0.06 0.069 1" mesh="obj/oven/0/visual1"/>
        <geom name="obj/oven/0/col0" size="0.31 0.2962 0.4583" pos="-0.011 0 0.4583" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.503 5.1095 0">
      <body name="obj/dining_table/0/root">
        <geom name="obj/dining_table/0/visual0" pos="0 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.825 0.707 0.556 1" mesh="obj/dining_table/0/visual0"/>
        <geom name="obj/dining_table/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.712 0.567 0.304 1" mesh="obj/dining_table/0/visual1"/>
        <geom name="obj/dining_table/0/col0" size="0.4945 0.0325" pos="0 0 0.727" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col1" size="0.06 0.2722" pos="0 0 0.4222" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col2" size="0.28 0.075" pos="0 0 0.075" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.5994 5.1095 0">
      <body name="obj/chair/2/root">
        <geom name="obj/chair/2/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.527 0.227 0.191 1" mesh="obj/chair/2/visual0"/>
        <geom name="obj/chair/2/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.617 0.266 0.22 1" mesh="obj/chair/2/visual1"/>
        <geom name="obj/chair/2/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.77 0.593 0.421 1" mesh="obj/chair/2/visual2"/>
        <geom name="obj/chair/2/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.4066 5.1095 0" quat="0 0 0 -1">
      <body name="obj/chair/3/root">
        <geom name="obj/chair/3/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.312 0.433 0.333 1" mesh="obj/chair/3/visual0"/>
        <geom name="obj/chair/3/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.325 0.465 0.353 1" mesh="obj/chair/3/visual1"/>
        <geom name="obj/chair/3/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.323 0.22 0.136 1" mesh="obj/chair/3/visual2"/>
        <geom name="obj/chair/3/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.5645 8.1285 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/washing_machine/0/root">
        <geom name="clutter/washing_machine/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.808 0.788 0.736 1" mesh="clutter/washing_machine/0/visual0"/>
        <geom name="clutter/washing_machine/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.554 0.563 0.582 1" mesh="clutter/washing_machine/0/visual1"/>
        <geom name="clutter/washing_machine/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.798 0.806 0.828 1" mesh="clutter/washing_machine/0/visual2"/>
        <geom name="clutter/washing_machine/0/col0" size="0.2765 0.3047 0.4194" pos="-0.025 0 0.4194" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.2073 7.5683 0" quat="0 0 0 1">
      <body name="clutter/cabinet/0/root">
        <geom name="clutter/cabinet/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.972 0.958 0.902 1" mesh="clutter/cabinet/0/visual0"/>
        <geom name="clutter/cabinet/0/visual1" pos="-4.16334e-16 -6.38378e-16 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.863 0.885 0.884 1" mesh="clutter/cabinet/0/visual1"/>
        <geom name="clutter/cabinet/0/col0" size="0.1602 0.2975 0.9028" pos="-0.0125 0 0.9028" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.0934 8.12 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.645 0.659 0.677 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.212 0.213 0.219 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.298 0.297 0.316 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.368 11.75 0" quat="0 0 0 1">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.727 0.589 0.408 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.838 0.794 0.726 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.55 0.24 0.198 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.1862 10.6821 0" quat="0 0 0 -1">
      <body name="clutter/side_table/2/root">
        <geom name="clutter/side_table/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.86 0.739 0.581 1" mesh="clutter/side_table/2/visual0"/>
        <geom name="clutter/side_table/2/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.677 0.684 0.713 1" mesh="clutter/side_table/2/visual1"/>
        <geom name="clutter/side_table/2/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.368 11.75 0" quat="0 0 0 1">
      <body name="clutter/rug/0/root">
        <geom name="clutter/rug/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.627 0.559 0.455 1" mesh="clutter/rug/0/visual0"/>
        <geom name="clutter/rug/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.343 0.338 0.363 1" mesh="clutter/rug/0/visual1"/>
      </body>
    </frame>
    <frame pos="5.2476 12.7813 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/wardrobe/0/root">
        <geom name="clutter/wardrobe/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.864 0.728 0.577 1" mesh="clutter/wardrobe/0/visual0"/>
        <geom name="clutter/wardrobe/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.835 0.835 0.87 1" mesh="clutter/wardrobe/0/visual1"/>
        <geom name="clutter/wardrobe/0/col0" size="0.2912 0.5148 1.0424" pos="-0.0075 0 1.0424" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.775 10.625 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/floor_lamp/1/root">
        <geom name="clutter/floor_lamp/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.867 0.867 0.888 1" mesh="clutter/floor_lamp/1/visual0"/>
        <geom name="clutter/floor_lamp/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.887 0.841 0.765 1" mesh="clutter/floor_lamp/1/visual1"/>
        <geom name="clutter/floor_lamp/1/col0" size="0.14 0.015" pos="0 0 0.015" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/floor_lamp/1/col1" size="0.015 0.6224" pos="0 0 0.6524" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.0585 1.082 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.635 0.457 0.296 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.792 0.818 0.844 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.447 0.461 0.491 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.4132 3.6725 0">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="2.77556e-16 1.13659e-17 -1.16573e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.881 0.867 0.846 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" pos="-4.23273e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.98 0.952 0.926 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/col0" size="0.2483 0.1839 0.22" pos="0.09 0 0.22" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.0975 0.205 0.2041" pos="-0.2458 0 0.5841" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.1168 4.67 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/sink/1/root">
        <geom name="obj/sink/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.288 0.318 0.349 1" mesh="obj/sink/1/visual0"/>
        <geom name="obj/sink/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.705 0.678 0.602 1" mesh="obj/sink/1/visual1"/>
        <geom name="obj/sink/1/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.081 0.08 0.09 1" mesh="obj/sink/1/visual2"/>
        <geom name="obj/sink/1/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/1/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.7063 4.5039 0" quat="0 0 0 1">
      <body name="clutter/shower/0/root">
        <geom name="clutter/shower/0/visual0" pos="2.498e-16 2.498e-16 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.964 0.94 0.906 1" mesh="clutter/shower/0/visual0"/>
        <geom name="clutter/shower/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.685 0.762 0.814 1" mesh="clutter/shower/0/visual1"/>
        <geom name="clutter/shower/0/visual2" pos="-5.27356e-16 -1.05471e-15 -8.43769e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.753 0.768 0.78 1" mesh="clutter/shower/0/visual2"/>
        <geom name="clutter/shower/0/col0" size="0.4437 0.4461 0.9892" pos="0 0 0.9892" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.082 6.65 0">
      <body name="obj/bed/2/root">
        <geom name="obj/bed/2/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.316 0.211 0.134 1" mesh="obj/bed/2/visual0"/>
        <geom name="obj/bed/2/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.752 0.765 0.813 1" mesh="obj/bed/2/visual1"/>
        <geom name="obj/bed/2/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.369 0.373 0.393 1" mesh="obj/bed/2/visual2"/>
        <geom name="obj/bed/2/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/2/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.4738 9.77 0">
      <body name="clutter/shelf/0/root">
        <geom name="clutter/shelf/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.559 0.637 0.525 1" mesh="clutter/shelf/0/visual0"/>
        <geom name="clutter/shelf/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.549 0.365 0.22 1" mesh="clutter/shelf/0/visual1"/>
        <geom name="clutter/shelf/0/col0" size="0.1538 0.0125 0.6658" pos="0 -0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col1" size="0.1538 0.0125 0.6658" pos="0 0.4751 0.6658" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col2" size="0.1538 0.4876 0.05" pos="0 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col3" size="0.1538 0.4626 0.0125" pos="0 0 0.4897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col4" size="0.1538 0.4626 0.0125" pos="0 0 0.8918" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/shelf/0/col5" size="0.1538 0.4626 0.0125" pos="0 0 1.319" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.5777 2.2037 0.4156" quat="0.808763 0 0 0.588134">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.313 0.458 0.393 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.343 0.194 0.096 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.1124 2.2969 0.4156" quat="0.759111 0 0 0.650961">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.144 0.194 0.316 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.632 0.103 0.104 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.926 0.897 0.803 1" mesh="obj/book/0/visual2"/>
        <geom name="obj/book/0/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.8256 2.1514 0.4156" quat="0.104157 0 0 0.994561">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.608 0.254 0.2 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.191 0.387 0.266 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.4581 3.6254 0.5333" quat="0.332871 0 0 -0.942972">
      <body name="clutter/table_lamp/0/root">
        <geom name="clutter/table_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.176 0.173 0.195 1" mesh="clutter/table_lamp/0/visual0"/>
        <geom name="clutter/table_lamp/0/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.913 0.891 0.808 1" mesh="clutter/table_lamp/0/visual1"/>
        <geom name="clutter/table_lamp/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.858 0.864 0.886 1" mesh="clutter/table_lamp/0/visual2"/>
        <geom name="clutter/table_lamp/0/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/0/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.7363 6.3265 0.8879" quat="0.851661 0 0 -0.524093">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.912 0.9 0.896 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.3517 6.5129 0.8879" quat="0.433926 0 0 -0.900948">
      <body name="obj/vase/1/root">
        <geom name="obj/vase/1/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.184 0.181 0.205 1" mesh="obj/vase/1/visual0"/>
        <geom name="obj/vase/1/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.5948 5.4314 0.7595" quat="0.149187 0 0 -0.988809">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.393 0.221 0.079 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.926 0.9 0.803 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.837 0.846 0.869 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.228 10.5916 0.5462" quat="0.93951 0 0 -0.342522">
      <body name="obj/cup/1/root">
        <geom name="obj/cup/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.195 0.333 0.588 1" mesh="obj/cup/1/visual0"/>
        <geom name="obj/cup/1/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.335 0.192 0.096 1" mesh="obj/cup/1/visual1"/>
        <geom name="obj/cup/1/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.4831 9.5334 0.1" quat="-3.67321e-06 0 0 -1">
      <body name="obj/book/1/root">
        <geom name="obj/book/1/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.578 0.338 0.187 1" mesh="obj/book/1/visual0"/>
        <geom name="obj/book/1/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.995 0.952 0.876 1" mesh="obj/book/1/visual1"/>
        <geom name="obj/book/1/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.4741 9.5777 1.3315" quat="0.993017 0 0 -0.117975">
      <body name="obj/book/2/root">
        <geom name="obj/book/2/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.149 0.201 0.318 1" mesh="obj/book/2/visual0"/>
        <geom name="obj/book/2/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.291 0.163 0.096 1" mesh="obj/book/2/visual1"/>
        <geom name="obj/book/2/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.962 0.958 0.922 1" mesh="obj/book/2/visual2"/>
        <geom name="obj/book/2/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.477 10.0968 1.3315" quat="0.908319 0 0 0.418279">
      <body name="obj/book/3/root">
        <geom name="obj/book/3/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.591 0.348 0.191 1" mesh="obj/book/3/visual0"/>
        <geom name="obj/book/3/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.084 0.073 0.072 1" mesh="obj/book/3/visual1"/>
        <geom name="obj/book/3/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.982 0.97 0.877 1" mesh="obj/book/3/visual2"/>
        <geom name="obj/book/3/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.505 9.7992 0.1">
      <body name="obj/vase/2/root">
        <geom name="obj/vase/2/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.935 0.934 0.933 1" mesh="obj/vase/2/visual0"/>
        <geom name="obj/vase/2/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.49 10.1464 0.1">
      <body name="obj/cup/2/root">
        <geom name="obj/cup/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.561 0.236 0.187 1" mesh="obj/cup/2/visual0"/>
        <geom name="obj/cup/2/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.183 0.101 0.051 1" mesh="obj/cup/2/visual1"/>
        <geom name="obj/cup/2/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.4879 9.9562 0.9043">
      <body name="obj/book/4/root">
        <geom name="obj/book/4/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.536 0.328 0.178 1" mesh="obj/book/4/visual0"/>
        <geom name="obj/book/4/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.153 0.203 0.328 1" mesh="obj/book/4/visual1"/>
        <geom name="obj/book/4/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.963 0.94 0.835 1" mesh="obj/book/4/visual2"/>
        <geom name="obj/book/4/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
