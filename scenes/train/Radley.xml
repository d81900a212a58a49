<mujoco model="Radley">
  <compiler angle="radian" meshdir="../../assets/furniture"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="obj/bed/1/main"/>
    <default class="obj/toilet/1/main"/>
    <default class="obj/sink/1/main"/>
    <default class="obj/potted_plant/3/main"/>
    <default class="obj/couch/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/chair/2/main"/>
    <default class="obj/dining_table/0/main"/>
    <default class="obj/chair/3/main"/>
    <default class="obj/potted_plant/4/main"/>
    <default class="obj/bed/2/main"/>
    <default class="obj/potted_plant/5/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="obj/bottle/1/main"/>
  </default>

  <asset>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 2.17 0 0 2.17 0 2.5 2.17 0.05 0 2.17 0.05 2.5 -0.05 4.19 0 -0.05 4.19 2.5 -0.05 4.24 0 -0.05 4.24 2.5 2.17 4.19 0 2.17 4.19 2.5 2.17 4.24 0 2.17 4.24 2.5 0 -0.05 0 0 -0.05 2.5 0 4.29 0 0 4.29 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 4.29 0 0.05 4.29 2.5 2.07 -0.05 0 2.07 -0.05 2.5 2.07 1.929 0 2.07 1.929 2.5 2.12 -0.05 0 2.12 -0.05 2.5 2.12 1.929 0 2.12 1.929 2.5 2.07 2.829 0 2.07 2.829 2.5 2.07 4.29 0 2.07 4.29 2.5 2.12 2.829 0 2.12 2.829 2.5 2.12 4.29 0 2.12 4.29 2.5 2.07 1.879 2.1 2.07 1.879 2.5 2.07 2.879 2.1 2.07 2.879 2.5 2.12 1.879 2.1 2.12 1.879 2.5 2.12 2.879 2.1 2.12 2.879 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room1/walls" vertex="-0.05 4.24 0 -0.05 4.24 2.5 -0.05 4.29 0 -0.05 4.29 2.5 2.17 4.24 0 2.17 4.24 2.5 2.17 4.29 0 2.17 4.29 2.5 -0.05 8.43 0 -0.05 8.43 2.5 -0.05 8.48 0 -0.05 8.48 2.5 2.17 8.43 0 2.17 8.43 2.5 2.17 8.48 0 2.17 8.48 2.5 0 4.19 0 0 4.19 2.5 0 8.53 0 0 8.53 2.5 0.05 4.19 0 0.05 4.19 2.5 0.05 8.53 0 0.05 8.53 2.5 2.07 4.19 0 2.07 4.19 2.5 2.07 7.122 0 2.07 7.122 2.5 2.12 4.19 0 2.12 4.19 2.5 2.12 7.122 0 2.12 7.122 2.5 2.07 8.022 0 2.07 8.022 2.5 2.07 8.53 0 2.07 8.53 2.5 2.12 8.022 0 2.12 8.022 2.5 2.12 8.53 0 2.12 8.53 2.5 2.07 7.072 2.1 2.07 7.072 2.5 2.07 8.072 2.1 2.07 8.072 2.5 2.12 7.072 2.1 2.12 7.072 2.5 2.12 8.072 2.1 2.12 8.072 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="2.07 0 0 2.07 0 2.5 2.07 0.05 0 2.07 0.05 2.5 4.29 0 0 4.29 0 2.5 4.29 0.05 0 4.29 0.05 2.5 2.07 8.43 0 2.07 8.43 2.5 2.07 8.48 0 2.07 8.48 2.5 4.29 8.43 0 4.29 8.43 2.5 4.29 8.48 0 4.29 8.48 2.5 2.12 -0.05 0 2.12 -0.05 2.5 2.12 1.929 0 2.12 1.929 2.5 2.17 -0.05 0 2.17 -0.05 2.5 2.17 1.929 0 2.17 1.929 2.5 2.12 2.829 0 2.12 2.829 2.5 2.12 4.29 0 2.12 4.29 2.5 2.17 2.829 0 2.17 2.829 2.5 2.17 4.29 0 2.17 4.29 2.5 2.12 1.879 2.1 2.12 1.879 2.5 2.12 2.879 2.1 2.12 2.879 2.5 2.17 1.879 2.1 2.17 1.879 2.5 2.17 2.879 2.1 2.17 2.879 2.5 2.12 4.19 0 2.12 4.19 2.5 2.12 7.122 0 2.12 7.122 2.5 2.17 4.19 0 2.17 4.19 2.5 2.17 7.122 0 2.17 7.122 2.5 2.12 8.022 0 2.12 8.022 2.5 2.12 8.53 0 2.12 8.53 2.5 2.17 8.022 0 2.17 8.022 2.5 2.17 8.53 0 2.17 8.53 2.5 2.12 7.072 2.1 2.12 7.072 2.5 2.12 8.072 2.1 2.12 8.072 2.5 2.17 7.072 2.1 2.17 7.072 2.5 2.17 8.072 2.1 2.17 8.072 2.5 4.19 -0.05 0 4.19 -0.05 2.5 4.19 4.29 0 4.19 4.29 2.5 4.24 -0.05 0 4.24 -0.05 2.5 4.24 4.29 0 4.24 4.29 2.5 4.19 4.19 0 4.19 4.19 2.5 4.19 6.496 0 4.19 6.496 2.5 4.24 4.19 0 4.24 4.19 2.5 4.24 6.496 0 4.24 6.496 2.5 4.19 7.396 0 4.19 7.396 2.5 4.19 8.53 0 4.19 8.53 2.5 4.24 7.396 0 4.24 7.396 2.5 4.24 8.53 0 4.24 8.53 2.5 4.19 6.446 2.1 4.19 6.446 2.5 4.19 7.446 2.1 4.19 7.446 2.5 4.24 6.446 2.1 4.24 6.446 2.5 4.24 7.446 2.1 4.24 7.446 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94"/>
    <mesh name="struct/room3/walls" vertex="4.19 0 0 4.19 0 2.5 4.19 0.05 0 4.19 0.05 2.5 6.41 0 0 6.41 0 2.5 6.41 0.05 0 6.41 0.05 2.5 4.19 4.19 0 4.19 4.19 2.5 4.19 4.24 0 4.19 4.24 2.5 4.611 4.19 0 4.611 4.19 2.5 4.611 4.24 0 4.611 4.24 2.5 5.511 4.19 0 5.511 4.19 2.5 5.511 4.24 0 5.511 4.24 2.5 6.41 4.19 0 6.41 4.19 2.5 6.41 4.24 0 6.41 4.24 2.5 4.561 4.19 2.1 4.561 4.19 2.5 4.561 4.24 2.1 4.561 4.24 2.5 5.561 4.19 2.1 5.561 4.19 2.5 5.561 4.24 2.1 5.561 4.24 2.5 4.24 -0.05 0 4.24 -0.05 2.5 4.24 4.29 0 4.24 4.29 2.5 4.29 -0.05 0 4.29 -0.05 2.5 4.29 4.29 0 4.29 4.29 2.5 6.31 -0.05 0 6.31 -0.05 2.5 6.31 4.29 0 6.31 4.29 2.5 6.36 -0.05 0 6.36 -0.05 2.5 6.36 4.29 0 6.36 4.29 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room4/walls" vertex="6.31 0 0 6.31 0 2.5 6.31 0.05 0 6.31 0.05 2.5 8.53 0 0 8.53 0 2.5 8.53 0.05 0 8.53 0.05 2.5 6.31 4.19 0 6.31 4.19 2.5 6.31 4.24 0 6.31 4.24 2.5 6.957 4.19 0 6.957 4.19 2.5 6.957 4.24 0 6.957 4.24 2.5 7.857 4.19 0 7.857 4.19 2.5 7.857 4.24 0 7.857 4.24 2.5 8.53 4.19 0 8.53 4.19 2.5 8.53 4.24 0 8.53 4.24 2.5 6.907 4.19 2.1 6.907 4.19 2.5 6.907 4.24 2.1 6.907 4.24 2.5 7.907 4.19 2.1 7.907 4.19 2.5 7.907 4.24 2.1 7.907 4.24 2.5 6.36 -0.05 0 6.36 -0.05 2.5 6.36 4.29 0 6.36 4.29 2.5 6.41 -0.05 0 6.41 -0.05 2.5 6.41 4.29 0 6.41 4.29 2.5 8.43 -0.05 0 8.43 -0.05 2.5 8.43 2.253 0 8.43 2.253 2.5 8.48 -0.05 0 8.48 -0.05 2.5 8.48 2.253 0 8.48 2.253 2.5 8.43 3.153 0 8.43 3.153 2.5 8.43 4.29 0 8.43 4.29 2.5 8.48 3.153 0 8.48 3.153 2.5 8.48 4.29 0 8.48 4.29 2.5 8.43 2.203 2.1 8.43 2.203 2.5 8.43 3.203 2.1 8.43 3.203 2.5 8.48 2.203 2.1 8.48 2.203 2.5 8.48 3.203 2.1 8.48 3.203 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room5/walls" vertex="8.43 0 0 8.43 0 2.5 8.43 0.05 0 8.43 0.05 2.5 10.65 0 0 10.65 0 2.5 10.65 0.05 0 10.65 0.05 2.5 8.43 4.19 0 8.43 4.19 2.5 8.43 4.24 0 8.43 4.24 2.5 10.65 4.19 0 10.65 4.19 2.5 10.65 4.24 0 10.65 4.24 2.5 8.48 -0.05 0 8.48 -0.05 2.5 8.48 2.253 0 8.48 2.253 2.5 8.53 -0.05 0 8.53 -0.05 2.5 8.53 2.253 0 8.53 2.253 2.5 8.48 3.153 0 8.48 3.153 2.5 8.48 4.29 0 8.48 4.29 2.5 8.53 3.153 0 8.53 3.153 2.5 8.53 4.29 0 8.53 4.29 2.5 8.48 2.203 2.1 8.48 2.203 2.5 8.48 3.203 2.1 8.48 3.203 2.5 8.53 2.203 2.1 8.53 2.203 2.5 8.53 3.203 2.1 8.53 3.203 2.5 10.55 -0.05 0 10.55 -0.05 2.5 10.55 4.29 0 10.55 4.29 2.5 10.6 -0.05 0 10.6 -0.05 2.5 10.6 4.29 0 10.6 4.29 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room6/walls" vertex="4.19 4.24 0 4.19 4.24 2.5 4.19 4.29 0 4.19 4.29 2.5 4.611 4.24 0 4.611 4.24 2.5 4.611 4.29 0 4.611 4.29 2.5 5.511 4.24 0 5.511 4.24 2.5 5.511 4.29 0 5.511 4.29 2.5 6.41 4.24 0 6.41 4.24 2.5 6.41 4.29 0 6.41 4.29 2.5 4.561 4.24 2.1 4.561 4.24 2.5 4.561 4.29 2.1 4.561 4.29 2.5 5.561 4.24 2.1 5.561 4.24 2.5 5.561 4.29 2.1 5.561 4.29 2.5 6.31 4.24 0 6.31 4.24 2.5 6.31 4.29 0 6.31 4.29 2.5 6.957 4.24 0 6.957 4.24 2.5 6.957 4.29 0 6.957 4.29 2.5 7.857 4.24 0 7.857 4.24 2.5 7.857 4.29 0 7.857 4.29 2.5 8.53 4.24 0 8.53 4.24 2.5 8.53 4.29 0 8.53 4.29 2.5 6.907 4.24 2.1 6.907 4.24 2.5 6.907 4.29 2.1 6.907 4.29 2.5 7.907 4.24 2.1 7.907 4.24 2.5 7.907 4.29 2.1 7.907 4.29 2.5 4.19 8.43 0 4.19 8.43 2.5 4.19 8.48 0 4.19 8.48 2.5 8.53 8.43 0 8.53 8.43 2.5 8.53 8.48 0 8.53 8.48 2.5 4.24 4.19 0 4.24 4.19 2.5 4.24 6.496 0 4.24 6.496 2.5 4.29 4.19 0 4.29 4.19 2.5 4.29 6.496 0 4.29 6.496 2.5 4.24 7.396 0 4.24 7.396 2.5 4.24 8.53 0 4.24 8.53 2.5 4.29 7.396 0 4.29 7.396 2.5 4.29 8.53 0 4.29 8.53 2.5 4.24 6.446 2.1 4.24 6.446 2.5 4.24 7.446 2.1 4.24 7.446 2.5 4.29 6.446 2.1 4.29 6.446 2.5 4.29 7.446 2.1 4.29 7.446 2.5 8.43 4.19 0 8.43 4.19 2.5 8.43 4.951 0 8.43 4.951 2.5 8.48 4.19 0 8.48 4.19 2.5 8.48 4.951 0 8.48 4.951 2.5 8.43 5.851 0 8.43 5.851 2.5 8.43 8.53 0 8.43 8.53 2.5 8.48 5.851 0 8.48 5.851 2.5 8.48 8.53 0 8.48 8.53 2.5 8.43 4.901 2.1 8.43 4.901 2.5 8.43 5.901 2.1 8.43 5.901 2.5 8.48 4.901 2.1 8.48 4.901 2.5 8.48 5.901 2.1 8.48 5.901 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102"/>
    <mesh name="struct/room7/walls" vertex="8.43 4.24 0 8.43 4.24 2.5 8.43 4.29 0 8.43 4.29 2.5 10.65 4.24 0 10.65 4.24 2.5 10.65 4.29 0 10.65 4.29 2.5 8.43 8.43 0 8.43 8.43 2.5 8.43 8.48 0 8.43 8.48 2.5 10.65 8.43 0 10.65 8.43 2.5 10.65 8.48 0 10.65 8.48 2.5 8.48 4.19 0 8.48 4.19 2.5 8.48 4.951 0 8.48 4.951 2.5 8.53 4.19 0 8.53 4.19 2.5 8.53 4.951 0 8.53 4.951 2.5 8.48 5.851 0 8.48 5.851 2.5 8.48 8.53 0 8.48 8.53 2.5 8.53 5.851 0 8.53 5.851 2.5 8.53 8.53 0 8.53 8.53 2.5 8.48 4.901 2.1 8.48 4.901 2.5 8.48 5.901 2.1 8.48 5.901 2.5 8.53 4.901 2.1 8.53 4.901 2.5 8.53 5.901 2.1 8.53 5.901 2.5 10.55 4.19 0 10.55 4.19 2.5 10.55 8.53 0 10.55 8.53 2.5 10.6 4.19 0 10.6 4.19 2.5 10.6 8.53 0 10.6 8.53 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 2.17 -0.05 0 2.17 -0.05 2.5 2.17 0 0 2.17 0 2.5 2.07 -0.05 0 2.07 -0.05 2.5 2.07 0 0 2.07 0 2.5 4.29 -0.05 0 4.29 -0.05 2.5 4.29 0 0 4.29 0 2.5 4.19 -0.05 0 4.19 -0.05 2.5 4.19 0 0 4.19 0 2.5 6.41 -0.05 0 6.41 -0.05 2.5 6.41 0 0 6.41 0 2.5 6.31 -0.05 0 6.31 -0.05 2.5 6.31 0 0 6.31 0 2.5 8.53 -0.05 0 8.53 -0.05 2.5 8.53 0 0 8.53 0 2.5 8.43 -0.05 0 8.43 -0.05 2.5 8.43 0 0 8.43 0 2.5 10.65 -0.05 0 10.65 -0.05 2.5 10.65 0 0 10.65 0 2.5 -0.05 8.48 0 -0.05 8.48 2.5 -0.05 8.53 0 -0.05 8.53 2.5 2.17 8.48 0 2.17 8.48 2.5 2.17 8.53 0 2.17 8.53 2.5 2.07 8.48 0 2.07 8.48 2.5 2.07 8.53 0 2.07 8.53 2.5 4.29 8.48 0 4.29 8.48 2.5 4.29 8.53 0 4.29 8.53 2.5 4.19 8.48 0 4.19 8.48 2.5 4.19 8.53 0 4.19 8.53 2.5 8.53 8.48 0 8.53 8.48 2.5 8.53 8.53 0 8.53 8.53 2.5 8.43 8.48 0 8.43 8.48 2.5 8.43 8.53 0 8.43 8.53 2.5 10.65 8.48 0 10.65 8.48 2.5 10.65 8.53 0 10.65 8.53 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 4.29 0 -0.05 4.29 2.5 0 -0.05 0 0 -0.05 2.5 0 4.29 0 0 4.29 2.5 -0.05 4.19 0 -0.05 4.19 2.5 -0.05 8.53 0 -0.05 8.53 2.5 0 4.19 0 0 4.19 2.5 0 8.53 0 0 8.53 2.5 10.6 -0.05 0 10.6 -0.05 2.5 10.6 4.29 0 10.6 4.29 2.5 10.65 -0.05 0 10.65 -0.05 2.5 10.65 4.29 0 10.65 4.29 2.5 10.6 4.19 0 10.6 4.19 2.5 10.6 8.53 0 10.6 8.53 2.5 10.65 4.19 0 10.65 4.19 2.5 10.65 8.53 0 10.65 8.53 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/1/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="obj/toilet/1/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/1/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/1/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/1/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/1/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/potted_plant/3/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/3/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/chair/2/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/2/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/dining_table/0/visual0" content_type="model/obj" file="meshes/dining_table_1_visual0.obj"/>
    <mesh name="obj/dining_table/0/visual1" content_type="model/obj" file="meshes/dining_table_1_visual1.obj"/>
    <mesh name="obj/chair/3/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/3/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/3/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="obj/potted_plant/4/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/4/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/bed/2/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/2/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/2/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="obj/potted_plant/5/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/5/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/bottle/1/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/1/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/1/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="6.3 5.24 0.1" pos="5.3 4.24 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="5.35 4.29 0.025" pos="5.3 4.24 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.11 0.05 1.25" pos="1.06 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.11 0.05 1.25" pos="3.18 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="1.11 0.05 1.25" pos="5.3 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="1.11 0.05 1.25" pos="7.42 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="1.11 0.05 1.25" pos="9.54 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="1.11 0.05 1.25" pos="1.06 4.24 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.2105 0.05 1.25" pos="4.4005 4.24 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.4495 0.05 1.25" pos="5.9605 4.24 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.3235 0.05 1.25" pos="6.6335 4.24 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.3365 0.05 1.25" pos="8.1935 4.24 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="1.11 0.05 1.25" pos="9.54 4.24 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="1.11 0.05 1.25" pos="1.06 8.48 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="1.11 0.05 1.25" pos="3.18 8.48 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="2.17 0.05 1.25" pos="6.36 8.48 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="1.11 0.05 1.25" pos="9.54 8.48 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 2.17 1.25" pos="0 2.12 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 2.17 1.25" pos="0 6.36 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 0.9895 1.25" pos="2.12 0.9395 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 0.7305 1.25" pos="2.12 3.5595 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 1.466 1.25" pos="2.12 5.656 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 0.254 1.25" pos="2.12 8.276 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="0.05 2.17 1.25" pos="4.24 2.12 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 1.153 1.25" pos="4.24 5.343 1.25" type="box" group="3"/>
    <geom name="struct/wall/col23" size="0.05 0.567 1.25" pos="4.24 7.963 1.25" type="box" group="3"/>
    <geom name="struct/wall/col24" size="0.05 2.17 1.25" pos="6.36 2.12 1.25" type="box" group="3"/>
    <geom name="struct/wall/col25" size="0.05 1.1515 1.25" pos="8.48 1.1015 1.25" type="box" group="3"/>
    <geom name="struct/wall/col26" size="0.05 0.5685 1.25" pos="8.48 3.7215 1.25" type="box" group="3"/>
    <geom name="struct/wall/col27" size="0.05 0.3805 1.25" pos="8.48 4.5705 1.25" type="box" group="3"/>
    <geom name="struct/wall/col28" size="0.05 1.3395 1.25" pos="8.48 7.1905 1.25" type="box" group="3"/>
    <geom name="struct/wall/col29" size="0.05 2.17 1.25" pos="10.6 2.12 1.25" type="box" group="3"/>
    <geom name="struct/wall/col30" size="0.05 2.17 1.25" pos="10.6 6.36 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="1.06 2.12 0.005" pos="1.06 2.12 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.816 0.848 0.876 1"/>
    <geom name="struct/room0/walls" pos="-5.55112e-15 -1.11022e-14 -6.66134e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.9 0.82 1" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.06 2.12 0.005" pos="1.06 6.36 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.773 0.735 0.673 1"/>
    <geom name="struct/room1/walls" pos="-7.77156e-15 -4.79616e-14 -9.54792e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.88 0.78 1" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.06 4.24 0.005" pos="3.18 4.24 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.534 0.495 0.488 1"/>
    <geom name="struct/room2/walls" pos="-1.9984e-14 -2.57572e-14 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.95 0.93 0.88 1" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="1.06 2.12 0.005" pos="5.3 2.12 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.731 0.585 0.393 1"/>
    <geom name="struct/room3/walls" pos="-3.55271e-14 -1.33227e-14 -8.43769e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.85 0.91 0.84 1" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="1.06 2.12 0.005" pos="7.42 2.12 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.768 0.596 0.443 1"/>
    <geom name="struct/room4/walls" pos="-3.90799e-14 -1.04361e-14 -5.9952e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.88 0.85 0.93 1" mesh="struct/room4/walls"/>
    <geom name="struct/room5/floor" size="1.06 2.12 0.005" pos="9.54 2.12 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.784 0.879 0.888 1"/>
    <geom name="struct/room5/walls" pos="-5.50671e-14 -1.19904e-14 -6.88338e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.82 0.88 0.92 1" mesh="struct/room5/walls"/>
    <geom name="struct/room6/floor" size="2.12 2.12 0.005" pos="6.36 6.36 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.636 0.447 0.306 1"/>
    <geom name="struct/room6/walls" pos="-3.9968e-14 -3.9968e-14 -8.21565e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.8 0.84 0.86 1" mesh="struct/room6/walls"/>
    <geom name="struct/room7/floor" size="1.06 2.12 0.005" pos="9.54 6.36 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.733 0.532 0.451 1"/>
    <geom name="struct/room7/walls" pos="-5.50671e-14 -3.64153e-14 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.9 0.84 0.84 1" mesh="struct/room7/walls"/>
    <geom name="struct/exterior/walls" pos="-3.9968e-14 -3.19744e-14 -9.32587e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="5.3 4.24 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="5.3 4.24 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="0.8786 3.8268 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="2.77556e-16 1.13659e-17 -1.16573e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.961 0.936 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" pos="-4.23273e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.973 0.971 0.958 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/col0" size="0.2483 0.1839 0.22" pos="0.09 0 0.22" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.0975 0.205 0.2041" pos="-0.2458 0 0.5841" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.38 1.3766 0">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.4015 5.9436 0">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.881 0.897 0.879 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.214 0.234 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.38 6.9151 0">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.794 0.624 0.433 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.813 0.803 0.764 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.821 0.834 0.861 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.9862 8.2262 0">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.4588 0.3276 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.726 0.402 0.253 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.227 0.462 0.187 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.4722 4.43 0">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.436 0.453 0.479 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.222 0.222 0.239 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/visual2" pos="-1.38778e-16 0 -6.66134e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.822 0.838 0.853 1" mesh="obj/chair/0/visual2"/>
        <geom name="obj/chair/0/col0" size="0.2449 0.055" pos="0.0243 0 0.055" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.03 0.1477" pos="0.0243 0 0.2577" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.23 0.24 0.04" pos="0.0243 0 0.4454" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.03 0.22 0.2639" pos="-0.1957 0 0.7493" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col4" size="0.125 0.03 0.115" pos="-0.0007 -0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col5" size="0.125 0.03 0.115" pos="-0.0007 0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.3 1.082 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.563 0.374 0.223 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.921 0.896 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.433 0.448 0.481 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.0079 3.5653 0" quat="0 0 0 1">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.436 0.453 0.479 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.222 0.222 0.239 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/visual2" pos="-1.38778e-16 0 -6.66134e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.822 0.838 0.853 1" mesh="obj/chair/1/visual2"/>
        <geom name="obj/chair/1/col0" size="0.2449 0.055" pos="0.0243 0 0.055" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.03 0.1477" pos="0.0243 0 0.2577" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.23 0.24 0.04" pos="0.0243 0 0.4454" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.03 0.22 0.2639" pos="-0.1957 0 0.7493" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col4" size="0.125 0.03 0.115" pos="-0.0007 -0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col5" size="0.125 0.03 0.115" pos="-0.0007 0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.5376 2.7903 0">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.726 0.402 0.253 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.227 0.462 0.187 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.091 1.0503 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.876 0.854 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.707 0.644 0.547 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.2507 3.8662 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/toilet/1/root">
        <geom name="obj/toilet/1/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.963 0.949 0.937 1" mesh="obj/toilet/1/visual0"/>
        <geom name="obj/toilet/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.818 0.807 0.791 1" mesh="obj/toilet/1/visual1"/>
        <geom name="obj/toilet/1/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.855 0.866 0.879 1" mesh="obj/toilet/1/visual2"/>
        <geom name="obj/toilet/1/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/1/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.7826 0.38 0" quat="0.707107 0 0 0.707107">
      <body name="obj/sink/1/root">
        <geom name="obj/sink/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/1/visual0"/>
        <geom name="obj/sink/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/1/visual1"/>
        <geom name="obj/sink/1/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/1/visual2"/>
        <geom name="obj/sink/1/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/1/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.2612 3.9124 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/3/root">
        <geom name="obj/potted_plant/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.726 0.402 0.253 1" mesh="obj/potted_plant/3/visual0"/>
        <geom name="obj/potted_plant/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.227 0.462 0.187 1" mesh="obj/potted_plant/3/visual1"/>
        <geom name="obj/potted_plant/3/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/3/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.953 7.1328 0" quat="0 0 0 1">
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
    <frame pos="5.8847 8.21 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.224 0.225 0.243 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.101 0.111 0.151 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.5318 5.8637 0">
      <body name="obj/chair/2/root">
        <geom name="obj/chair/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.574 0.387 0.229 1" mesh="obj/chair/2/visual0"/>
        <geom name="obj/chair/2/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.578 0.248 0.21 1" mesh="obj/chair/2/visual1"/>
        <geom name="obj/chair/2/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.1555 6.5248 0" quat="0.707107 0 0 0.707107">
      <body name="obj/dining_table/0/root">
        <geom name="obj/dining_table/0/visual0" pos="0 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.757 0.602 0.414 1" mesh="obj/dining_table/0/visual0"/>
        <geom name="obj/dining_table/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.059 0.058 0.069 1" mesh="obj/dining_table/0/visual1"/>
        <geom name="obj/dining_table/0/col0" size="0.4945 0.0325" pos="0 0 0.727" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col1" size="0.06 0.2722" pos="0 0 0.4222" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/dining_table/0/col2" size="0.28 0.075" pos="0 0 0.075" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.1555 5.7182 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/3/root">
        <geom name="obj/chair/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.436 0.453 0.479 1" mesh="obj/chair/3/visual0"/>
        <geom name="obj/chair/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.222 0.222 0.239 1" mesh="obj/chair/3/visual1"/>
        <geom name="obj/chair/3/visual2" pos="-1.38778e-16 0 -6.66134e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.822 0.838 0.853 1" mesh="obj/chair/3/visual2"/>
        <geom name="obj/chair/3/col0" size="0.2449 0.055" pos="0.0243 0 0.055" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col1" size="0.03 0.1477" pos="0.0243 0 0.2577" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col2" size="0.23 0.24 0.04" pos="0.0243 0 0.4454" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col3" size="0.03 0.22 0.2639" pos="-0.1957 0 0.7493" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col4" size="0.125 0.03 0.115" pos="-0.0007 -0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/3/col5" size="0.125 0.03 0.115" pos="-0.0007 0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.2262 4.4938 0">
      <body name="obj/potted_plant/4/root">
        <geom name="obj/potted_plant/4/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/4/visual0"/>
        <geom name="obj/potted_plant/4/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/4/visual1"/>
        <geom name="obj/potted_plant/4/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/4/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.7056 7.398 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/2/root">
        <geom name="obj/bed/2/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.563 0.374 0.223 1" mesh="obj/bed/2/visual0"/>
        <geom name="obj/bed/2/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.921 0.896 1" mesh="obj/bed/2/visual1"/>
        <geom name="obj/bed/2/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.433 0.448 0.481 1" mesh="obj/bed/2/visual2"/>
        <geom name="obj/bed/2/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/2/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.3762 5.2315 0" quat="0 0 0 1">
      <body name="obj/potted_plant/5/root">
        <geom name="obj/potted_plant/5/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/5/visual0"/>
        <geom name="obj/potted_plant/5/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/5/visual1"/>
        <geom name="obj/potted_plant/5/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/5/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.4144 7.2217 0.8879" quat="0.681124 0 0 -0.732168">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.151 0.406 0.199 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.955 0.921 0.84 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.815 0.81 0.836 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.8029 6.2409 0.7595" quat="0.93789 0 0 -0.346934">
      <body name="obj/bottle/1/root">
        <geom name="obj/bottle/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.151 0.406 0.199 1" mesh="obj/bottle/1/visual0"/>
        <geom name="obj/bottle/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.955 0.921 0.84 1" mesh="obj/bottle/1/visual1"/>
        <geom name="obj/bottle/1/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.815 0.81 0.836 1" mesh="obj/bottle/1/visual2"/>
        <geom name="obj/bottle/1/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
