<mujoco model="Ilford">
  <compiler angle="radian" meshdir="../../assets/furniture" texturedir="../../assets/textures"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.285 0.285 0.285" diffuse="0.362 0.362 0.362" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="clutter/coffee_table/0/main"/>
    <default class="clutter/side_table/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="clutter/wardrobe/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/bed/1/main"/>
    <default class="clutter/side_table/1/main"/>
    <default class="clutter/side_table/2/main"/>
    <default class="clutter/rug/0/main"/>
    <default class="clutter/dresser/0/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/book/1/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="obj/vase/0/main"/>
  </default>

  <asset>
    <texture type="2d" colorspace="linear" name="wood_0" file="wood_0.png"/>
    <texture type="2d" colorspace="linear" name="plaster_0" file="plaster_0.png"/>
    <texture type="2d" colorspace="linear" name="tiles_0" file="tiles_0.png"/>
    <texture type="2d" colorspace="linear" name="carpet_0" file="carpet_0.png"/>
    <material name="struct/room0/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.771 0.742 0.683 1"/>
    <material name="struct/room0/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.883 0.85 0.829 1"/>
    <material name="struct/room1/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.88 0.654 0.492 1"/>
    <material name="struct/room1/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.812 0.843 0.849 1"/>
    <material name="struct/room2/floor" texture="tiles_0" texrepeat="0.833333 0.833333" texuniform="true" specular="0.1" shininess="0.2" rgba="0.894 0.83 0.73 1"/>
    <material name="struct/room2/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.949 0.924 0.891 1"/>
    <material name="struct/room3/floor" texture="wood_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.596 0.456 0.296 1"/>
    <material name="struct/room3/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.959 0.972 0.964 1"/>
    <material name="struct/room4/floor" texture="carpet_0" texrepeat="2 2" texuniform="true" specular="0.1" shininess="0.2" rgba="0.394 0.359 0.397 1"/>
    <material name="struct/room4/walls" texture="plaster_0" texuniform="true" specular="0.1" shininess="0.2" rgba="0.939 0.883 0.816 1"/>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 3.25 0 0 3.25 0 2.5 3.25 0.05 0 3.25 0.05 2.5 -0.05 4.95 0 -0.05 4.95 2.5 -0.05 5 0 -0.05 5 2.5 0.376 4.95 0 0.376 4.95 2.5 0.376 5 0 0.376 5 2.5 1.276 4.95 0 1.276 4.95 2.5 1.276 5 0 1.276 5 2.5 1.75 4.95 0 1.75 4.95 2.5 1.75 5 0 1.75 5 2.5 0.326 4.95 2.1 0.326 4.95 2.5 0.326 5 2.1 0.326 5 2.5 1.326 4.95 2.1 1.326 4.95 2.5 1.326 5 2.1 1.326 5 2.5 1.65 4.95 0 1.65 4.95 2.5 1.65 5 0 1.65 5 2.5 2 4.95 0 2 4.95 2.5 2 5 0 2 5 2.5 2.9 4.95 0 2.9 4.95 2.5 2.9 5 0 2.9 5 2.5 3.25 4.95 0 3.25 4.95 2.5 3.25 5 0 3.25 5 2.5 1.95 4.95 2.1 1.95 4.95 2.5 1.95 5 2.1 1.95 5 2.5 2.95 4.95 2.1 2.95 4.95 2.5 2.95 5 2.1 2.95 5 2.5 0 -0.05 0 0 -0.05 2.5 0 5.05 0 0 5.05 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 5.05 0 0.05 5.05 2.5 3.15 -0.05 0 3.15 -0.05 2.5 3.15 0.3 0 3.15 0.3 2.5 3.2 -0.05 0 3.2 -0.05 2.5 3.2 0.3 0 3.2 0.3 2.5 3.15 4.7 0 3.15 4.7 2.5 3.15 5.05 0 3.15 5.05 2.5 3.2 4.7 0 3.2 4.7 2.5 3.2 5.05 0 3.2 5.05 2.5" texcoord="-0.025 0 -0.025 1.25 0 0 0 1.25 1.625 0 1.625 1.25 1.65 0 1.65 1.25 2.45 0 2.45 1.25 2.475 0 2.475 1.25 2.663 0 2.663 1.25 2.688 0 2.688 1.25 3.113 0 3.113 1.25 3.138 0 3.138 1.25 3.35 0 3.35 1.25 3.375 0 3.375 1.25 2.638 1.05 2.638 1.25 2.663 1.05 2.663 1.25 3.138 1.05 3.138 1.25 3.163 1.05 3.163 1.25 3.3 0 3.3 1.25 3.325 0 3.325 1.25 3.475 0 3.475 1.25 3.5 0 3.5 1.25 3.925 0 3.925 1.25 3.95 0 3.95 1.25 4.1 0 4.1 1.25 4.125 0 4.125 1.25 3.45 1.05 3.45 1.25 3.475 1.05 3.475 1.25 3.95 1.05 3.95 1.25 3.975 1.05 3.975 1.25 -0.025 0 -0.025 1.25 2.525 0 2.525 1.25 0 0 0 1.25 2.55 0 2.55 1.25 1.55 0 1.55 1.25 1.725 0 1.725 1.25 1.575 0 1.575 1.25 1.75 0 1.75 1.25 3.925 0 3.925 1.25 4.1 0 4.1 1.25 3.95 0 3.95 1.25 4.125 0 4.125 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78"/>
    <mesh name="struct/room1/walls" vertex="3.15 0 0 3.15 0 2.5 3.15 0.05 0 3.15 0.05 2.5 5.65 0 0 5.65 0 2.5 5.65 0.05 0 5.65 0.05 2.5 3.15 4.95 0 3.15 4.95 2.5 3.15 5 0 3.15 5 2.5 4.55 4.95 0 4.55 4.95 2.5 4.55 5 0 4.55 5 2.5 4.45 4.95 0 4.45 4.95 2.5 4.45 5 0 4.45 5 2.5 5.65 4.95 0 5.65 4.95 2.5 5.65 5 0 5.65 5 2.5 3.2 -0.05 0 3.2 -0.05 2.5 3.2 0.3 0 3.2 0.3 2.5 3.25 -0.05 0 3.25 -0.05 2.5 3.25 0.3 0 3.25 0.3 2.5 3.2 4.7 0 3.2 4.7 2.5 3.2 5.05 0 3.2 5.05 2.5 3.25 4.7 0 3.25 4.7 2.5 3.25 5.05 0 3.25 5.05 2.5 5.55 -0.05 0 5.55 -0.05 2.5 5.55 5.05 0 5.55 5.05 2.5 5.6 -0.05 0 5.6 -0.05 2.5 5.6 5.05 0 5.6 5.05 2.5" texcoord="1.575 0 1.575 1.25 1.6 0 1.6 1.25 2.825 0 2.825 1.25 2.85 0 2.85 1.25 4.05 0 4.05 1.25 4.075 0 4.075 1.25 4.75 0 4.75 1.25 4.775 0 4.775 1.25 4.7 0 4.7 1.25 4.725 0 4.725 1.25 5.3 0 5.3 1.25 5.325 0 5.325 1.25 1.575 0 1.575 1.25 1.75 0 1.75 1.25 1.6 0 1.6 1.25 1.775 0 1.775 1.25 3.95 0 3.95 1.25 4.125 0 4.125 1.25 3.975 0 3.975 1.25 4.15 0 4.15 1.25 2.75 0 2.75 1.25 5.3 0 5.3 1.25 2.775 0 2.775 1.25 5.325 0 5.325 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="-0.05 5 0 -0.05 5 2.5 -0.05 5.05 0 -0.05 5.05 2.5 0.376 5 0 0.376 5 2.5 0.376 5.05 0 0.376 5.05 2.5 1.276 5 0 1.276 5 2.5 1.276 5.05 0 1.276 5.05 2.5 1.75 5 0 1.75 5 2.5 1.75 5.05 0 1.75 5.05 2.5 0.326 5 2.1 0.326 5 2.5 0.326 5.05 2.1 0.326 5.05 2.5 1.326 5 2.1 1.326 5 2.5 1.326 5.05 2.1 1.326 5.05 2.5 -0.05 8.95 0 -0.05 8.95 2.5 -0.05 9 0 -0.05 9 2.5 1.75 8.95 0 1.75 8.95 2.5 1.75 9 0 1.75 9 2.5 0 4.95 0 0 4.95 2.5 0 9.05 0 0 9.05 2.5 0.05 4.95 0 0.05 4.95 2.5 0.05 9.05 0 0.05 9.05 2.5 1.65 4.95 0 1.65 4.95 2.5 1.65 9.05 0 1.65 9.05 2.5 1.7 4.95 0 1.7 4.95 2.5 1.7 9.05 0 1.7 9.05 2.5" texcoord="2.475 0 2.475 1.25 2.5 0 2.5 1.25 2.688 0 2.688 1.25 2.713 0 2.713 1.25 3.138 0 3.138 1.25 3.163 0 3.163 1.25 3.375 0 3.375 1.25 3.4 0 3.4 1.25 2.663 1.05 2.663 1.25 2.688 1.05 2.688 1.25 3.163 1.05 3.163 1.25 3.188 1.05 3.188 1.25 4.45 0 4.45 1.25 4.475 0 4.475 1.25 5.35 0 5.35 1.25 5.375 0 5.375 1.25 2.475 0 2.475 1.25 4.525 0 4.525 1.25 2.5 0 2.5 1.25 4.55 0 4.55 1.25 3.3 0 3.3 1.25 5.35 0 5.35 1.25 3.325 0 3.325 1.25 5.375 0 5.375 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="1.65 5 0 1.65 5 2.5 1.65 5.05 0 1.65 5.05 2.5 2 5 0 2 5 2.5 2 5.05 0 2 5.05 2.5 2.9 5 0 2.9 5 2.5 2.9 5.05 0 2.9 5.05 2.5 3.25 5 0 3.25 5 2.5 3.25 5.05 0 3.25 5.05 2.5 1.95 5 2.1 1.95 5 2.5 1.95 5.05 2.1 1.95 5.05 2.5 2.95 5 2.1 2.95 5 2.5 2.95 5.05 2.1 2.95 5.05 2.5 3.15 5 0 3.15 5 2.5 3.15 5.05 0 3.15 5.05 2.5 4.55 5 0 4.55 5 2.5 4.55 5.05 0 4.55 5.05 2.5 1.65 8.95 0 1.65 8.95 2.5 1.65 9 0 1.65 9 2.5 4.55 8.95 0 4.55 8.95 2.5 4.55 9 0 4.55 9 2.5 1.7 4.95 0 1.7 4.95 2.5 1.7 9.05 0 1.7 9.05 2.5 1.75 4.95 0 1.75 4.95 2.5 1.75 9.05 0 1.75 9.05 2.5 4.45 4.95 0 4.45 4.95 2.5 4.45 7.567 0 4.45 7.567 2.5 4.5 4.95 0 4.5 4.95 2.5 4.5 7.567 0 4.5 7.567 2.5 4.45 8.467 0 4.45 8.467 2.5 4.45 9.05 0 4.45 9.05 2.5 4.5 8.467 0 4.5 8.467 2.5 4.5 9.05 0 4.5 9.05 2.5 4.45 7.517 2.1 4.45 7.517 2.5 4.45 8.517 2.1 4.45 8.517 2.5 4.5 7.517 2.1 4.5 7.517 2.5 4.5 8.517 2.1 4.5 8.517 2.5" texcoord="3.325 0 3.325 1.25 3.35 0 3.35 1.25 3.5 0 3.5 1.25 3.525 0 3.525 1.25 3.95 0 3.95 1.25 3.975 0 3.975 1.25 4.125 0 4.125 1.25 4.15 0 4.15 1.25 3.475 1.05 3.475 1.25 3.5 1.05 3.5 1.25 3.975 1.05 3.975 1.25 4 1.05 4 1.25 4.075 0 4.075 1.25 4.1 0 4.1 1.25 4.775 0 4.775 1.25 4.8 0 4.8 1.25 5.3 0 5.3 1.25 5.325 0 5.325 1.25 6.75 0 6.75 1.25 6.775 0 6.775 1.25 3.325 0 3.325 1.25 5.375 0 5.375 1.25 3.35 0 3.35 1.25 5.4 0 5.4 1.25 4.7 0 4.7 1.25 6.0085 0 6.0085 1.25 4.725 0 4.725 1.25 6.0335 0 6.0335 1.25 6.4585 0 6.4585 1.25 6.75 0 6.75 1.25 6.4835 0 6.4835 1.25 6.775 0 6.775 1.25 5.9835 1.05 5.9835 1.25 6.4835 1.05 6.4835 1.25 6.0085 1.05 6.0085 1.25 6.5085 1.05 6.5085 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="struct/room4/walls" vertex="4.45 5 0 4.45 5 2.5 4.45 5.05 0 4.45 5.05 2.5 5.65 5 0 5.65 5 2.5 5.65 5.05 0 5.65 5.05 2.5 5.55 5 0 5.55 5 2.5 5.55 5.05 0 5.55 5.05 2.5 7.35 5 0 7.35 5 2.5 7.35 5.05 0 7.35 5.05 2.5 4.45 8.95 0 4.45 8.95 2.5 4.45 9 0 4.45 9 2.5 7.35 8.95 0 7.35 8.95 2.5 7.35 9 0 7.35 9 2.5 4.5 4.95 0 4.5 4.95 2.5 4.5 7.567 0 4.5 7.567 2.5 4.55 4.95 0 4.55 4.95 2.5 4.55 7.567 0 4.55 7.567 2.5 4.5 8.467 0 4.5 8.467 2.5 4.5 9.05 0 4.5 9.05 2.5 4.55 8.467 0 4.55 8.467 2.5 4.55 9.05 0 4.55 9.05 2.5 4.5 7.517 2.1 4.5 7.517 2.5 4.5 8.517 2.1 4.5 8.517 2.5 4.55 7.517 2.1 4.55 7.517 2.5 4.55 8.517 2.1 4.55 8.517 2.5 7.25 4.95 0 7.25 4.95 2.5 7.25 9.05 0 7.25 9.05 2.5 7.3 4.95 0 7.3 4.95 2.5 7.3 9.05 0 7.3 9.05 2.5" texcoord="4.725 0 4.725 1.25 4.75 0 4.75 1.25 5.325 0 5.325 1.25 5.35 0 5.35 1.25 5.275 0 5.275 1.25 5.3 0 5.3 1.25 6.175 0 6.175 1.25 6.2 0 6.2 1.25 6.7 0 6.7 1.25 6.725 0 6.725 1.25 8.15 0 8.15 1.25 8.175 0 8.175 1.25 4.725 0 4.725 1.25 6.0335 0 6.0335 1.25 4.75 0 4.75 1.25 6.0585 0 6.0585 1.25 6.4835 0 6.4835 1.25 6.775 0 6.775 1.25 6.5085 0 6.5085 1.25 6.8 0 6.8 1.25 6.0085 1.05 6.0085 1.25 6.5085 1.05 6.5085 1.25 6.0335 1.05 6.0335 1.25 6.5335 1.05 6.5335 1.25 6.1 0 6.1 1.25 8.15 0 8.15 1.25 6.125 0 6.125 1.25 8.175 0 8.175 1.25" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 3.25 -0.05 0 3.25 -0.05 2.5 3.25 0 0 3.25 0 2.5 3.15 -0.05 0 3.15 -0.05 2.5 3.15 0 0 3.15 0 2.5 5.65 -0.05 0 5.65 -0.05 2.5 5.65 0 0 5.65 0 2.5 5.55 4.95 0 5.55 4.95 2.5 5.55 5 0 5.55 5 2.5 7.35 4.95 0 7.35 4.95 2.5 7.35 5 0 7.35 5 2.5 -0.05 9 0 -0.05 9 2.5 -0.05 9.05 0 -0.05 9.05 2.5 1.75 9 0 1.75 9 2.5 1.75 9.05 0 1.75 9.05 2.5 1.65 9 0 1.65 9 2.5 1.65 9.05 0 1.65 9.05 2.5 4.55 9 0 4.55 9 2.5 4.55 9.05 0 4.55 9.05 2.5 4.45 9 0 4.45 9 2.5 4.45 9.05 0 4.45 9.05 2.5 7.35 9 0 7.35 9 2.5 7.35 9.05 0 7.35 9.05 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 5.05 0 -0.05 5.05 2.5 0 -0.05 0 0 -0.05 2.5 0 5.05 0 0 5.05 2.5 -0.05 4.95 0 -0.05 4.95 2.5 -0.05 9.05 0 -0.05 9.05 2.5 0 4.95 0 0 4.95 2.5 0 9.05 0 0 9.05 2.5 5.6 -0.05 0 5.6 -0.05 2.5 5.6 5.05 0 5.6 5.05 2.5 5.65 -0.05 0 5.65 -0.05 2.5 5.65 5.05 0 5.65 5.05 2.5 7.3 4.95 0 7.3 4.95 2.5 7.3 9.05 0 7.3 9.05 2.5 7.35 4.95 0 7.35 4.95 2.5 7.35 9.05 0 7.35 9.05 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="clutter/coffee_table/0/visual0" content_type="model/obj" file="meshes/coffee_table_0_visual0.obj"/>
    <mesh name="clutter/coffee_table/0/visual1" content_type="model/obj" file="meshes/coffee_table_0_visual1.obj"/>
    <mesh name="clutter/side_table/0/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/0/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="clutter/wardrobe/0/visual0" content_type="model/obj" file="meshes/wardrobe_0_visual0.obj"/>
    <mesh name="clutter/wardrobe/0/visual1" content_type="model/obj" file="meshes/wardrobe_0_visual1.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="clutter/side_table/1/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/1/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/side_table/2/visual0" content_type="model/obj" file="meshes/side_table_0_visual0.obj"/>
    <mesh name="clutter/side_table/2/visual1" content_type="model/obj" file="meshes/side_table_0_visual1.obj"/>
    <mesh name="clutter/rug/0/visual0" content_type="model/obj" file="meshes/rug_0_visual0.obj"/>
    <mesh name="clutter/rug/0/visual1" content_type="model/obj" file="meshes/rug_0_visual1.obj"/>
    <mesh name="clutter/dresser/0/visual0" content_type="model/obj" file="meshes/dresser_0_visual0.obj"/>
    <mesh name="clutter/dresser/0/visual1" content_type="model/obj" file="meshes/dresser_0_visual1.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_1_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_1_visual1.obj"/>
    <mesh name="obj/book/0/visual2" content_type="model/obj" file="meshes/book_1_visual2.obj"/>
    <mesh name="obj/book/1/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/1/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="4.65 5.5 0.1" pos="3.65 4.5 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="3.7 4.55 0.025" pos="3.65 4.5 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.65 0.05 1.25" pos="1.6 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.25 0.05 1.25" pos="4.4 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="0.213 0.05 1.25" pos="0.163 5 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="0.237 0.05 1.25" pos="1.513 5 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.175 0.05 1.25" pos="1.825 5 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.175 0.05 1.25" pos="3.075 5 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.7 0.05 1.25" pos="3.85 5 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.6 0.05 1.25" pos="5.05 5 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.9 0.05 1.25" pos="6.45 5 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.9 0.05 1.25" pos="0.85 9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="1.45 0.05 1.25" pos="3.1 9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="1.45 0.05 1.25" pos="5.9 9 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 2.55 1.25" pos="0 2.5 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 2.05 1.25" pos="0 7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 2.05 1.25" pos="1.7 7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 0.175 1.25" pos="3.2 0.125 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 0.175 1.25" pos="3.2 4.875 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 1.3085 1.25" pos="4.5 6.2585 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 0.2915 1.25" pos="4.5 8.7585 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 2.55 1.25" pos="5.6 2.5 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 2.05 1.25" pos="7.3 7 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="1.6 2.5 0.005" pos="1.6 2.5 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room0/floor"/>
    <geom name="struct/room0/walls" pos="-7.77156e-15 -1.42109e-14 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.883 0.85 0.829 1" material="struct/room0/walls" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.2 2.5 0.005" pos="4.4 2.5 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room1/floor"/>
    <geom name="struct/room1/walls" pos="-2.4869e-14 -1.33227e-14 -6.66134e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.812 0.843 0.849 1" material="struct/room1/walls" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="0.85 2 0.005" pos="0.85 7 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room2/floor"/>
    <geom name="struct/room2/walls" pos="-3.44169e-15 -2.84217e-14 -5.10703e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.949 0.924 0.891 1" material="struct/room2/walls" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="1.4 2 0.005" pos="3.1 7 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room3/floor"/>
    <geom name="struct/room3/walls" pos="-1.90958e-14 -4.35207e-14 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.959 0.972 0.964 1" material="struct/room3/walls" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="1.4 2 0.005" pos="5.9 7 -0.005" type="box" contype="0" conaffinity="0" group="1" material="struct/room4/floor"/>
    <geom name="struct/room4/walls" pos="-3.19744e-14 -3.73035e-14 -6.43929e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.939 0.883 0.816 1" material="struct/room4/walls" mesh="struct/room4/walls"/>
    <geom name="struct/exterior/walls" pos="-1.59872e-14 -2.30926e-14 -6.43929e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="3.65 4.5 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.341 0.341 0.341" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="3.65 4.5 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.341 0.341 0.341" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="0.8865 0.4975 0" quat="0.707107 0 0 0.707107">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="3.05311e-16 0 -2.16493e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.235 0.317 0.455 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="-1.94289e-16 0 -3.21965e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.525 0.226 0.192 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="4.26205e-18 0 -4.02456e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.794 0.798 0.832 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.4275 0.7364 0.265" pos="0 0 0.265" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.09 0.5764 0.1447" pos="-0.3375 0 0.6747" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.4275 0.08 0.055" pos="0 -0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.4275 0.08 0.055" pos="0 0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.8865 1.7333 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/coffee_table/0/root">
        <geom name="clutter/coffee_table/0/visual0" pos="0 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.673 0.491 0.314 1" mesh="clutter/coffee_table/0/visual0"/>
        <geom name="clutter/coffee_table/0/visual1" pos="0 0 -1.02696e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.078 0.078 0.088 1" mesh="clutter/coffee_table/0/visual1"/>
        <geom name="clutter/coffee_table/0/col0" size="0.3083 0.5578 0.015" pos="0 0 0.4006" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col1" size="0.2683 0.5178 0.01" pos="0 0 0.11" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col2" size="0.0225 0.0225 0.1928" pos="-0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col3" size="0.0225 0.0225 0.1928" pos="-0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col4" size="0.0225 0.0225 0.1928" pos="0.2558 -0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/coffee_table/0/col5" size="0.0225 0.0225 0.1928" pos="0.2558 0.5053 0.1928" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.885 0.2638 0" quat="0.707107 0 0 0.707107">
      <body name="clutter/side_table/0/root">
        <geom name="clutter/side_table/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.525 0.355 0.211 1" mesh="clutter/side_table/0/visual0"/>
        <geom name="clutter/side_table/0/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.836 0.86 0.866 1" mesh="clutter/side_table/0/visual1"/>
        <geom name="clutter/side_table/0/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/0/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.27 3.5935 0">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.726 0.571 0.313 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.225 0.226 0.245 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.07 0.079 0.099 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.1985 3.0741 0" quat="0 0 0 1">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.124 0.121 0.134 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.516 0.532 0.548 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.22 4.0456 0" quat="0 0 0 1">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.882 0.861 0.841 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.889 0.874 0.84 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.743 0.745 0.773 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.3738 8.256 0">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.914 0.928 0.93 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.531 0.616 0.508 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.3 0.304 0.319 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.38 6.1081 0">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.605 0.625 0.636 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.724 0.673 0.612 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.076 0.076 0.085 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.782 6.9936 0">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.736 0.581 0.406 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.784 0.811 0.83 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.626 0.561 0.453 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.6823 8.6313 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/wardrobe/0/root">
        <geom name="clutter/wardrobe/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.756 0.601 0.423 1" mesh="clutter/wardrobe/0/visual0"/>
        <geom name="clutter/wardrobe/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.747 0.76 0.781 1" mesh="clutter/wardrobe/0/visual1"/>
        <geom name="clutter/wardrobe/0/col0" size="0.2912 0.5148 1.0424" pos="-0.0075 0 1.0424" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.2284 5.2238 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.312 0.466 0.394 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.224 0.458 0.181 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.2497 7 0" quat="0 0 0 1">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.814 0.642 0.448 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="1 0.993 0.973 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.61 0.546 0.439 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.0362 7.7481 0" quat="0 0 0 -1">
      <body name="clutter/side_table/1/root">
        <geom name="clutter/side_table/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.427 0.261 0.159 1" mesh="clutter/side_table/1/visual0"/>
        <geom name="clutter/side_table/1/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.755 0.762 0.79 1" mesh="clutter/side_table/1/visual1"/>
        <geom name="clutter/side_table/1/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/1/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.0362 6.2519 0" quat="0 0 0 -1">
      <body name="clutter/side_table/2/root">
        <geom name="clutter/side_table/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.335 0.223 0.139 1" mesh="clutter/side_table/2/visual0"/>
        <geom name="clutter/side_table/2/visual1" pos="-1.44329e-15 0 -3.60822e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.077 0.078 0.086 1" mesh="clutter/side_table/2/visual1"/>
        <geom name="clutter/side_table/2/col0" size="0.1713 0.01 0.2631" pos="-0.0225 -0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col1" size="0.1713 0.01 0.2631" pos="-0.0225 0.2021 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col2" size="0.005 0.2121 0.2631" pos="-0.1888 0 0.2631" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col3" size="0.1713 0.2121 0.05" pos="-0.0225 0 0.05" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="clutter/side_table/2/col4" size="0.1813 0.2121 0.085" pos="-0.0125 0 0.4612" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.2497 7 0" quat="0 0 0 1">
      <body name="clutter/rug/0/root">
        <geom name="clutter/rug/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.251 0.336 0.483 1" mesh="clutter/rug/0/visual0"/>
        <geom name="clutter/rug/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.644 0.565 0.471 1" mesh="clutter/rug/0/visual1"/>
      </body>
    </frame>
    <frame pos="5.9514 8.7038 0" quat="0.707107 0 0 -0.707107">
      <body name="clutter/dresser/0/root">
        <geom name="clutter/dresser/0/visual0" pos="-2.77556e-17 -1.15805e-23 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.772 0.663 0.524 1" mesh="clutter/dresser/0/visual0"/>
        <geom name="clutter/dresser/0/visual1" pos="-5.82867e-16 0 -1.27676e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.077 0.079 0.087 1" mesh="clutter/dresser/0/visual1"/>
        <geom name="clutter/dresser/0/col0" size="0.2137 0.5157 0.4409" pos="-0.0125 0 0.4409" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.9644 0.259 0.5462" quat="0.999782 0 0 0.0208985">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" pos="-6.59195e-17 6.245e-17 -3.33067e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.562 0.343 0.184 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" pos="-4.51028e-17 -3.46945e-17 -3.05311e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.533 0.316 0.173 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/visual2" pos="-1.99493e-17 2.81893e-18 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.918 0.867 0.769 1" mesh="obj/book/0/visual2"/>
        <geom name="obj/book/0/col0" size="0.0769 0.0692 0.1062" pos="0.012 0 0.1062" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.883 0.1964 0.1" quat="0.707105 0 0 0.707108">
      <body name="obj/book/1/root">
        <geom name="obj/book/1/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.588 0.098 0.099 1" mesh="obj/book/1/visual0"/>
        <geom name="obj/book/1/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.895 0.853 0.752 1" mesh="obj/book/1/visual1"/>
        <geom name="obj/book/1/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.0581 4.3924 0.8879" quat="0.879826 0 0 -0.475296">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.836 0.804 0.728 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.341 0.2 0.098 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.9955 6.1304 0.5462" quat="0.103958 0 0 0.994582">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.383 0.213 0.076 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.952 0.932 0.912 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.739 0.763 0.788 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.0388 8.6957 0.8817" quat="0.318642 0 0 -0.947875">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.581 0.238 0.19 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
