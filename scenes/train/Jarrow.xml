<mujoco model="Jarrow">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.281 0.261 0.231" diffuse="0.375 0.375 0.375" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/couch/1/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/side_table/1/main"/>
    <default class="clutter/dresser/0/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="clutter/table_lamp/0/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="clutter/table_lamp/1/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/book/1/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/vase/0/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="wood_1" file="wood_1.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="wood_0" file="wood_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_1" file="tiles_1.png"/>
    <texture type="2d" colorspace="linear" name="tiles_0" file="tiles_0.png"/>
    <material name="struct/room0/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.638 0.456 0.301 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.873 0.862 0.935 1"/>
    <material name="struct/room1/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.869 0.678 0.497 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.804 0.852 0.872 1"/>
    <material name="struct/room2/floor" texture="wood_1" texuniform="true" specular="0.1" shininess="0.2" rgba="0.638 0.433 0.301 1"/>
    <material name="struct/room2/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.934 0.934 0.876 1"/>
    <material name="struct/room3/floor" texture="tiles_1" texrepeat="1.66667 1.66667" texuniform="true" specular="0.1" shininess="0.2" rgba="0.764 0.551 0.441 1"/>
    <material name="struct/room3/walls" texture="tiles_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.948 0.961 0.916 1"/>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 5.1 0 0 5.1 0 2.5 5.1 0.05 0 5.1 0.05 2.5 -0.05 3.6 0 -0.05 3.6 2.5 -0.05 3.65 0 -0.05 3.65 2.5 0.995 3.6 0 0.995 3.6 2.5 0.995 3.65 0 0.995 3.65 2.5 1.895 3.6 0 1.895 3.6 2.5 1.895 3.65 0 1.895 3.65 2.5 3.65 3.6 0 3.65 3.6 2.5 3.65 3.65 0 3.65 3.65 2.5 0.945 3.6 2.1 0.945 3.6 2.5 0.945 3.65 2.1 0.945 3.65 2.5 1.945 3.6 2.1 1.945 3.6 2.5 1.945 3.65 2.1 1.945 3.65 2.5 3.55 3.6 0 3.55 3.6 2.5 3.55 3.65 0 3.55 3.65 2.5 5.1 3.6 0 5.1 3.6 2.5 5.1 3.65 0 5.1 3.65 2.5 0 -0.05 0 0 -0.05 2.5 0 3.7 0 0 3.7 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 3.7 0 0.05 3.7 2.5 5 -0.05 0 5 -0.05 2.5 5 0.3 0 5 0.3 2.5 5.05 -0.05 0 5.05 -0.05 2.5 5.05 0.3 0 5.05 0.3 2.5 5 3.35 0 5 3.35 2.5 5 3.7 0 5 3.7 2.5 5.05 3.35 0 5.05 3.35 2.5 5.05 3.7 0 5.05 3.7 2.5" texcoord="-0.025 0 -0.025 1.25 0 0 0 1.25 2.55 0 2.55 1.25 2.575 0 2.575 1.25 1.775 0 1.775 1.25 1.8 0 1.8 1.25 2.2975 0 2.2975 1.25 2.3225 0 2.3225 1.25 2.7475 0 2.7475 1.25 2.7725 0 2.7725 1.25 3.625 0 3.625 1.25 3.65 0 3.65 1.25 2.2725 1.05 2.2725 1.25 2.2975 1.05 2.2975 1.25 2.7725 1.05 2.7725 1.25 2.7975 1.05 2.7975 1.25 3.575 0 3.575 1.25 3.6 0 3.6 1.25 4.35 0 4.35 1.25 4.375 0 4.375 1.25 -0.025 0 -0.025 1.25 1.85 0 1.85 1.25 0 0 0 1.25 1.875 0 1.875 1.25 2.475 0 2.475 1.25 2.65 0 2.65 1.25 2.5 0 2.5 1.25 2.675 0 2.675 1.25 4.175 0 4.175 1.25 4.35 0 4.35 1.25 4.2 0 4.2 1.25 4.375 0 4.375 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room1/walls" vertex="5 0 0 5 0 2.5 5 0.05 0 5 0.05 2.5 7.95 0 0 7.95 0 2.5 7.95 0.05 0 7.95 0.05 2.5 5 3.6 0 5 3.6 2.5 5 3.65 0 5 3.65 2.5 5.35 3.6 0 5.35 3.6 2.5 5.35 3.65 0 5.35 3.65 2.5 5.25 3.6 0 5.25 3.6 2.5 5.25 3.65 0 5.25 3.65 2.5 7.95 3.6 0 7.95 3.6 2.5 7.95 3.65 0 7.95 3.65 2.5 5.05 -0.05 0 5.05 -0.05 2.5 5.05 0.3 0 5.05 0.3 2.5 5.1 -0.05 0 5.1 -0.05 2.5 5.1 0.3 0 5.1 0.3 2.5 5.05 3.35 0 5.05 3.35 2.5 5.05 3.7 0 5.05 3.7 2.5 5.1 3.35 0 5.1 3.35 2.5 5.1 3.7 0 5.1 3.7 2.5 7.85 -0.05 0 7.85 -0.05 2.5 7.85 3.7 0 7.85 3.7 2.5 7.9 -0.05 0 7.9 -0.05 2.5 7.9 3.7 0 7.9 3.7 2.5" texcoord="2.5 0 2.5 1.25 2.525 0 2.525 1.25 3.975 0 3.975 1.25 4 0 4 1.25 4.3 0 4.3 1.25 4.325 0 4.325 1.25 4.475 0 4.475 1.25 4.5 0 4.5 1.25 4.425 0 4.425 1.25 4.45 0 4.45 1.25 5.775 0 5.775 1.25 5.8 0 5.8 1.25 2.5 0 2.5 1.25 2.675 0 2.675 1.25 2.525 0 2.525 1.25 2.7 0 2.7 1.25 4.2 0 4.2 1.25 4.375 0 4.375 1.25 4.225 0 4.225 1.25 4.4 0 4.4 1.25 3.9 0 3.9 1.25 5.775 0 5.775 1.25 3.925 0 3.925 1.25 5.8 0 5.8 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="-0.05 3.65 0 -0.05 3.65 2.5 -0.05 3.7 0 -0.05 3.7 2.5 0.995 3.65 0 0.995 3.65 2.5 0.995 3.7 0 0.995 3.7 2.5 1.895 3.65 0 1.895 3.65 2.5 1.895 3.7 0 1.895 3.7 2.5 3.65 3.65 0 3.65 3.65 2.5 3.65 3.7 0 3.65 3.7 2.5 0.945 3.65 2.1 0.945 3.65 2.5 0.945 3.7 2.1 0.945 3.7 2.5 1.945 3.65 2.1 1.945 3.65 2.5 1.945 3.7 2.1 1.945 3.7 2.5 -0.05 6.95 0 -0.05 6.95 2.5 -0.05 7 0 -0.05 7 2.5 3.65 6.95 0 3.65 6.95 2.5 3.65 7 0 3.65 7 2.5 0 3.6 0 0 3.6 2.5 0 7.05 0 0 7.05 2.5 0.05 3.6 0 0.05 3.6 2.5 0.05 7.05 0 0.05 7.05 2.5 3.55 3.6 0 3.55 3.6 2.5 3.55 5.289 0 3.55 5.289 2.5 3.6 3.6 0 3.6 3.6 2.5 3.6 5.289 0 3.6 5.289 2.5 3.55 6.189 0 3.55 6.189 2.5 3.55 7.05 0 3.55 7.05 2.5 3.6 6.189 0 3.6 6.189 2.5 3.6 7.05 0 3.6 7.05 2.5 3.55 5.239 2.1 3.55 5.239 2.5 3.55 6.239 2.1 3.55 6.239 2.5 3.6 5.239 2.1 3.6 5.239 2.5 3.6 6.239 2.1 3.6 6.239 2.5" texcoord="1.8 0 1.8 1.25 1.825 0 1.825 1.25 2.3225 0 2.3225 1.25 2.3475 0 2.3475 1.25 2.7725 0 2.7725 1.25 2.7975 0 2.7975 1.25 3.65 0 3.65 1.25 3.675 0 3.675 1.25 2.2975 1.05 2.2975 1.25 2.3225 1.05 2.3225 1.25 2.7975 1.05 2.7975 1.25 2.8225 1.05 2.8225 1.25 3.45 0 3.45 1.25 3.475 0 3.475 1.25 5.3 0 5.3 1.25 5.325 0 5.325 1.25 1.8 0 1.8 1.25 3.525 0 3.525 1.25 1.825 0 1.825 1.25 3.55 0 3.55 1.25 3.575 0 3.575 1.25 4.4195 0 4.4195 1.25 3.6 0 3.6 1.25 4.4445 0 4.4445 1.25 4.8695 0 4.8695 1.25 5.3 0 5.3 1.25 4.8945 0 4.8945 1.25 5.325 0 5.325 1.25 4.3945 1.05 4.3945 1.25 4.8945 1.05 4.8945 1.25 4.4195 1.05 4.4195 1.25 4.9195 1.05 4.9195 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room3/walls" vertex="3.55 3.65 0 3.55 3.65 2.5 3.55 3.7 0 3.55 3.7 2.5 5.1 3.65 0 5.1 3.65 2.5 5.1 3.7 0 5.1 3.7 2.5 5 3.65 0 5 3.65 2.5 5 3.7 0 5 3.7 2.5 5.35 3.65 0 5.35 3.65 2.5 5.35 3.7 0 5.35 3.7 2.5 3.55 6.95 0 3.55 6.95 2.5 3.55 7 0 3.55 7 2.5 5.35 6.95 0 5.35 6.95 2.5 5.35 7 0 5.35 7 2.5 3.6 3.6 0 3.6 3.6 2.5 3.6 5.289 0 3.6 5.289 2.5 3.65 3.6 0 3.65 3.6 2.5 3.65 5.289 0 3.65 5.289 2.5 3.6 6.189 0 3.6 6.189 2.5 3.6 7.05 0 3.6 7.05 2.5 3.65 6.189 0 3.65 6.189 2.5 3.65 7.05 0 3.65 7.05 2.5 3.6 5.239 2.1 3.6 5.239 2.5 3.6 6.239 2.1 3.6 6.239 2.5 3.65 5.239 2.1 3.65 5.239 2.5 3.65 6.239 2.1 3.65 6.239 2.5 5.25 3.6 0 5.25 3.6 2.5 5.25 7.05 0 5.25 7.05 2.5 5.3 3.6 0 5.3 3.6 2.5 5.3 7.05 0 5.3 7.05 2.5" texcoord="6 0 6 2.0833 6.0417 0 6.0417 2.0833 7.2917 0 7.2917 2.0833 7.3333 0 7.3333 2.0833 7.2083 0 7.2083 2.0833 7.25 0 7.25 2.0833 7.5 0 7.5 2.0833 7.5417 0 7.5417 2.0833 8.75 0 8.75 2.0833 8.7917 0 8.7917 2.0833 10.25 0 10.25 2.0833 10.2917 0 10.2917 2.0833 6 0 6 2.0833 7.4075 0 7.4075 2.0833 6.0417 0 6.0417 2.0833 7.4492 0 7.4492 2.0833 8.1575 0 8.1575 2.0833 8.875 0 8.875 2.0833 8.1992 0 8.1992 2.0833 8.9167 0 8.9167 2.0833 7.3658 1.75 7.3658 2.0833 8.1992 1.75 8.1992 2.0833 7.4075 1.75 7.4075 2.0833 8.2408 1.75 8.2408 2.0833 7.375 0 7.375 2.0833 10.25 0 10.25 2.0833 7.4167 0 7.4167 2.0833 10.2917 0 10.2917 2.0833" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 5.1 -0.05 0 5.1 -0.05 2.5 5.1 0 0 5.1 0 2.5 5 -0.05 0 5 -0.05 2.5 5 0 0 5 0 2.5 7.95 -0.05 0 7.95 -0.05 2.5 7.95 0 0 7.95 0 2.5 5.25 3.65 0 5.25 3.65 2.5 5.25 3.7 0 5.25 3.7 2.5 7.95 3.65 0 7.95 3.65 2.5 7.95 3.7 0 7.95 3.7 2.5 -0.05 7 0 -0.05 7 2.5 -0.05 7.05 0 -0.05 7.05 2.5 3.65 7 0 3.65 7 2.5 3.65 7.05 0 3.65 7.05 2.5 3.55 7 0 3.55 7 2.5 3.55 7.05 0 3.55 7.05 2.5 5.35 7 0 5.35 7 2.5 5.35 7.05 0 5.35 7.05 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 3.7 0 -0.05 3.7 2.5 0 -0.05 0 0 -0.05 2.5 0 3.7 0 0 3.7 2.5 -0.05 3.6 0 -0.05 3.6 2.5 -0.05 7.05 0 -0.05 7.05 2.5 0 3.6 0 0 3.6 2.5 0 7.05 0 0 7.05 2.5 5.3 3.6 0 5.3 3.6 2.5 5.3 7.05 0 5.3 7.05 2.5 5.35 3.6 0 5.35 3.6 2.5 5.35 7.05 0 5.35 7.05 2.5 7.9 -0.05 0 7.9 -0.05 2.5 7.9 3.7 0 7.9 3.7 2.5 7.95 -0.05 0 7.95 -0.05 2.5 7.95 3.7 0 7.95 3.7 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_1_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="obj/couch/1/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/1/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/1/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/side_table/1/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/1/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/dresser/0/visual0" content_type="model/obj" file="meshes/dresser_0_visual0.obj"/>
    <mesh name="clutter/dresser/0/visual1" content_type="model/obj" file="meshes/dresser_0_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/0/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/0/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="clutter/table_lamp/1/visual0" content_type="model/obj" file="meshes/table_lamp_0_visual0.obj"/>
    <mesh name="clutter/table_lamp/1/visual1" content_type="model/obj" file="meshes/table_lamp_0_visual1.obj"/>
    <mesh name="clutter/table_lamp/1/visual2" content_type="model/obj" file="meshes/table_lamp_0_visual2.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/0/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/1/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/1/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_2_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_2_visual1.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="4.95 4.5 0.1" pos="3.95 3.5 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="4 3.55 0.025" pos="3.95 3.5 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="2.575 0.05 1.25" pos="2.525 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.475 0.05 1.25" pos="6.475 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="0.5225 0.05 1.25" pos="0.4725 3.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="0.8775 0.05 1.25" pos="2.7725 3.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.775 0.05 1.25" pos="4.325 3.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.175 0.05 1.25" pos="5.175 3.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="1.35 0.05 1.25" pos="6.6 3.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="1.85 0.05 1.25" pos="1.8 7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.9 0.05 1.25" pos="4.45 7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.05 1.875 1.25" pos="0 1.825 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.05 1.725 1.25" pos="0 5.325 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.05 0.8445 1.25" pos="3.6 4.4445 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 0.4305 1.25" pos="3.6 6.6195 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 0.175 1.25" pos="5.05 0.125 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 0.175 1.25" pos="5.05 3.525 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 1.725 1.25" pos="5.3 5.325 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 1.875 1.25" pos="7.9 1.825 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="2.525 1.825 0.005" pos="2.525 1.825 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-1.86517e-14 -1.59872e-14 -1.11022e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.873 0.862 0.935 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.425 1.825 0.005" pos="6.475 1.825 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-3.55271e-14 -9.76996e-15 -6.66134e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.804 0.852 0.872 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.8 1.675 0.005" pos="1.8 5.325 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-1.77636e-14 -5.50671e-14 -1.31006e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.934 0.934 0.876 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="0.85 1.675 0.005" pos="4.45 5.325 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-1.15463e-14 -1.42109e-14 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.948 0.961 0.916 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/exterior/walls" pos="-2.75335e-14 -2.53131e-14 -9.99201e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="3.95 3.5 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.474 0.44 0.388" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="3.95 3.5 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.474 0.44 0.388" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="0.527 1.2448 0">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="4.02456e-16 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.533 0.438 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="1.51788e-17 0 -2.88658e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.771 0.666 0.546 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="0 0 -2.63678e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.342 0.229 0.146 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.457 1.0234 0.26" pos="0 0 0.26" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.175 0.8434 0.158" pos="-0.282 0 0.678" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.457 0.09 0.055" pos="0 -0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.457 0.09 0.055" pos="0 0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.3259 2.5741 0">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" pos="0 0 -2.77556e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.648 0.482 0.307 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.868 0.86 0.885 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.2559 0.0125" pos="0 0 0.5208" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.02 0.2441" pos="0 0 0.2641" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.18 0.01" pos="0 0 0.01" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.3043 0.2863 0" quat="0.707107 0 0 0.707107">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.842 0.724 0.571 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.062 0.062 0.072 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.066 0.077 0.094 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.8552 3.1525 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/couch/1/root">
        <geom name="obj/couch/1/visual0" pos="3.05311e-16 0 -2.16493e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.709 0.641 0.557 1" mesh="obj/couch/1/visual0"/>
        <geom name="obj/couch/1/visual1" pos="-1.94289e-16 0 -3.21965e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.609 0.543 0.446 1" mesh="obj/couch/1/visual1"/>
        <geom name="obj/couch/1/visual2" pos="4.26205e-18 0 -4.02456e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.727 0.577 0.311 1" mesh="obj/couch/1/visual2"/>
        <geom name="obj/couch/1/col0" size="0.4275 0.7364 0.265" pos="0 0 0.265" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col1" size="0.09 0.5764 0.1447" pos="-0.3375 0 0.6747" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col2" size="0.4275 0.08 0.055" pos="0 -0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col3" size="0.4275 0.08 0.055" pos="0 0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.4985 1.2595 0" quat="0 0 0 1">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.877 0.843 0.796 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.531 0.537 0.554 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.52 2.231 0" quat="0 0 0 1">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.959 0.924 0.88 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.207 0.203 0.213 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.708 0.552 0.307 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.8 5.918 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.856 0.736 0.583 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.782 0.797 0.834 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.529 0.231 0.191 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.7321 6.7362 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/side_table/1/root">
        <geom name="clutter/side_table/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.54 0.36 0.218 1" mesh="clutter/side_table/1/visual0"/>
        <geom name="clutter/side_table/1/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.078 0.078 0.089 1" mesh="clutter/side_table/1/visual1"/>
        <geom name="clutter/side_table/1/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2962 4.7472 0">
      <body name="clutter/dresser/0/root">
        <geom name="clutter/dresser/0/visual0" pos="-2.77556e-17 -1.15805e-23 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.794 0.69 0.538 1" mesh="clutter/dresser/0/visual0"/>
        <geom name="clutter/dresser/0/visual1" pos="-5.82867e-16 0 -1.27676e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.678 0.69 0.705 1" mesh="clutter/dresser/0/visual1"/>
        <geom name="clutter/dresser/0/col0" size="0.2137 0.5157 0.4409" pos="-0.0125 0 0.4409" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.9262 6.4222 0" quat="0 0 0 1">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.955 0.952 0.901 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.825 0.76 0.641 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.684 0.697 0.715 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.92 4.9204 0" quat="0 0 0 1">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.586 0.618 0.624 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.406 0.395 0.369 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.297 0.298 0.319 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.8538 6.7462 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.298 0.44 0.372 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.308 0.51 0.22 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2929 2.5607 0.5333" quat="0.727037 0 0 -0.686598">
      <body name="clutter/table_lamp/0/root">
        <geom name="clutter/table_lamp/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.186 0.182 0.203 1" mesh="clutter/table_lamp/0/visual0"/>
        <geom name="clutter/table_lamp/0/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.777 0.795 0.832 1" mesh="clutter/table_lamp/0/visual1"/>
        <geom name="clutter/table_lamp/0/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.81 0.827 0.843 1" mesh="clutter/table_lamp/0/visual2"/>
        <geom name="clutter/table_lamp/0/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/0/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.7389 1.8059 0.8879" quat="0.758916 0 0 -0.651189">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.733 0.783 0.824 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.969 0.939 0.907 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.783 0.801 0.804 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.7312 6.7344 0.5462" quat="0.99226 0 0 -0.124179">
      <body name="clutter/table_lamp/1/root">
        <geom name="clutter/table_lamp/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.833 0.808 0.745 1" mesh="clutter/table_lamp/1/visual0"/>
        <geom name="clutter/table_lamp/1/visual1" pos="0 0 -1.77636e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.967 0.958 0.907 1" mesh="clutter/table_lamp/1/visual1"/>
        <geom name="clutter/table_lamp/1/visual2" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.815 0.845 0.865 1" mesh="clutter/table_lamp/1/visual2"/>
        <geom name="clutter/table_lamp/1/col0" size="0.075 0.11" pos="0 0 0.11" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/table_lamp/1/col1" size="0.1 0.09" pos="0 0 0.3412" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.6701 6.731 0.1" quat="0.707105 0 0 0.707108">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.522 0.314 0.172 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.08 0.071 0.071 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.977 0.976 0.955 1" mesh="obj/book/0/visual2"/>
        <geom name="obj/book/0/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2886 4.6838 0.8817" quat="0.571593 0 0 -0.820537">
      <body name="obj/book/1/root">
        <geom name="obj/book/1/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.318 0.181 0.107 1" mesh="obj/book/1/visual0"/>
        <geom name="obj/book/1/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.915 0.91 0.872 1" mesh="obj/book/1/visual1"/>
        <geom name="obj/book/1/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.3432 5.0914 0.8817" quat="0.19945 0 0 -0.979908">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.828 0.818 0.726 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.204 0.412 0.289 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.0703 0.0667" pos="-0.0013 -0.0008 0.0667" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.055 0.1153" pos="-0.0013 -0.0008 0.2486" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2111 4.4425 0.8817" quat="0.873962 0 0 0.485994">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.682 0.364 0.235 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
