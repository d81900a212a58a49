<mujoco model="Radley">
  <compiler angle="radian" meshdir="../../assets/furniture"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/couch/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/couch/1/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/bed/1/main"/>
    <default class="obj/tv/1/main"/>
    <default class="obj/chair/1/main"/>
    <default class="obj/bed/2/main"/>
    <default class="obj/tv/2/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/toilet/1/main"/>
    <default class="obj/sink/1/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/oven/0/main"/>
    <default class="obj/clock/0/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/bottle/0/main"/>
  </default>

  <asset>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 4.61 0 0 4.61 0 2.5 4.61 0.05 0 4.61 0.05 2.5 -0.05 4.51 0 -0.05 4.51 2.5 -0.05 4.56 0 -0.05 4.56 2.5 2.38 4.51 0 2.38 4.51 2.5 2.38 4.56 0 2.38 4.56 2.5 3.28 4.51 0 3.28 4.51 2.5 3.28 4.56 0 3.28 4.56 2.5 4.61 4.51 0 4.61 4.51 2.5 4.61 4.56 0 4.61 4.56 2.5 2.33 4.51 2.1 2.33 4.51 2.5 2.33 4.56 2.1 2.33 4.56 2.5 3.33 4.51 2.1 3.33 4.51 2.5 3.33 4.56 2.1 3.33 4.56 2.5 0 -0.05 0 0 -0.05 2.5 0 4.61 0 0 4.61 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 4.61 0 0.05 4.61 2.5 4.51 -0.05 0 4.51 -0.05 2.5 4.51 2.507 0 4.51 2.507 2.5 4.56 -0.05 0 4.56 -0.05 2.5 4.56 2.507 0 4.56 2.507 2.5 4.51 3.407 0 4.51 3.407 2.5 4.51 4.61 0 4.51 4.61 2.5 4.56 3.407 0 4.56 3.407 2.5 4.56 4.61 0 4.56 4.61 2.5 4.51 2.457 2.1 4.51 2.457 2.5 4.51 3.457 2.1 4.51 3.457 2.5 4.56 2.457 2.1 4.56 2.457 2.5 4.56 3.457 2.1 4.56 3.457 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room1/walls" vertex="4.51 0 0 4.51 0 2.5 4.51 0.05 0 4.51 0.05 2.5 6.89 0 0 6.89 0 2.5 6.89 0.05 0 6.89 0.05 2.5 4.51 4.51 0 4.51 4.51 2.5 4.51 4.56 0 4.51 4.56 2.5 6.89 4.51 0 6.89 4.51 2.5 6.89 4.56 0 6.89 4.56 2.5 4.56 -0.05 0 4.56 -0.05 2.5 4.56 2.507 0 4.56 2.507 2.5 4.61 -0.05 0 4.61 -0.05 2.5 4.61 2.507 0 4.61 2.507 2.5 4.56 3.407 0 4.56 3.407 2.5 4.56 4.61 0 4.56 4.61 2.5 4.61 3.407 0 4.61 3.407 2.5 4.61 4.61 0 4.61 4.61 2.5 4.56 2.457 2.1 4.56 2.457 2.5 4.56 3.457 2.1 4.56 3.457 2.5 4.61 2.457 2.1 4.61 2.457 2.5 4.61 3.457 2.1 4.61 3.457 2.5 6.79 -0.05 0 6.79 -0.05 2.5 6.79 4.61 0 6.79 4.61 2.5 6.84 -0.05 0 6.84 -0.05 2.5 6.84 4.61 0 6.84 4.61 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="6.79 0 0 6.79 0 2.5 6.79 0.05 0 6.79 0.05 2.5 9.17 0 0 9.17 0 2.5 9.17 0.05 0 9.17 0.05 2.5 6.79 4.51 0 6.79 4.51 2.5 6.79 4.56 0 6.79 4.56 2.5 7.645 4.51 0 7.645 4.51 2.5 7.645 4.56 0 7.645 4.56 2.5 8.545 4.51 0 8.545 4.51 2.5 8.545 4.56 0 8.545 4.56 2.5 9.17 4.51 0 9.17 4.51 2.5 9.17 4.56 0 9.17 4.56 2.5 7.595 4.51 2.1 7.595 4.51 2.5 7.595 4.56 2.1 7.595 4.56 2.5 8.595 4.51 2.1 8.595 4.51 2.5 8.595 4.56 2.1 8.595 4.56 2.5 6.84 -0.05 0 6.84 -0.05 2.5 6.84 4.61 0 6.84 4.61 2.5 6.89 -0.05 0 6.89 -0.05 2.5 6.89 4.61 0 6.89 4.61 2.5 9.07 -0.05 0 9.07 -0.05 2.5 9.07 4.61 0 9.07 4.61 2.5 9.12 -0.05 0 9.12 -0.05 2.5 9.12 4.61 0 9.12 4.61 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="-0.05 4.56 0 -0.05 4.56 2.5 -0.05 4.61 0 -0.05 4.61 2.5 2.38 4.56 0 2.38 4.56 2.5 2.38 4.61 0 2.38 4.61 2.5 3.28 4.56 0 3.28 4.56 2.5 3.28 4.61 0 3.28 4.61 2.5 4.61 4.56 0 4.61 4.56 2.5 4.61 4.61 0 4.61 4.61 2.5 2.33 4.56 2.1 2.33 4.56 2.5 2.33 4.61 2.1 2.33 4.61 2.5 3.33 4.56 2.1 3.33 4.56 2.5 3.33 4.61 2.1 3.33 4.61 2.5 4.51 4.56 0 4.51 4.56 2.5 4.51 4.61 0 4.51 4.61 2.5 6.89 4.56 0 6.89 4.56 2.5 6.89 4.61 0 6.89 4.61 2.5 -0.05 6.79 0 -0.05 6.79 2.5 -0.05 6.84 0 -0.05 6.84 2.5 3.181 6.79 0 3.181 6.79 2.5 3.181 6.84 0 3.181 6.84 2.5 4.081 6.79 0 4.081 6.79 2.5 4.081 6.84 0 4.081 6.84 2.5 6.89 6.79 0 6.89 6.79 2.5 6.89 6.84 0 6.89 6.84 2.5 3.131 6.79 2.1 3.131 6.79 2.5 3.131 6.84 2.1 3.131 6.84 2.5 4.131 6.79 2.1 4.131 6.79 2.5 4.131 6.84 2.1 4.131 6.84 2.5 0 4.51 0 0 4.51 2.5 0 6.89 0 0 6.89 2.5 0.05 4.51 0 0.05 4.51 2.5 0.05 6.89 0 0.05 6.89 2.5 6.79 4.51 0 6.79 4.51 2.5 6.79 5.059 0 6.79 5.059 2.5 6.84 4.51 0 6.84 4.51 2.5 6.84 5.059 0 6.84 5.059 2.5 6.79 5.959 0 6.79 5.959 2.5 6.79 6.89 0 6.79 6.89 2.5 6.84 5.959 0 6.84 5.959 2.5 6.84 6.89 0 6.84 6.89 2.5 6.79 5.009 2.1 6.79 5.009 2.5 6.79 6.009 2.1 6.79 6.009 2.5 6.84 5.009 2.1 6.84 5.009 2.5 6.84 6.009 2.1 6.84 6.009 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86"/>
    <mesh name="struct/room4/walls" vertex="-0.05 6.84 0 -0.05 6.84 2.5 -0.05 6.89 0 -0.05 6.89 2.5 3.181 6.84 0 3.181 6.84 2.5 3.181 6.89 0 3.181 6.89 2.5 4.081 6.84 0 4.081 6.84 2.5 4.081 6.89 0 4.081 6.89 2.5 6.89 6.84 0 6.89 6.84 2.5 6.89 6.89 0 6.89 6.89 2.5 3.131 6.84 2.1 3.131 6.84 2.5 3.131 6.89 2.1 3.131 6.89 2.5 4.131 6.84 2.1 4.131 6.84 2.5 4.131 6.89 2.1 4.131 6.89 2.5 -0.05 9.07 0 -0.05 9.07 2.5 -0.05 9.12 0 -0.05 9.12 2.5 0.44 9.07 0 0.44 9.07 2.5 0.44 9.12 0 0.44 9.12 2.5 1.34 9.07 0 1.34 9.07 2.5 1.34 9.12 0 1.34 9.12 2.5 2.33 9.07 0 2.33 9.07 2.5 2.33 9.12 0 2.33 9.12 2.5 0.39 9.07 2.1 0.39 9.07 2.5 0.39 9.12 2.1 0.39 9.12 2.5 1.39 9.07 2.1 1.39 9.07 2.5 1.39 9.12 2.1 1.39 9.12 2.5 2.23 9.07 0 2.23 9.07 2.5 2.23 9.12 0 2.23 9.12 2.5 6.89 9.07 0 6.89 9.07 2.5 6.89 9.12 0 6.89 9.12 2.5 0 6.79 0 0 6.79 2.5 0 9.17 0 0 9.17 2.5 0.05 6.79 0 0.05 6.79 2.5 0.05 9.17 0 0.05 9.17 2.5 6.79 6.79 0 6.79 6.79 2.5 6.79 9.17 0 6.79 9.17 2.5 6.84 6.79 0 6.84 6.79 2.5 6.84 9.17 0 6.84 9.17 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="struct/room5/walls" vertex="-0.05 9.12 0 -0.05 9.12 2.5 -0.05 9.17 0 -0.05 9.17 2.5 0.44 9.12 0 0.44 9.12 2.5 0.44 9.17 0 0.44 9.17 2.5 1.34 9.12 0 1.34 9.12 2.5 1.34 9.17 0 1.34 9.17 2.5 2.33 9.12 0 2.33 9.12 2.5 2.33 9.17 0 2.33 9.17 2.5 0.39 9.12 2.1 0.39 9.12 2.5 0.39 9.17 2.1 0.39 9.17 2.5 1.39 9.12 2.1 1.39 9.12 2.5 1.39 9.17 2.1 1.39 9.17 2.5 -0.05 11.35 0 -0.05 11.35 2.5 -0.05 11.4 0 -0.05 11.4 2.5 2.33 11.35 0 2.33 11.35 2.5 2.33 11.4 0 2.33 11.4 2.5 0 9.07 0 0 9.07 2.5 0 11.45 0 0 11.45 2.5 0.05 9.07 0 0.05 9.07 2.5 0.05 11.45 0 0.05 11.45 2.5 2.23 9.07 0 2.23 9.07 2.5 2.23 11.45 0 2.23 11.45 2.5 2.28 9.07 0 2.28 9.07 2.5 2.28 11.45 0 2.28 11.45 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room6/walls" vertex="2.23 9.12 0 2.23 9.12 2.5 2.23 9.17 0 2.23 9.17 2.5 6.89 9.12 0 6.89 9.12 2.5 6.89 9.17 0 6.89 9.17 2.5 2.23 11.35 0 2.23 11.35 2.5 2.23 11.4 0 2.23 11.4 2.5 6.89 11.35 0 6.89 11.35 2.5 6.89 11.4 0 6.89 11.4 2.5 2.28 9.07 0 2.28 9.07 2.5 2.28 11.45 0 2.28 11.45 2.5 2.33 9.07 0 2.33 9.07 2.5 2.33 11.45 0 2.33 11.45 2.5 6.79 9.07 0 6.79 9.07 2.5 6.79 9.822 0 6.79 9.822 2.5 6.84 9.07 0 6.84 9.07 2.5 6.84 9.822 0 6.84 9.822 2.5 6.79 10.722 0 6.79 10.722 2.5 6.79 11.45 0 6.79 11.45 2.5 6.84 10.722 0 6.84 10.722 2.5 6.84 11.45 0 6.84 11.45 2.5 6.79 9.772 2.1 6.79 9.772 2.5 6.79 10.772 2.1 6.79 10.772 2.5 6.84 9.772 2.1 6.84 9.772 2.5 6.84 10.772 2.1 6.84 10.772 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room7/walls" vertex="6.79 4.56 0 6.79 4.56 2.5 6.79 4.61 0 6.79 4.61 2.5 7.645 4.56 0 7.645 4.56 2.5 7.645 4.61 0 7.645 4.61 2.5 8.545 4.56 0 8.545 4.56 2.5 8.545 4.61 0 8.545 4.61 2.5 9.17 4.56 0 9.17 4.56 2.5 9.17 4.61 0 9.17 4.61 2.5 7.595 4.56 2.1 7.595 4.56 2.5 7.595 4.61 2.1 7.595 4.61 2.5 8.595 4.56 2.1 8.595 4.56 2.5 8.595 4.61 2.1 8.595 4.61 2.5 6.79 11.35 0 6.79 11.35 2.5 6.79 11.4 0 6.79 11.4 2.5 9.17 11.35 0 9.17 11.35 2.5 9.17 11.4 0 9.17 11.4 2.5 6.84 4.51 0 6.84 4.51 2.5 6.84 5.059 0 6.84 5.059 2.5 6.89 4.51 0 6.89 4.51 2.5 6.89 5.059 0 6.89 5.059 2.5 6.84 5.959 0 6.84 5.959 2.5 6.84 6.89 0 6.84 6.89 2.5 6.89 5.959 0 6.89 5.959 2.5 6.89 6.89 0 6.89 6.89 2.5 6.84 5.009 2.1 6.84 5.009 2.5 6.84 6.009 2.1 6.84 6.009 2.5 6.89 5.009 2.1 6.89 5.009 2.5 6.89 6.009 2.1 6.89 6.009 2.5 6.84 6.79 0 6.84 6.79 2.5 6.84 9.17 0 6.84 9.17 2.5 6.89 6.79 0 6.89 6.79 2.5 6.89 9.17 0 6.89 9.17 2.5 6.84 9.07 0 6.84 9.07 2.5 6.84 9.822 0 6.84 9.822 2.5 6.89 9.07 0 6.89 9.07 2.5 6.89 9.822 0 6.89 9.822 2.5 6.84 10.722 0 6.84 10.722 2.5 6.84 11.45 0 6.84 11.45 2.5 6.89 10.722 0 6.89 10.722 2.5 6.89 11.45 0 6.89 11.45 2.5 6.84 9.772 2.1 6.84 9.772 2.5 6.84 10.772 2.1 6.84 10.772 2.5 6.89 9.772 2.1 6.89 9.772 2.5 6.89 10.772 2.1 6.89 10.772 2.5 9.07 4.51 0 9.07 4.51 2.5 9.07 11.45 0 9.07 11.45 2.5 9.12 4.51 0 9.12 4.51 2.5 9.12 11.45 0 9.12 11.45 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 4.61 -0.05 0 4.61 -0.05 2.5 4.61 0 0 4.61 0 2.5 4.51 -0.05 0 4.51 -0.05 2.5 4.51 0 0 4.51 0 2.5 6.89 -0.05 0 6.89 -0.05 2.5 6.89 0 0 6.89 0 2.5 6.79 -0.05 0 6.79 -0.05 2.5 6.79 0 0 6.79 0 2.5 9.17 -0.05 0 9.17 -0.05 2.5 9.17 0 0 9.17 0 2.5 -0.05 11.4 0 -0.05 11.4 2.5 -0.05 11.45 0 -0.05 11.45 2.5 2.33 11.4 0 2.33 11.4 2.5 2.33 11.45 0 2.33 11.45 2.5 2.23 11.4 0 2.23 11.4 2.5 2.23 11.45 0 2.23 11.45 2.5 6.89 11.4 0 6.89 11.4 2.5 6.89 11.45 0 6.89 11.45 2.5 6.79 11.4 0 6.79 11.4 2.5 6.79 11.45 0 6.79 11.45 2.5 9.17 11.4 0 9.17 11.4 2.5 9.17 11.45 0 9.17 11.45 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 4.61 0 -0.05 4.61 2.5 0 -0.05 0 0 -0.05 2.5 0 4.61 0 0 4.61 2.5 -0.05 4.51 0 -0.05 4.51 2.5 -0.05 6.89 0 -0.05 6.89 2.5 0 4.51 0 0 4.51 2.5 0 6.89 0 0 6.89 2.5 -0.05 6.79 0 -0.05 6.79 2.5 -0.05 9.17 0 -0.05 9.17 2.5 0 6.79 0 0 6.79 2.5 0 9.17 0 0 9.17 2.5 -0.05 9.07 0 -0.05 9.07 2.5 -0.05 11.45 0 -0.05 11.45 2.5 0 9.07 0 0 9.07 2.5 0 11.45 0 0 11.45 2.5 9.12 -0.05 0 9.12 -0.05 2.5 9.12 4.61 0 9.12 4.61 2.5 9.17 -0.05 0 9.17 -0.05 2.5 9.17 4.61 0 9.17 4.61 2.5 9.12 4.51 0 9.12 4.51 2.5 9.12 11.45 0 9.12 11.45 2.5 9.17 4.51 0 9.17 4.51 2.5 9.17 11.45 0 9.17 11.45 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/couch/1/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/1/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/1/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="obj/tv/1/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/1/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/1/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/1/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="obj/bed/2/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/2/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/2/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="obj/tv/2/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/2/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/2/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/toilet/1/visual0" content_type="model/obj" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="obj/toilet/1/visual1" content_type="model/obj" file="meshes/toilet_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/1/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/oven/0/visual0" content_type="model/obj" file="meshes/oven_0_visual0.obj"/>
    <mesh name="obj/oven/0/visual1" content_type="model/obj" file="meshes/oven_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/0/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="5.56 6.7 0.1" pos="4.56 5.7 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="4.61 5.75 0.025" pos="4.56 5.7 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="2.33 0.05 1.25" pos="2.28 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.19 0.05 1.25" pos="5.7 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="1.19 0.05 1.25" pos="7.98 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="1.215 0.05 1.25" pos="1.165 4.56 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.665 0.05 1.25" pos="3.945 4.56 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="1.19 0.05 1.25" pos="5.7 4.56 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.4275 0.05 1.25" pos="7.2175 4.56 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.3125 0.05 1.25" pos="8.8575 4.56 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="1.6155 0.05 1.25" pos="1.5655 6.84 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="1.4045 0.05 1.25" pos="5.4855 6.84 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.245 0.05 1.25" pos="0.195 9.12 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.495 0.05 1.25" pos="1.835 9.12 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="2.33 0.05 1.25" pos="4.56 9.12 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="1.19 0.05 1.25" pos="1.14 11.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="2.33 0.05 1.25" pos="4.56 11.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="1.19 0.05 1.25" pos="7.98 11.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 2.33 1.25" pos="0 2.28 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 1.19 1.25" pos="0 5.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 1.19 1.25" pos="0 7.98 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 1.19 1.25" pos="0 10.26 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 1.19 1.25" pos="2.28 10.26 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="0.05 1.2785 1.25" pos="4.56 1.2285 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 0.6015 1.25" pos="4.56 4.0085 1.25" type="box" group="3"/>
    <geom name="struct/wall/col23" size="0.05 2.33 1.25" pos="6.84 2.28 1.25" type="box" group="3"/>
    <geom name="struct/wall/col24" size="0.05 0.2745 1.25" pos="6.84 4.7845 1.25" type="box" group="3"/>
    <geom name="struct/wall/col25" size="0.05 0.4655 1.25" pos="6.84 6.4245 1.25" type="box" group="3"/>
    <geom name="struct/wall/col26" size="0.05 1.19 1.25" pos="6.84 7.98 1.25" type="box" group="3"/>
    <geom name="struct/wall/col27" size="0.05 0.376 1.25" pos="6.84 9.446 1.25" type="box" group="3"/>
    <geom name="struct/wall/col28" size="0.05 0.364 1.25" pos="6.84 11.086 1.25" type="box" group="3"/>
    <geom name="struct/wall/col29" size="0.05 2.33 1.25" pos="9.12 2.28 1.25" type="box" group="3"/>
    <geom name="struct/wall/col30" size="0.05 3.47 1.25" pos="9.12 7.98 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="2.28 2.28 0.005" pos="2.28 2.28 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.628 0.441 0.34 1"/>
    <geom name="struct/room0/walls" pos="-2.17604e-14 -2.13163e-14 -1.24345e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.95 0.93 0.88 1" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.14 2.28 0.005" pos="5.7 2.28 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.718 0.535 0.375 1"/>
    <geom name="struct/room1/walls" pos="-3.81917e-14 -1.5099e-14 -8.65974e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.85 0.91 0.84 1" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.14 2.28 0.005" pos="7.98 2.28 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.695 0.609 0.375 1"/>
    <geom name="struct/room2/walls" pos="-4.9738e-14 -1.33227e-14 -8.88178e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.88 0.85 0.93 1" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="3.42 1.14 0.005" pos="3.42 5.7 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.577 0.481 0.472 1"/>
    <geom name="struct/room3/walls" pos="-2.57572e-14 -4.52971e-14 -1.02141e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.9 0.84 0.84 1" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="3.42 1.14 0.005" pos="3.42 7.98 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.76 0.617 0.417 1"/>
    <geom name="struct/room4/walls" pos="-3.06422e-14 -7.10543e-14 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.8 0.84 0.86 1" mesh="struct/room4/walls"/>
    <geom name="struct/room5/floor" size="1.14 1.14 0.005" pos="1.14 10.26 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.792 0.84 0.855 1"/>
    <geom name="struct/room5/walls" pos="-1.02141e-14 -9.23706e-14 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.82 0.88 0.92 1" mesh="struct/room5/walls"/>
    <geom name="struct/room6/floor" size="2.28 1.14 0.005" pos="4.56 10.26 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.802 0.856 0.837 1"/>
    <geom name="struct/room6/walls" pos="-3.73035e-14 -8.70415e-14 -1.06581e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.9 0.82 1" mesh="struct/room6/walls"/>
    <geom name="struct/room7/floor" size="1.14 3.42 0.005" pos="7.98 7.98 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.705 0.727 0.727 1"/>
    <geom name="struct/room7/walls" pos="-5.68434e-14 -5.86198e-14 -8.65974e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.88 0.78 1" mesh="struct/room7/walls"/>
    <geom name="struct/exterior/walls" pos="-2.39808e-14 -3.01981e-14 -7.10543e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="4.56 5.7 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="4.56 5.7 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="3.2233 0.4975 0" quat="0.707107 0 0 0.707107">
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
    <frame pos="1.54 4.29 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.224 0.225 0.243 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.101 0.111 0.151 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.527 1.2459 0">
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
    <frame pos="4.2324 4.2212 0">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.726 0.402 0.253 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.227 0.462 0.187 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.5775 1.082 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.563 0.374 0.223 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.921 0.896 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.433 0.448 0.481 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.3909 3.0186 0" quat="0 0 0 1">
      <body name="obj/chair/0/root">
        <geom name="obj/chair/0/visual0" pos="4.02456e-16 0 -3.16414e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.45 0.471 0.496 1" mesh="obj/chair/0/visual0"/>
        <geom name="obj/chair/0/visual1" pos="2.01228e-16 0 -4.44089e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.487 0.508 0.541 1" mesh="obj/chair/0/visual1"/>
        <geom name="obj/chair/0/visual2" pos="7.11874e-18 0 -3.46945e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.33 0.22 0.139 1" mesh="obj/chair/0/visual2"/>
        <geom name="obj/chair/0/col0" size="0.3791 0.3852 0.225" pos="0 0 0.225" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col1" size="0.08 0.3852 0.1966" pos="-0.2991 0 0.6466" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col2" size="0.2991 0.07 0.085" pos="0.08 -0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/0/col3" size="0.2991 0.07 0.085" pos="0.08 0.3152 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.5862 4.3062 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.5599 1.0503 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.876 0.854 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.707 0.644 0.547 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.1263 1.529 0">
      <body name="obj/tv/1/root">
        <geom name="obj/tv/1/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.328 0.223 0.143 1" mesh="obj/tv/1/visual0"/>
        <geom name="obj/tv/1/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.06 0.06 0.071 1" mesh="obj/tv/1/visual1"/>
        <geom name="obj/tv/1/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.099 0.109 0.15 1" mesh="obj/tv/1/visual2"/>
        <geom name="obj/tv/1/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/1/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.7678 3.1401 0" quat="0 0 0 1">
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
    <frame pos="5.758 7.98 0" quat="0 0 0 1">
      <body name="obj/bed/2/root">
        <geom name="obj/bed/2/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.563 0.374 0.223 1" mesh="obj/bed/2/visual0"/>
        <geom name="obj/bed/2/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.921 0.896 1" mesh="obj/bed/2/visual1"/>
        <geom name="obj/bed/2/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.433 0.448 0.481 1" mesh="obj/bed/2/visual2"/>
        <geom name="obj/bed/2/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/2/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.0672 7.1263 0" quat="0.707107 0 0 0.707107">
      <body name="obj/tv/2/root">
        <geom name="obj/tv/2/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.328 0.223 0.143 1" mesh="obj/tv/2/visual0"/>
        <geom name="obj/tv/2/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.06 0.06 0.071 1" mesh="obj/tv/2/visual1"/>
        <geom name="obj/tv/2/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.099 0.109 0.15 1" mesh="obj/tv/2/visual2"/>
        <geom name="obj/tv/2/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/2/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.9062 10.8145 0" quat="0 0 0 1">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.963 0.949 0.937 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.818 0.807 0.791 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.855 0.866 0.879 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.6387 11.02 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.5279 10.9867 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/toilet/1/root">
        <geom name="obj/toilet/1/visual0" pos="2.77556e-16 1.13659e-17 -1.16573e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.961 0.936 1" mesh="obj/toilet/1/visual0"/>
        <geom name="obj/toilet/1/visual1" pos="-4.23273e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.973 0.971 0.958 1" mesh="obj/toilet/1/visual1"/>
        <geom name="obj/toilet/1/col0" size="0.2483 0.1839 0.22" pos="0.09 0 0.22" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/1/col1" size="0.0975 0.205 0.2041" pos="-0.2458 0 0.5841" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.3143 11.02 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/sink/1/root">
        <geom name="obj/sink/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/1/visual0"/>
        <geom name="obj/sink/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/1/visual1"/>
        <geom name="obj/sink/1/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/1/visual2"/>
        <geom name="obj/sink/1/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/1/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.6188 9.4477 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.726 0.402 0.253 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.227 0.462 0.187 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.7185 6.3597 0" quat="0 0 0 1">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.881 0.897 0.879 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.214 0.234 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.74 7.3312 0" quat="0 0 0 1">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.794 0.624 0.433 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.813 0.803 0.764 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.821 0.834 0.861 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.729 8.226 0" quat="0 0 0 1">
      <body name="obj/oven/0/root">
        <geom name="obj/oven/0/visual0" pos="-3.98986e-17 8.47033e-21 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.728 0.744 0.761 1" mesh="obj/oven/0/visual0"/>
        <geom name="obj/oven/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.062 0.06 0.072 1" mesh="obj/oven/0/visual1"/>
        <geom name="obj/oven/0/col0" size="0.31 0.2962 0.4583" pos="-0.011 0 0.4583" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.8354 7.028 0.8879" quat="0.694875 0 0 -0.71913">
      <body name="obj/clock/0/root">
        <geom name="obj/clock/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.67 0.142 0.115 1" mesh="obj/clock/0/visual0"/>
        <geom name="obj/clock/0/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.951 0.945 0.905 1" mesh="obj/clock/0/visual1"/>
        <geom name="obj/clock/0/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.063 0.063 0.074 1" mesh="obj/clock/0/visual2"/>
        <geom name="obj/clock/0/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.7244 7.534 0.8879" quat="0.916061 0 0 0.401038">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.628 0.105 0.106 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.946 0.912 0.814 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.6943 7.2674 0.8879" quat="0.957497 0 0 -0.288443">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.869 0.844 0.766 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.7975 7.7434 0.8879" quat="0.644253 0 0 0.764812">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.151 0.406 0.199 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.955 0.921 0.84 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.815 0.81 0.836 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
