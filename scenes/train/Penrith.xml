<mujoco model="Penrith">
  <compiler angle="radian" meshdir="../../assets/furniture"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/couch/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/bottle/0/main"/>
  </default>

  <asset>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 2.2 0 0 2.2 0 2.5 2.2 0.05 0 2.2 0.05 2.5 -0.05 2.1 0 -0.05 2.1 2.5 -0.05 2.15 0 -0.05 2.15 2.5 0.579 2.1 0 0.579 2.1 2.5 0.579 2.15 0 0.579 2.15 2.5 1.479 2.1 0 1.479 2.1 2.5 1.479 2.15 0 1.479 2.15 2.5 2.2 2.1 0 2.2 2.1 2.5 2.2 2.15 0 2.2 2.15 2.5 0.529 2.1 2.1 0.529 2.1 2.5 0.529 2.15 2.1 0.529 2.15 2.5 1.529 2.1 2.1 1.529 2.1 2.5 1.529 2.15 2.1 1.529 2.15 2.5 0 -0.05 0 0 -0.05 2.5 0 2.2 0 0 2.2 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 2.2 0 0.05 2.2 2.5 2.1 -0.05 0 2.1 -0.05 2.5 2.1 2.2 0 2.1 2.2 2.5 2.15 -0.05 0 2.15 -0.05 2.5 2.15 2.2 0 2.15 2.2 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room1/walls" vertex="2.1 0 0 2.1 0 2.5 2.1 0.05 0 2.1 0.05 2.5 6.5 0 0 6.5 0 2.5 6.5 0.05 0 6.5 0.05 2.5 2.1 2.1 0 2.1 2.1 2.5 2.1 2.15 0 2.1 2.15 2.5 2.825 2.1 0 2.825 2.1 2.5 2.825 2.15 0 2.825 2.15 2.5 3.725 2.1 0 3.725 2.1 2.5 3.725 2.15 0 3.725 2.15 2.5 4.35 2.1 0 4.35 2.1 2.5 4.35 2.15 0 4.35 2.15 2.5 2.775 2.1 2.1 2.775 2.1 2.5 2.775 2.15 2.1 2.775 2.15 2.5 3.775 2.1 2.1 3.775 2.1 2.5 3.775 2.15 2.1 3.775 2.15 2.5 4.25 2.1 0 4.25 2.1 2.5 4.25 2.15 0 4.25 2.15 2.5 6.5 2.1 0 6.5 2.1 2.5 6.5 2.15 0 6.5 2.15 2.5 2.15 -0.05 0 2.15 -0.05 2.5 2.15 2.2 0 2.15 2.2 2.5 2.2 -0.05 0 2.2 -0.05 2.5 2.2 2.2 0 2.2 2.2 2.5 6.4 -0.05 0 6.4 -0.05 2.5 6.4 2.2 0 6.4 2.2 2.5 6.45 -0.05 0 6.45 -0.05 2.5 6.45 2.2 0 6.45 2.2 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room2/walls" vertex="-0.05 2.15 0 -0.05 2.15 2.5 -0.05 2.2 0 -0.05 2.2 2.5 0.579 2.15 0 0.579 2.15 2.5 0.579 2.2 0 0.579 2.2 2.5 1.479 2.15 0 1.479 2.15 2.5 1.479 2.2 0 1.479 2.2 2.5 2.2 2.15 0 2.2 2.15 2.5 2.2 2.2 0 2.2 2.2 2.5 0.529 2.15 2.1 0.529 2.15 2.5 0.529 2.2 2.1 0.529 2.2 2.5 1.529 2.15 2.1 1.529 2.15 2.5 1.529 2.2 2.1 1.529 2.2 2.5 2.1 2.15 0 2.1 2.15 2.5 2.1 2.2 0 2.1 2.2 2.5 2.825 2.15 0 2.825 2.15 2.5 2.825 2.2 0 2.825 2.2 2.5 3.725 2.15 0 3.725 2.15 2.5 3.725 2.2 0 3.725 2.2 2.5 4.35 2.15 0 4.35 2.15 2.5 4.35 2.2 0 4.35 2.2 2.5 2.775 2.15 2.1 2.775 2.15 2.5 2.775 2.2 2.1 2.775 2.2 2.5 3.775 2.15 2.1 3.775 2.15 2.5 3.775 2.2 2.1 3.775 2.2 2.5 -0.05 6.4 0 -0.05 6.4 2.5 -0.05 6.45 0 -0.05 6.45 2.5 0.578 6.4 0 0.578 6.4 2.5 0.578 6.45 0 0.578 6.45 2.5 1.478 6.4 0 1.478 6.4 2.5 1.478 6.45 0 1.478 6.45 2.5 4.35 6.4 0 4.35 6.4 2.5 4.35 6.45 0 4.35 6.45 2.5 0.528 6.4 2.1 0.528 6.4 2.5 0.528 6.45 2.1 0.528 6.45 2.5 1.528 6.4 2.1 1.528 6.4 2.5 1.528 6.45 2.1 1.528 6.45 2.5 0 2.1 0 0 2.1 2.5 0 6.5 0 0 6.5 2.5 0.05 2.1 0 0.05 2.1 2.5 0.05 6.5 0 0.05 6.5 2.5 4.25 2.1 0 4.25 2.1 2.5 4.25 6.5 0 4.25 6.5 2.5 4.3 2.1 0 4.3 2.1 2.5 4.3 6.5 0 4.3 6.5 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86"/>
    <mesh name="struct/room3/walls" vertex="4.25 2.15 0 4.25 2.15 2.5 4.25 2.2 0 4.25 2.2 2.5 6.5 2.15 0 6.5 2.15 2.5 6.5 2.2 0 6.5 2.2 2.5 4.25 6.4 0 4.25 6.4 2.5 4.25 6.45 0 4.25 6.45 2.5 5.159 6.4 0 5.159 6.4 2.5 5.159 6.45 0 5.159 6.45 2.5 6.059 6.4 0 6.059 6.4 2.5 6.059 6.45 0 6.059 6.45 2.5 6.5 6.4 0 6.5 6.4 2.5 6.5 6.45 0 6.5 6.45 2.5 5.109 6.4 2.1 5.109 6.4 2.5 5.109 6.45 2.1 5.109 6.45 2.5 6.109 6.4 2.1 6.109 6.4 2.5 6.109 6.45 2.1 6.109 6.45 2.5 4.3 2.1 0 4.3 2.1 2.5 4.3 6.5 0 4.3 6.5 2.5 4.35 2.1 0 4.35 2.1 2.5 4.35 6.5 0 4.35 6.5 2.5 6.4 2.1 0 6.4 2.1 2.5 6.4 6.5 0 6.4 6.5 2.5 6.45 2.1 0 6.45 2.1 2.5 6.45 6.5 0 6.45 6.5 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room4/walls" vertex="-0.05 6.45 0 -0.05 6.45 2.5 -0.05 6.5 0 -0.05 6.5 2.5 0.578 6.45 0 0.578 6.45 2.5 0.578 6.5 0 0.578 6.5 2.5 1.478 6.45 0 1.478 6.45 2.5 1.478 6.5 0 1.478 6.5 2.5 4.35 6.45 0 4.35 6.45 2.5 4.35 6.5 0 4.35 6.5 2.5 0.528 6.45 2.1 0.528 6.45 2.5 0.528 6.5 2.1 0.528 6.5 2.5 1.528 6.45 2.1 1.528 6.45 2.5 1.528 6.5 2.1 1.528 6.5 2.5 4.25 6.45 0 4.25 6.45 2.5 4.25 6.5 0 4.25 6.5 2.5 5.159 6.45 0 5.159 6.45 2.5 5.159 6.5 0 5.159 6.5 2.5 6.059 6.45 0 6.059 6.45 2.5 6.059 6.5 0 6.059 6.5 2.5 6.5 6.45 0 6.5 6.45 2.5 6.5 6.5 0 6.5 6.5 2.5 5.109 6.45 2.1 5.109 6.45 2.5 5.109 6.5 2.1 5.109 6.5 2.5 6.109 6.45 2.1 6.109 6.45 2.5 6.109 6.5 2.1 6.109 6.5 2.5 -0.05 8.55 0 -0.05 8.55 2.5 -0.05 8.6 0 -0.05 8.6 2.5 6.5 8.55 0 6.5 8.55 2.5 6.5 8.6 0 6.5 8.6 2.5 0 6.4 0 0 6.4 2.5 0 8.65 0 0 8.65 2.5 0.05 6.4 0 0.05 6.4 2.5 0.05 8.65 0 0.05 8.65 2.5 6.4 6.4 0 6.4 6.4 2.5 6.4 8.65 0 6.4 8.65 2.5 6.45 6.4 0 6.45 6.4 2.5 6.45 8.65 0 6.45 8.65 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 2.2 -0.05 0 2.2 -0.05 2.5 2.2 0 0 2.2 0 2.5 2.1 -0.05 0 2.1 -0.05 2.5 2.1 0 0 2.1 0 2.5 6.5 -0.05 0 6.5 -0.05 2.5 6.5 0 0 6.5 0 2.5 -0.05 8.6 0 -0.05 8.6 2.5 -0.05 8.65 0 -0.05 8.65 2.5 6.5 8.6 0 6.5 8.6 2.5 6.5 8.65 0 6.5 8.65 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 2.2 0 -0.05 2.2 2.5 0 -0.05 0 0 -0.05 2.5 0 2.2 0 0 2.2 2.5 -0.05 2.1 0 -0.05 2.1 2.5 -0.05 6.5 0 -0.05 6.5 2.5 0 2.1 0 0 2.1 2.5 0 6.5 0 0 6.5 2.5 -0.05 6.4 0 -0.05 6.4 2.5 -0.05 8.65 0 -0.05 8.65 2.5 0 6.4 0 0 6.4 2.5 0 8.65 0 0 8.65 2.5 6.45 -0.05 0 6.45 -0.05 2.5 6.45 2.2 0 6.45 2.2 2.5 6.5 -0.05 0 6.5 -0.05 2.5 6.5 2.2 0 6.5 2.2 2.5 6.45 2.1 0 6.45 2.1 2.5 6.45 6.5 0 6.45 6.5 2.5 6.5 2.1 0 6.5 2.1 2.5 6.5 6.5 0 6.5 6.5 2.5 6.45 6.4 0 6.45 6.4 2.5 6.45 8.65 0 6.45 8.65 2.5 6.5 6.4 0 6.5 6.4 2.5 6.5 8.65 0 6.5 8.65 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="4.225 5.3 0.1" pos="3.225 4.3 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="3.275 4.35 0.025" pos="3.225 4.3 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.125 0.05 1.25" pos="1.075 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="2.2 0.05 1.25" pos="4.3 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="0.3145 0.05 1.25" pos="0.2645 2.15 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="0.3605 0.05 1.25" pos="1.8395 2.15 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.3625 0.05 1.25" pos="2.4625 2.15 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.3125 0.05 1.25" pos="4.0375 2.15 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="1.125 0.05 1.25" pos="5.375 2.15 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.314 0.05 1.25" pos="0.264 6.45 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="1.436 0.05 1.25" pos="2.914 6.45 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.4545 0.05 1.25" pos="4.7045 6.45 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.2205 0.05 1.25" pos="6.2795 6.45 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="3.275 0.05 1.25" pos="3.225 8.6 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 1.125 1.25" pos="0 1.075 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 2.2 1.25" pos="0 4.3 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 1.125 1.25" pos="0 7.525 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 1.125 1.25" pos="2.15 1.075 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 2.2 1.25" pos="4.3 4.3 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 1.125 1.25" pos="6.45 1.075 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 2.2 1.25" pos="6.45 4.3 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 1.125 1.25" pos="6.45 7.525 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="1.075 1.075 0.005" pos="1.075 1.075 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.84 0.828 0.882 1"/>
    <geom name="struct/room0/walls" pos="-9.54792e-15 -9.10383e-15 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.9 0.82 1" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="2.15 1.075 0.005" pos="4.3 1.075 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.766 0.569 0.456 1"/>
    <geom name="struct/room1/walls" pos="-4.44089e-14 -1.06581e-14 -1.28786e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.88 0.78 1" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="2.15 2.15 0.005" pos="2.15 4.3 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.607 0.495 0.282 1"/>
    <geom name="struct/room2/walls" pos="-1.95399e-14 -3.90799e-14 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.8 0.84 0.86 1" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="1.075 2.15 0.005" pos="5.375 4.3 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.782 0.752 0.748 1"/>
    <geom name="struct/room3/walls" pos="-3.37508e-14 -2.57572e-14 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.95 0.93 0.88 1" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="3.225 1.075 0.005" pos="3.225 7.525 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.589 0.48 0.445 1"/>
    <geom name="struct/room4/walls" pos="-2.57572e-14 -6.03961e-14 -1.02141e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.85 0.91 0.84 1" mesh="struct/room4/walls"/>
    <geom name="struct/exterior/walls" pos="-1.55431e-14 -2.13163e-14 -5.9952e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="3.225 4.3 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="3.225 4.3 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="1.7762 0.4338 0" quat="0 0 0 1">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.963 0.949 0.937 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.818 0.807 0.791 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.855 0.866 0.879 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.38 0.4638 0">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.3997 0.5733 0" quat="0 0 0 1">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.876 0.854 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.707 0.644 0.547 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.8517 0.2918 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.574 0.387 0.229 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.578 0.248 0.21 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.8448 5.923 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="4.02456e-16 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.29 0.405 0.305 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="1.51788e-17 0 -2.88658e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.339 0.478 0.362 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="0 0 -2.63678e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.331 0.217 0.138 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.457 1.0234 0.26" pos="0 0 0.26" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.175 0.8434 0.158" pos="-0.282 0 0.678" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.457 0.09 0.055" pos="0 -0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.457 0.09 0.055" pos="0 0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2863 4.7248 0">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.328 0.223 0.143 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.06 0.06 0.071 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.099 0.109 0.15 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.0762 4.0162 0" quat="0 0 0 1">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.0485 3.2714 0" quat="0 0 0 1">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.881 0.897 0.879 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.214 0.234 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.07 4.2429 0" quat="0 0 0 1">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.794 0.624 0.433 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.813 0.803 0.764 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.821 0.834 0.861 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.1171 4.1292 0.8879" quat="0.99864 0 0 0.0521264">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.869 0.844 0.766 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.9278 4.3457 0.8879" quat="0.300719 0 0 -0.953713">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.151 0.406 0.199 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.955 0.921 0.84 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.815 0.81 0.836 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
