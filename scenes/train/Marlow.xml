<mujoco model="Marlow">
  <compiler angle="radian" meshdir="../../assets/furniture"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="obj/bed/1/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/potted_plant/3/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/clock/0/main"/>
    <default class="obj/book/0/main"/>
  </default>

  <asset>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 4.51 0 0 4.51 0 2.5 4.51 0.05 0 4.51 0.05 2.5 -0.05 4.41 0 -0.05 4.41 2.5 -0.05 4.46 0 -0.05 4.46 2.5 0.904 4.41 0 0.904 4.41 2.5 0.904 4.46 0 0.904 4.46 2.5 1.804 4.41 0 1.804 4.41 2.5 1.804 4.46 0 1.804 4.46 2.5 4.51 4.41 0 4.51 4.41 2.5 4.51 4.46 0 4.51 4.46 2.5 0.854 4.41 2.1 0.854 4.41 2.5 0.854 4.46 2.1 0.854 4.46 2.5 1.854 4.41 2.1 1.854 4.41 2.5 1.854 4.46 2.1 1.854 4.46 2.5 0 -0.05 0 0 -0.05 2.5 0 4.51 0 0 4.51 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 4.51 0 0.05 4.51 2.5 4.41 -0.05 0 4.41 -0.05 2.5 4.41 1.812 0 4.41 1.812 2.5 4.46 -0.05 0 4.46 -0.05 2.5 4.46 1.812 0 4.46 1.812 2.5 4.41 2.712 0 4.41 2.712 2.5 4.41 4.51 0 4.41 4.51 2.5 4.46 2.712 0 4.46 2.712 2.5 4.46 4.51 0 4.46 4.51 2.5 4.41 1.762 2.1 4.41 1.762 2.5 4.41 2.762 2.1 4.41 2.762 2.5 4.46 1.762 2.1 4.46 1.762 2.5 4.46 2.762 2.1 4.46 2.762 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room1/walls" vertex="-0.05 4.46 0 -0.05 4.46 2.5 -0.05 4.51 0 -0.05 4.51 2.5 0.904 4.46 0 0.904 4.46 2.5 0.904 4.51 0 0.904 4.51 2.5 1.804 4.46 0 1.804 4.46 2.5 1.804 4.51 0 1.804 4.51 2.5 4.51 4.46 0 4.51 4.46 2.5 4.51 4.51 0 4.51 4.51 2.5 0.854 4.46 2.1 0.854 4.46 2.5 0.854 4.51 2.1 0.854 4.51 2.5 1.854 4.46 2.1 1.854 4.46 2.5 1.854 4.51 2.1 1.854 4.51 2.5 -0.05 6.64 0 -0.05 6.64 2.5 -0.05 6.69 0 -0.05 6.69 2.5 4.51 6.64 0 4.51 6.64 2.5 4.51 6.69 0 4.51 6.69 2.5 0 4.41 0 0 4.41 2.5 0 6.74 0 0 6.74 2.5 0.05 4.41 0 0.05 4.41 2.5 0.05 6.74 0 0.05 6.74 2.5 4.41 4.41 0 4.41 4.41 2.5 4.41 6.74 0 4.41 6.74 2.5 4.46 4.41 0 4.46 4.41 2.5 4.46 6.74 0 4.46 6.74 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="4.41 0 0 4.41 0 2.5 4.41 0.05 0 4.41 0.05 2.5 6.74 0 0 6.74 0 2.5 6.74 0.05 0 6.74 0.05 2.5 4.41 6.64 0 4.41 6.64 2.5 4.41 6.69 0 4.41 6.69 2.5 6.74 6.64 0 6.74 6.64 2.5 6.74 6.69 0 6.74 6.69 2.5 4.46 -0.05 0 4.46 -0.05 2.5 4.46 1.812 0 4.46 1.812 2.5 4.51 -0.05 0 4.51 -0.05 2.5 4.51 1.812 0 4.51 1.812 2.5 4.46 2.712 0 4.46 2.712 2.5 4.46 4.51 0 4.46 4.51 2.5 4.51 2.712 0 4.51 2.712 2.5 4.51 4.51 0 4.51 4.51 2.5 4.46 1.762 2.1 4.46 1.762 2.5 4.46 2.762 2.1 4.46 2.762 2.5 4.51 1.762 2.1 4.51 1.762 2.5 4.51 2.762 2.1 4.51 2.762 2.5 4.46 4.41 0 4.46 4.41 2.5 4.46 6.74 0 4.46 6.74 2.5 4.51 4.41 0 4.51 4.41 2.5 4.51 6.74 0 4.51 6.74 2.5 6.64 -0.05 0 6.64 -0.05 2.5 6.64 2.382 0 6.64 2.382 2.5 6.69 -0.05 0 6.69 -0.05 2.5 6.69 2.382 0 6.69 2.382 2.5 6.64 3.282 0 6.64 3.282 2.5 6.64 6.74 0 6.64 6.74 2.5 6.69 3.282 0 6.69 3.282 2.5 6.69 6.74 0 6.69 6.74 2.5 6.64 2.332 2.1 6.64 2.332 2.5 6.64 3.332 2.1 6.64 3.332 2.5 6.69 2.332 2.1 6.69 2.332 2.5 6.69 3.332 2.1 6.69 3.332 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="struct/room3/walls" vertex="6.64 0 0 6.64 0 2.5 6.64 0.05 0 6.64 0.05 2.5 8.97 0 0 8.97 0 2.5 8.97 0.05 0 8.97 0.05 2.5 6.64 6.64 0 6.64 6.64 2.5 6.64 6.69 0 6.64 6.69 2.5 8.97 6.64 0 8.97 6.64 2.5 8.97 6.69 0 8.97 6.69 2.5 6.69 -0.05 0 6.69 -0.05 2.5 6.69 2.382 0 6.69 2.382 2.5 6.74 -0.05 0 6.74 -0.05 2.5 6.74 2.382 0 6.74 2.382 2.5 6.69 3.282 0 6.69 3.282 2.5 6.69 6.74 0 6.69 6.74 2.5 6.74 3.282 0 6.74 3.282 2.5 6.74 6.74 0 6.74 6.74 2.5 6.69 2.332 2.1 6.69 2.332 2.5 6.69 3.332 2.1 6.69 3.332 2.5 6.74 2.332 2.1 6.74 2.332 2.5 6.74 3.332 2.1 6.74 3.332 2.5 8.87 -0.05 0 8.87 -0.05 2.5 8.87 4.301 0 8.87 4.301 2.5 8.92 -0.05 0 8.92 -0.05 2.5 8.92 4.301 0 8.92 4.301 2.5 8.87 5.201 0 8.87 5.201 2.5 8.87 6.74 0 8.87 6.74 2.5 8.92 5.201 0 8.92 5.201 2.5 8.92 6.74 0 8.92 6.74 2.5 8.87 4.251 2.1 8.87 4.251 2.5 8.87 5.251 2.1 8.87 5.251 2.5 8.92 4.251 2.1 8.92 4.251 2.5 8.92 5.251 2.1 8.92 5.251 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room4/walls" vertex="8.87 0 0 8.87 0 2.5 8.87 0.05 0 8.87 0.05 2.5 11.2 0 0 11.2 0 2.5 11.2 0.05 0 11.2 0.05 2.5 8.87 6.64 0 8.87 6.64 2.5 8.87 6.69 0 8.87 6.69 2.5 11.2 6.64 0 11.2 6.64 2.5 11.2 6.69 0 11.2 6.69 2.5 8.92 -0.05 0 8.92 -0.05 2.5 8.92 4.301 0 8.92 4.301 2.5 8.97 -0.05 0 8.97 -0.05 2.5 8.97 4.301 0 8.97 4.301 2.5 8.92 5.201 0 8.92 5.201 2.5 8.92 6.74 0 8.92 6.74 2.5 8.97 5.201 0 8.97 5.201 2.5 8.97 6.74 0 8.97 6.74 2.5 8.92 4.251 2.1 8.92 4.251 2.5 8.92 5.251 2.1 8.92 5.251 2.5 8.97 4.251 2.1 8.97 4.251 2.5 8.97 5.251 2.1 8.97 5.251 2.5 11.1 -0.05 0 11.1 -0.05 2.5 11.1 6.74 0 11.1 6.74 2.5 11.15 -0.05 0 11.15 -0.05 2.5 11.15 6.74 0 11.15 6.74 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 4.51 -0.05 0 4.51 -0.05 2.5 4.51 0 0 4.51 0 2.5 4.41 -0.05 0 4.41 -0.05 2.5 4.41 0 0 4.41 0 2.5 6.74 -0.05 0 6.74 -0.05 2.5 6.74 0 0 6.74 0 2.5 6.64 -0.05 0 6.64 -0.05 2.5 6.64 0 0 6.64 0 2.5 8.97 -0.05 0 8.97 -0.05 2.5 8.97 0 0 8.97 0 2.5 8.87 -0.05 0 8.87 -0.05 2.5 8.87 0 0 8.87 0 2.5 11.2 -0.05 0 11.2 -0.05 2.5 11.2 0 0 11.2 0 2.5 -0.05 6.69 0 -0.05 6.69 2.5 -0.05 6.74 0 -0.05 6.74 2.5 4.51 6.69 0 4.51 6.69 2.5 4.51 6.74 0 4.51 6.74 2.5 4.41 6.69 0 4.41 6.69 2.5 4.41 6.74 0 4.41 6.74 2.5 6.74 6.69 0 6.74 6.69 2.5 6.74 6.74 0 6.74 6.74 2.5 6.64 6.69 0 6.64 6.69 2.5 6.64 6.74 0 6.64 6.74 2.5 8.97 6.69 0 8.97 6.69 2.5 8.97 6.74 0 8.97 6.74 2.5 8.87 6.69 0 8.87 6.69 2.5 8.87 6.74 0 8.87 6.74 2.5 11.2 6.69 0 11.2 6.69 2.5 11.2 6.74 0 11.2 6.74 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 4.51 0 -0.05 4.51 2.5 0 -0.05 0 0 -0.05 2.5 0 4.51 0 0 4.51 2.5 -0.05 4.41 0 -0.05 4.41 2.5 -0.05 6.74 0 -0.05 6.74 2.5 0 4.41 0 0 4.41 2.5 0 6.74 0 0 6.74 2.5 11.15 -0.05 0 11.15 -0.05 2.5 11.15 6.74 0 11.15 6.74 2.5 11.2 -0.05 0 11.2 -0.05 2.5 11.2 6.74 0 11.2 6.74 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/potted_plant/3/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/3/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/0/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="6.575 4.345 0.1" pos="5.575 3.345 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="5.625 3.395 0.025" pos="5.575 3.345 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="2.28 0.05 1.25" pos="2.23 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.165 0.05 1.25" pos="5.575 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="1.165 0.05 1.25" pos="7.805 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="1.165 0.05 1.25" pos="10.035 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.477 0.05 1.25" pos="0.427 4.46 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="1.353 0.05 1.25" pos="3.157 4.46 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="2.28 0.05 1.25" pos="2.23 6.69 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="1.165 0.05 1.25" pos="5.575 6.69 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="1.165 0.05 1.25" pos="7.805 6.69 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="1.165 0.05 1.25" pos="10.035 6.69 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.05 2.28 1.25" pos="0 2.23 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.05 1.165 1.25" pos="0 5.575 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 0.931 1.25" pos="4.46 0.881 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 0.899 1.25" pos="4.46 3.611 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 1.165 1.25" pos="4.46 5.575 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 1.216 1.25" pos="6.69 1.166 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 1.729 1.25" pos="6.69 5.011 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 2.1755 1.25" pos="8.92 2.1255 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 0.7695 1.25" pos="8.92 5.9705 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 3.395 1.25" pos="11.15 3.345 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="2.23 2.23 0.005" pos="2.23 2.23 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.61 0.498 0.316 1"/>
    <geom name="struct/room0/walls" pos="-1.55431e-14 -1.55431e-14 -9.32587e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.9 0.84 0.84 1" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="2.23 1.115 0.005" pos="2.23 5.575 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.793 0.847 0.849 1"/>
    <geom name="struct/room1/walls" pos="-2.08722e-14 -5.24025e-14 -1.17684e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.88 0.78 1" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.115 3.345 0.005" pos="5.575 3.345 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.703 0.609 0.411 1"/>
    <geom name="struct/room2/walls" pos="-3.19744e-14 -1.95399e-14 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.82 0.88 0.92 1" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="1.115 3.345 0.005" pos="7.805 3.345 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.742 0.574 0.396 1"/>
    <geom name="struct/room3/walls" pos="-4.88498e-14 -2.08722e-14 -6.88338e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.9 0.82 1" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="1.115 3.345 0.005" pos="10.035 3.345 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.701 0.711 0.678 1"/>
    <geom name="struct/room4/walls" pos="-5.32907e-14 -1.77636e-14 -5.9952e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.8 0.84 0.86 1" mesh="struct/room4/walls"/>
    <geom name="struct/exterior/walls" pos="-4.70735e-14 -2.84217e-14 -1.06581e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="5.575 3.345 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="5.575 3.345 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="0.4975 2.6567 0">
      <body name="obj/couch/0/root">
        <geom name="obj/couch/0/visual0" pos="3.05311e-16 0 -2.16493e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.301 0.425 0.32 1" mesh="obj/couch/0/visual0"/>
        <geom name="obj/couch/0/visual1" pos="-1.94289e-16 0 -3.21965e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.468 0.486 0.524 1" mesh="obj/couch/0/visual1"/>
        <geom name="obj/couch/0/visual2" pos="4.26205e-18 0 -4.02456e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.062 0.063 0.073 1" mesh="obj/couch/0/visual2"/>
        <geom name="obj/couch/0/col0" size="0.4275 0.7364 0.265" pos="0 0 0.265" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col1" size="0.09 0.5764 0.1447" pos="-0.3375 0 0.6747" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col2" size="0.4275 0.08 0.055" pos="0 -0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/0/col3" size="0.4275 0.08 0.055" pos="0 0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.19 0.8123 0" quat="0 0 0 1">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.224 0.225 0.243 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.101 0.111 0.151 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2538 4.2062 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.3276 0.3389 0" quat="0 0 0 1">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.726 0.402 0.253 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.227 0.462 0.187 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.0862 5.2353 0" quat="0 0 0 1">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.963 0.949 0.937 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.818 0.807 0.791 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.855 0.866 0.879 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.4618 6.31 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.7642 5.608 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.563 0.374 0.223 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.921 0.896 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.433 0.448 0.481 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.4362 0.2538 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.9398 1.082 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.563 0.374 0.223 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.921 0.896 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.433 0.448 0.481 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.6282 6.171 0" quat="0 0 0 1">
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
    <frame pos="10.7485 3.9917 0" quat="0 0 0 1">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.881 0.897 0.879 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.214 0.234 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.77 4.9632 0" quat="0 0 0 1">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.794 0.624 0.433 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.813 0.803 0.764 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.821 0.834 0.861 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.8962 0.2538 0" quat="0 0 0 1">
      <body name="obj/potted_plant/3/root">
        <geom name="obj/potted_plant/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/3/visual0"/>
        <geom name="obj/potted_plant/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/3/visual1"/>
        <geom name="obj/potted_plant/3/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/3/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.6315 4.9007 0.8879" quat="0.711933 0 0 -0.702248">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.869 0.844 0.766 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.928 4.5533 0.8879" quat="0.310003 0 0 -0.950736">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.916 0.925 0.908 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.25 0.142 0.07 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.8401 5.0613 0.8879" quat="0.710738 0 0 -0.703457">
      <body name="obj/clock/0/root">
        <geom name="obj/clock/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.67 0.142 0.115 1" mesh="obj/clock/0/visual0"/>
        <geom name="obj/clock/0/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.951 0.945 0.905 1" mesh="obj/clock/0/visual1"/>
        <geom name="obj/clock/0/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.063 0.063 0.074 1" mesh="obj/clock/0/visual2"/>
        <geom name="obj/clock/0/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.7117 5.2876 0.8879" quat="0.174597 0 0 0.98464">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.628 0.105 0.106 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.946 0.912 0.814 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
