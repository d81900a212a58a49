<mujoco model="Yarm">
  <compiler angle="radian" meshdir="../../assets/furniture"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/oven/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/counter/1/main"/>
    <default class="obj/bed/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/1/main"/>
    <default class="obj/couch/0/main"/>
    <default class="obj/tv/1/main"/>
    <default class="obj/couch/1/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="obj/clock/0/main"/>
    <default class="obj/cup/0/main"/>
    <default class="obj/book/0/main"/>
  </default>

  <asset>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 2.27 0 0 2.27 0 2.5 2.27 0.05 0 2.27 0.05 2.5 -0.05 6.61 0 -0.05 6.61 2.5 -0.05 6.66 0 -0.05 6.66 2.5 2.27 6.61 0 2.27 6.61 2.5 2.27 6.66 0 2.27 6.66 2.5 0 -0.05 0 0 -0.05 2.5 0 6.71 0 0 6.71 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 6.71 0 0.05 6.71 2.5 2.17 -0.05 0 2.17 -0.05 2.5 2.17 0.576 0 2.17 0.576 2.5 2.22 -0.05 0 2.22 -0.05 2.5 2.22 0.576 0 2.22 0.576 2.5 2.17 1.476 0 2.17 1.476 2.5 2.17 6.71 0 2.17 6.71 2.5 2.22 1.476 0 2.22 1.476 2.5 2.22 6.71 0 2.22 6.71 2.5 2.17 0.526 2.1 2.17 0.526 2.5 2.17 1.526 2.1 2.17 1.526 2.5 2.22 0.526 2.1 2.22 0.526 2.5 2.22 1.526 2.1 2.22 1.526 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room1/walls" vertex="2.17 0 0 2.17 0 2.5 2.17 0.05 0 2.17 0.05 2.5 4.49 0 0 4.49 0 2.5 4.49 0.05 0 4.49 0.05 2.5 2.17 6.61 0 2.17 6.61 2.5 2.17 6.66 0 2.17 6.66 2.5 4.49 6.61 0 4.49 6.61 2.5 4.49 6.66 0 4.49 6.66 2.5 2.22 -0.05 0 2.22 -0.05 2.5 2.22 0.576 0 2.22 0.576 2.5 2.27 -0.05 0 2.27 -0.05 2.5 2.27 0.576 0 2.27 0.576 2.5 2.22 1.476 0 2.22 1.476 2.5 2.22 6.71 0 2.22 6.71 2.5 2.27 1.476 0 2.27 1.476 2.5 2.27 6.71 0 2.27 6.71 2.5 2.22 0.526 2.1 2.22 0.526 2.5 2.22 1.526 2.1 2.22 1.526 2.5 2.27 0.526 2.1 2.27 0.526 2.5 2.27 1.526 2.1 2.27 1.526 2.5 4.39 -0.05 0 4.39 -0.05 2.5 4.39 0.691 0 4.39 0.691 2.5 4.44 -0.05 0 4.44 -0.05 2.5 4.44 0.691 0 4.44 0.691 2.5 4.39 1.591 0 4.39 1.591 2.5 4.39 6.71 0 4.39 6.71 2.5 4.44 1.591 0 4.44 1.591 2.5 4.44 6.71 0 4.44 6.71 2.5 4.39 0.641 2.1 4.39 0.641 2.5 4.39 1.641 2.1 4.39 1.641 2.5 4.44 0.641 2.1 4.44 0.641 2.5 4.44 1.641 2.1 4.44 1.641 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room2/walls" vertex="4.39 0 0 4.39 0 2.5 4.39 0.05 0 4.39 0.05 2.5 6.71 0 0 6.71 0 2.5 6.71 0.05 0 6.71 0.05 2.5 4.39 6.61 0 4.39 6.61 2.5 4.39 6.66 0 4.39 6.66 2.5 6.71 6.61 0 6.71 6.61 2.5 6.71 6.66 0 6.71 6.66 2.5 4.44 -0.05 0 4.44 -0.05 2.5 4.44 0.691 0 4.44 0.691 2.5 4.49 -0.05 0 4.49 -0.05 2.5 4.49 0.691 0 4.49 0.691 2.5 4.44 1.591 0 4.44 1.591 2.5 4.44 6.71 0 4.44 6.71 2.5 4.49 1.591 0 4.49 1.591 2.5 4.49 6.71 0 4.49 6.71 2.5 4.44 0.641 2.1 4.44 0.641 2.5 4.44 1.641 2.1 4.44 1.641 2.5 4.49 0.641 2.1 4.49 0.641 2.5 4.49 1.641 2.1 4.49 1.641 2.5 6.61 -0.05 0 6.61 -0.05 2.5 6.61 2.27 0 6.61 2.27 2.5 6.66 -0.05 0 6.66 -0.05 2.5 6.66 2.27 0 6.66 2.27 2.5 6.61 2.17 0 6.61 2.17 2.5 6.61 2.652 0 6.61 2.652 2.5 6.66 2.17 0 6.66 2.17 2.5 6.66 2.652 0 6.66 2.652 2.5 6.61 3.552 0 6.61 3.552 2.5 6.61 6.71 0 6.61 6.71 2.5 6.66 3.552 0 6.66 3.552 2.5 6.66 6.71 0 6.66 6.71 2.5 6.61 2.602 2.1 6.61 2.602 2.5 6.61 3.602 2.1 6.61 3.602 2.5 6.66 2.602 2.1 6.66 2.602 2.5 6.66 3.602 2.1 6.66 3.602 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="struct/room3/walls" vertex="6.61 0 0 6.61 0 2.5 6.61 0.05 0 6.61 0.05 2.5 11.15 0 0 11.15 0 2.5 11.15 0.05 0 11.15 0.05 2.5 6.61 2.17 0 6.61 2.17 2.5 6.61 2.22 0 6.61 2.22 2.5 7.495 2.17 0 7.495 2.17 2.5 7.495 2.22 0 7.495 2.22 2.5 8.395 2.17 0 8.395 2.17 2.5 8.395 2.22 0 8.395 2.22 2.5 11.15 2.17 0 11.15 2.17 2.5 11.15 2.22 0 11.15 2.22 2.5 7.445 2.17 2.1 7.445 2.17 2.5 7.445 2.22 2.1 7.445 2.22 2.5 8.445 2.17 2.1 8.445 2.17 2.5 8.445 2.22 2.1 8.445 2.22 2.5 6.66 -0.05 0 6.66 -0.05 2.5 6.66 2.27 0 6.66 2.27 2.5 6.71 -0.05 0 6.71 -0.05 2.5 6.71 2.27 0 6.71 2.27 2.5 11.05 -0.05 0 11.05 -0.05 2.5 11.05 2.27 0 11.05 2.27 2.5 11.1 -0.05 0 11.1 -0.05 2.5 11.1 2.27 0 11.1 2.27 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room4/walls" vertex="6.61 2.22 0 6.61 2.22 2.5 6.61 2.27 0 6.61 2.27 2.5 7.495 2.22 0 7.495 2.22 2.5 7.495 2.27 0 7.495 2.27 2.5 8.395 2.22 0 8.395 2.22 2.5 8.395 2.27 0 8.395 2.27 2.5 11.15 2.22 0 11.15 2.22 2.5 11.15 2.27 0 11.15 2.27 2.5 7.445 2.22 2.1 7.445 2.22 2.5 7.445 2.27 2.1 7.445 2.27 2.5 8.445 2.22 2.1 8.445 2.22 2.5 8.445 2.27 2.1 8.445 2.27 2.5 6.61 6.61 0 6.61 6.61 2.5 6.61 6.66 0 6.61 6.66 2.5 11.15 6.61 0 11.15 6.61 2.5 11.15 6.66 0 11.15 6.66 2.5 6.66 2.17 0 6.66 2.17 2.5 6.66 2.652 0 6.66 2.652 2.5 6.71 2.17 0 6.71 2.17 2.5 6.71 2.652 0 6.71 2.652 2.5 6.66 3.552 0 6.66 3.552 2.5 6.66 6.71 0 6.66 6.71 2.5 6.71 3.552 0 6.71 3.552 2.5 6.71 6.71 0 6.71 6.71 2.5 6.66 2.602 2.1 6.66 2.602 2.5 6.66 3.602 2.1 6.66 3.602 2.5 6.71 2.602 2.1 6.71 2.602 2.5 6.71 3.602 2.1 6.71 3.602 2.5 11.05 2.17 0 11.05 2.17 2.5 11.05 6.71 0 11.05 6.71 2.5 11.1 2.17 0 11.1 2.17 2.5 11.1 6.71 0 11.1 6.71 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 2.27 -0.05 0 2.27 -0.05 2.5 2.27 0 0 2.27 0 2.5 2.17 -0.05 0 2.17 -0.05 2.5 2.17 0 0 2.17 0 2.5 4.49 -0.05 0 4.49 -0.05 2.5 4.49 0 0 4.49 0 2.5 4.39 -0.05 0 4.39 -0.05 2.5 4.39 0 0 4.39 0 2.5 6.71 -0.05 0 6.71 -0.05 2.5 6.71 0 0 6.71 0 2.5 6.61 -0.05 0 6.61 -0.05 2.5 6.61 0 0 6.61 0 2.5 11.15 -0.05 0 11.15 -0.05 2.5 11.15 0 0 11.15 0 2.5 -0.05 6.66 0 -0.05 6.66 2.5 -0.05 6.71 0 -0.05 6.71 2.5 2.27 6.66 0 2.27 6.66 2.5 2.27 6.71 0 2.27 6.71 2.5 2.17 6.66 0 2.17 6.66 2.5 2.17 6.71 0 2.17 6.71 2.5 4.49 6.66 0 4.49 6.66 2.5 4.49 6.71 0 4.49 6.71 2.5 4.39 6.66 0 4.39 6.66 2.5 4.39 6.71 0 4.39 6.71 2.5 6.71 6.66 0 6.71 6.66 2.5 6.71 6.71 0 6.71 6.71 2.5 6.61 6.66 0 6.61 6.66 2.5 6.61 6.71 0 6.61 6.71 2.5 11.15 6.66 0 11.15 6.66 2.5 11.15 6.71 0 11.15 6.71 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 6.71 0 -0.05 6.71 2.5 0 -0.05 0 0 -0.05 2.5 0 6.71 0 0 6.71 2.5 11.1 -0.05 0 11.1 -0.05 2.5 11.1 2.27 0 11.1 2.27 2.5 11.15 -0.05 0 11.15 -0.05 2.5 11.15 2.27 0 11.15 2.27 2.5 11.1 2.17 0 11.1 2.17 2.5 11.1 6.71 0 11.1 6.71 2.5 11.15 2.17 0 11.15 2.17 2.5 11.15 6.71 0 11.15 6.71 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86"/>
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
    <mesh name="obj/counter/1/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/1/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/1/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/1/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/1/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="obj/tv/1/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/1/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/1/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="obj/couch/1/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/1/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/1/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/clock/0/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/0/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/cup/0/visual0" content_type="model/obj" file="meshes/cup_0_visual0.obj"/>
    <mesh name="obj/cup/0/visual1" content_type="model/obj" file="meshes/cup_0_visual1.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="6.55 4.33 0.1" pos="5.55 3.33 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="5.6 3.38 0.025" pos="5.55 3.33 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.16 0.05 1.25" pos="1.11 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.16 0.05 1.25" pos="3.33 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="1.16 0.05 1.25" pos="5.55 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="2.27 0.05 1.25" pos="8.88 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.4425 0.05 1.25" pos="7.0525 2.22 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="1.3775 0.05 1.25" pos="9.7725 2.22 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="1.16 0.05 1.25" pos="1.11 6.66 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="1.16 0.05 1.25" pos="3.33 6.66 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="1.16 0.05 1.25" pos="5.55 6.66 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="2.27 0.05 1.25" pos="8.88 6.66 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.05 3.38 1.25" pos="0 3.33 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.05 0.313 1.25" pos="2.22 0.263 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 2.617 1.25" pos="2.22 4.093 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 0.3705 1.25" pos="4.44 0.3205 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 2.5595 1.25" pos="4.44 4.1505 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 1.16 1.25" pos="6.66 1.11 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 0.241 1.25" pos="6.66 2.411 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 1.579 1.25" pos="6.66 5.131 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 1.16 1.25" pos="11.1 1.11 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 2.27 1.25" pos="11.1 4.44 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="1.11 3.33 0.005" pos="1.11 3.33 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.728 0.781 0.739 1"/>
    <geom name="struct/room0/walls" pos="-5.77316e-15 -1.77636e-14 -6.66134e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.9 0.82 1" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.11 3.33 0.005" pos="3.33 3.33 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.761 0.57 0.455 1"/>
    <geom name="struct/room1/walls" pos="-2.08722e-14 -2.08722e-14 -7.77156e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.9 0.84 0.84 1" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.11 3.33 0.005" pos="5.55 3.33 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.591 0.453 0.426 1"/>
    <geom name="struct/room2/walls" pos="-3.4639e-14 -2.08722e-14 -7.77156e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.85 0.91 0.84 1" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="2.22 1.11 0.005" pos="8.88 1.11 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.806 0.897 0.91 1"/>
    <geom name="struct/room3/walls" pos="-7.4607e-14 -9.10383e-15 -1.06581e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.88 0.78 1" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="2.22 2.22 0.005" pos="8.88 4.44 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.649 0.501 0.352 1"/>
    <geom name="struct/room4/walls" pos="-7.10543e-14 -3.64153e-14 -9.32587e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.8 0.84 0.86 1" mesh="struct/room4/walls"/>
    <geom name="struct/exterior/walls" pos="-4.9738e-14 -2.9754e-14 -1.04361e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="5.55 3.33 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="5.55 3.33 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="0.4015 0.8231 0">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.881 0.897 0.879 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.214 0.234 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.38 1.7946 0">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.794 0.624 0.433 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.813 0.803 0.764 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.821 0.834 0.861 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.391 2.6894 0">
      <body name="obj/oven/0/root">
        <geom name="obj/oven/0/visual0" pos="-3.98986e-17 8.47033e-21 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.728 0.744 0.761 1" mesh="obj/oven/0/visual0"/>
        <geom name="obj/oven/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.062 0.06 0.072 1" mesh="obj/oven/0/visual1"/>
        <geom name="obj/oven/0/col0" size="0.31 0.2962 0.4583" pos="-0.011 0 0.4583" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.38 3.3937 0">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.38 4.3904 0">
      <body name="obj/counter/1/root">
        <geom name="obj/counter/1/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.794 0.624 0.433 1" mesh="obj/counter/1/visual0"/>
        <geom name="obj/counter/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.813 0.803 0.764 1" mesh="obj/counter/1/visual1"/>
        <geom name="obj/counter/1/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.821 0.834 0.861 1" mesh="obj/counter/1/visual2"/>
        <geom name="obj/counter/1/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.5186 5.578 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.563 0.374 0.223 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.921 0.896 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.433 0.448 0.481 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.5063 3.263 0">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.328 0.223 0.143 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.06 0.06 0.071 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.099 0.109 0.15 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.1424 2.4638 0" quat="0 0 0 1">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.726 0.402 0.253 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.227 0.462 0.187 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.7933 1.8462 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.963 0.949 0.937 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.818 0.807 0.791 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.855 0.866 0.879 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.3058 0.38 0" quat="0.707107 0 0 0.707107">
      <body name="obj/sink/1/root">
        <geom name="obj/sink/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/1/visual0"/>
        <geom name="obj/sink/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/1/visual1"/>
        <geom name="obj/sink/1/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/1/visual2"/>
        <geom name="obj/sink/1/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/1/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.1575 5.6608 0">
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
    <frame pos="10.8137 4.44 0" quat="0 0 0 1">
      <body name="obj/tv/1/root">
        <geom name="obj/tv/1/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.328 0.223 0.143 1" mesh="obj/tv/1/visual0"/>
        <geom name="obj/tv/1/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.06 0.06 0.071 1" mesh="obj/tv/1/visual1"/>
        <geom name="obj/tv/1/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.099 0.109 0.15 1" mesh="obj/tv/1/visual2"/>
        <geom name="obj/tv/1/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/1/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.3576 6.133 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/couch/1/root">
        <geom name="obj/couch/1/visual0" pos="4.02456e-16 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.29 0.405 0.305 1" mesh="obj/couch/1/visual0"/>
        <geom name="obj/couch/1/visual1" pos="1.51788e-17 0 -2.88658e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.339 0.478 0.362 1" mesh="obj/couch/1/visual1"/>
        <geom name="obj/couch/1/visual2" pos="0 0 -2.63678e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.331 0.217 0.138 1" mesh="obj/couch/1/visual2"/>
        <geom name="obj/couch/1/col0" size="0.457 1.0234 0.26" pos="0 0 0.26" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col1" size="0.175 0.8434 0.158" pos="-0.282 0 0.678" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col2" size="0.457 0.09 0.055" pos="0 -0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col3" size="0.457 0.09 0.055" pos="0 0.9334 0.575" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.2098 2.5722 0" quat="0.707107 0 0 0.707107">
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
    <frame pos="6.8838 3.9343 0">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.8762 2.7914 0" quat="0 0 0 1">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.3857 2.0283 0.8879" quat="0.590232 0 0 -0.807234">
      <body name="obj/clock/0/root">
        <geom name="obj/clock/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.67 0.142 0.115 1" mesh="obj/clock/0/visual0"/>
        <geom name="obj/clock/0/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.951 0.945 0.905 1" mesh="obj/clock/0/visual1"/>
        <geom name="obj/clock/0/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.063 0.063 0.074 1" mesh="obj/clock/0/visual2"/>
        <geom name="obj/clock/0/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.4666 1.7014 0.8879" quat="0.874035 0 0 0.485863">
      <body name="obj/cup/0/root">
        <geom name="obj/cup/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.916 0.925 0.908 1" mesh="obj/cup/0/visual0"/>
        <geom name="obj/cup/0/visual1" pos="0 9.71445e-17 -5.27356e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.25 0.142 0.07 1" mesh="obj/cup/0/visual1"/>
        <geom name="obj/cup/0/col0" size="0.0413 0.0499" pos="0 -0.0182 0.0499" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.466 4.64 0.8879" quat="0.817465 0 0 0.575978">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.628 0.105 0.106 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.946 0.912 0.814 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
