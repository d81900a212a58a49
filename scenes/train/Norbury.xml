<mujoco model="Norbury">
  <compiler angle="radian" meshdir="../../assets/furniture"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/bed/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/bed/1/main"/>
    <default class="obj/potted_plant/2/main"/>
    <default class="obj/bed/2/main"/>
    <default class="obj/couch/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="obj/potted_plant/3/main"/>
    <default class="obj/chair/2/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="obj/vase/1/main"/>
    <default class="obj/book/0/main"/>
  </default>

  <asset>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 2.18 0 0 2.18 0 2.5 2.18 0.05 0 2.18 0.05 2.5 -0.05 4.21 0 -0.05 4.21 2.5 -0.05 4.26 0 -0.05 4.26 2.5 2.18 4.21 0 2.18 4.21 2.5 2.18 4.26 0 2.18 4.26 2.5 0 -0.05 0 0 -0.05 2.5 0 4.31 0 0 4.31 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 4.31 0 0.05 4.31 2.5 2.08 -0.05 0 2.08 -0.05 2.5 2.08 0.828 0 2.08 0.828 2.5 2.13 -0.05 0 2.13 -0.05 2.5 2.13 0.828 0 2.13 0.828 2.5 2.08 1.728 0 2.08 1.728 2.5 2.08 2.18 0 2.08 2.18 2.5 2.13 1.728 0 2.13 1.728 2.5 2.13 2.18 0 2.13 2.18 2.5 2.08 0.778 2.1 2.08 0.778 2.5 2.08 1.778 2.1 2.08 1.778 2.5 2.13 0.778 2.1 2.13 0.778 2.5 2.13 1.778 2.1 2.13 1.778 2.5 2.08 2.08 0 2.08 2.08 2.5 2.08 4.31 0 2.08 4.31 2.5 2.13 2.08 0 2.13 2.08 2.5 2.13 4.31 0 2.13 4.31 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room1/walls" vertex="-0.05 4.26 0 -0.05 4.26 2.5 -0.05 4.31 0 -0.05 4.31 2.5 2.18 4.26 0 2.18 4.26 2.5 2.18 4.31 0 2.18 4.31 2.5 -0.05 8.47 0 -0.05 8.47 2.5 -0.05 8.52 0 -0.05 8.52 2.5 0.76 8.47 0 0.76 8.47 2.5 0.76 8.52 0 0.76 8.52 2.5 1.66 8.47 0 1.66 8.47 2.5 1.66 8.52 0 1.66 8.52 2.5 2.18 8.47 0 2.18 8.47 2.5 2.18 8.52 0 2.18 8.52 2.5 0.71 8.47 2.1 0.71 8.47 2.5 0.71 8.52 2.1 0.71 8.52 2.5 1.71 8.47 2.1 1.71 8.47 2.5 1.71 8.52 2.1 1.71 8.52 2.5 0 4.21 0 0 4.21 2.5 0 8.57 0 0 8.57 2.5 0.05 4.21 0 0.05 4.21 2.5 0.05 8.57 0 0.05 8.57 2.5 2.08 4.21 0 2.08 4.21 2.5 2.08 8.57 0 2.08 8.57 2.5 2.13 4.21 0 2.13 4.21 2.5 2.13 8.57 0 2.13 8.57 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="2.08 0 0 2.08 0 2.5 2.08 0.05 0 2.08 0.05 2.5 8.57 0 0 8.57 0 2.5 8.57 0.05 0 8.57 0.05 2.5 2.08 2.08 0 2.08 2.08 2.5 2.08 2.13 0 2.08 2.13 2.5 4.95 2.08 0 4.95 2.08 2.5 4.95 2.13 0 4.95 2.13 2.5 5.85 2.08 0 5.85 2.08 2.5 5.85 2.13 0 5.85 2.13 2.5 8.57 2.08 0 8.57 2.08 2.5 8.57 2.13 0 8.57 2.13 2.5 4.9 2.08 2.1 4.9 2.08 2.5 4.9 2.13 2.1 4.9 2.13 2.5 5.9 2.08 2.1 5.9 2.08 2.5 5.9 2.13 2.1 5.9 2.13 2.5 2.13 -0.05 0 2.13 -0.05 2.5 2.13 0.828 0 2.13 0.828 2.5 2.18 -0.05 0 2.18 -0.05 2.5 2.18 0.828 0 2.18 0.828 2.5 2.13 1.728 0 2.13 1.728 2.5 2.13 2.18 0 2.13 2.18 2.5 2.18 1.728 0 2.18 1.728 2.5 2.18 2.18 0 2.18 2.18 2.5 2.13 0.778 2.1 2.13 0.778 2.5 2.13 1.778 2.1 2.13 1.778 2.5 2.18 0.778 2.1 2.18 0.778 2.5 2.18 1.778 2.1 2.18 1.778 2.5 8.47 -0.05 0 8.47 -0.05 2.5 8.47 2.18 0 8.47 2.18 2.5 8.52 -0.05 0 8.52 -0.05 2.5 8.52 2.18 0 8.52 2.18 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room3/walls" vertex="2.08 2.13 0 2.08 2.13 2.5 2.08 2.18 0 2.08 2.18 2.5 4.95 2.13 0 4.95 2.13 2.5 4.95 2.18 0 4.95 2.18 2.5 5.85 2.13 0 5.85 2.13 2.5 5.85 2.18 0 5.85 2.18 2.5 8.57 2.13 0 8.57 2.13 2.5 8.57 2.18 0 8.57 2.18 2.5 4.9 2.13 2.1 4.9 2.13 2.5 4.9 2.18 2.1 4.9 2.18 2.5 5.9 2.13 2.1 5.9 2.13 2.5 5.9 2.18 2.1 5.9 2.18 2.5 2.08 4.21 0 2.08 4.21 2.5 2.08 4.26 0 2.08 4.26 2.5 4.31 4.21 0 4.31 4.21 2.5 4.31 4.26 0 4.31 4.26 2.5 4.21 4.21 0 4.21 4.21 2.5 4.21 4.26 0 4.21 4.26 2.5 6.411 4.21 0 6.411 4.21 2.5 6.411 4.26 0 6.411 4.26 2.5 7.311 4.21 0 7.311 4.21 2.5 7.311 4.26 0 7.311 4.26 2.5 8.57 4.21 0 8.57 4.21 2.5 8.57 4.26 0 8.57 4.26 2.5 6.361 4.21 2.1 6.361 4.21 2.5 6.361 4.26 2.1 6.361 4.26 2.5 7.361 4.21 2.1 7.361 4.21 2.5 7.361 4.26 2.1 7.361 4.26 2.5 2.13 2.08 0 2.13 2.08 2.5 2.13 4.31 0 2.13 4.31 2.5 2.18 2.08 0 2.18 2.08 2.5 2.18 4.31 0 2.18 4.31 2.5 8.47 2.08 0 8.47 2.08 2.5 8.47 4.31 0 8.47 4.31 2.5 8.52 2.08 0 8.52 2.08 2.5 8.52 4.31 0 8.52 4.31 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="struct/room4/walls" vertex="2.08 4.26 0 2.08 4.26 2.5 2.08 4.31 0 2.08 4.31 2.5 4.31 4.26 0 4.31 4.26 2.5 4.31 4.31 0 4.31 4.31 2.5 2.08 8.47 0 2.08 8.47 2.5 2.08 8.52 0 2.08 8.52 2.5 2.674 8.47 0 2.674 8.47 2.5 2.674 8.52 0 2.674 8.52 2.5 3.574 8.47 0 3.574 8.47 2.5 3.574 8.52 0 3.574 8.52 2.5 4.31 8.47 0 4.31 8.47 2.5 4.31 8.52 0 4.31 8.52 2.5 2.624 8.47 2.1 2.624 8.47 2.5 2.624 8.52 2.1 2.624 8.52 2.5 3.624 8.47 2.1 3.624 8.47 2.5 3.624 8.52 2.1 3.624 8.52 2.5 2.13 4.21 0 2.13 4.21 2.5 2.13 8.57 0 2.13 8.57 2.5 2.18 4.21 0 2.18 4.21 2.5 2.18 8.57 0 2.18 8.57 2.5 4.21 4.21 0 4.21 4.21 2.5 4.21 8.57 0 4.21 8.57 2.5 4.26 4.21 0 4.26 4.21 2.5 4.26 8.57 0 4.26 8.57 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room5/walls" vertex="4.21 4.26 0 4.21 4.26 2.5 4.21 4.31 0 4.21 4.31 2.5 6.411 4.26 0 6.411 4.26 2.5 6.411 4.31 0 6.411 4.31 2.5 7.311 4.26 0 7.311 4.26 2.5 7.311 4.31 0 7.311 4.31 2.5 8.57 4.26 0 8.57 4.26 2.5 8.57 4.31 0 8.57 4.31 2.5 6.361 4.26 2.1 6.361 4.26 2.5 6.361 4.31 2.1 6.361 4.31 2.5 7.361 4.26 2.1 7.361 4.26 2.5 7.361 4.31 2.1 7.361 4.31 2.5 4.21 8.47 0 4.21 8.47 2.5 4.21 8.52 0 4.21 8.52 2.5 5.554 8.47 0 5.554 8.47 2.5 5.554 8.52 0 5.554 8.52 2.5 6.454 8.47 0 6.454 8.47 2.5 6.454 8.52 0 6.454 8.52 2.5 8.57 8.47 0 8.57 8.47 2.5 8.57 8.52 0 8.57 8.52 2.5 5.504 8.47 2.1 5.504 8.47 2.5 5.504 8.52 2.1 5.504 8.52 2.5 6.504 8.47 2.1 6.504 8.47 2.5 6.504 8.52 2.1 6.504 8.52 2.5 4.26 4.21 0 4.26 4.21 2.5 4.26 8.57 0 4.26 8.57 2.5 4.31 4.21 0 4.31 4.21 2.5 4.31 8.57 0 4.31 8.57 2.5 8.47 4.21 0 8.47 4.21 2.5 8.47 8.57 0 8.47 8.57 2.5 8.52 4.21 0 8.52 4.21 2.5 8.52 8.57 0 8.52 8.57 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room6/walls" vertex="-0.05 8.52 0 -0.05 8.52 2.5 -0.05 8.57 0 -0.05 8.57 2.5 0.76 8.52 0 0.76 8.52 2.5 0.76 8.57 0 0.76 8.57 2.5 1.66 8.52 0 1.66 8.52 2.5 1.66 8.57 0 1.66 8.57 2.5 2.18 8.52 0 2.18 8.52 2.5 2.18 8.57 0 2.18 8.57 2.5 0.71 8.52 2.1 0.71 8.52 2.5 0.71 8.57 2.1 0.71 8.57 2.5 1.71 8.52 2.1 1.71 8.52 2.5 1.71 8.57 2.1 1.71 8.57 2.5 2.08 8.52 0 2.08 8.52 2.5 2.08 8.57 0 2.08 8.57 2.5 2.674 8.52 0 2.674 8.52 2.5 2.674 8.57 0 2.674 8.57 2.5 3.574 8.52 0 3.574 8.52 2.5 3.574 8.57 0 3.574 8.57 2.5 4.31 8.52 0 4.31 8.52 2.5 4.31 8.57 0 4.31 8.57 2.5 2.624 8.52 2.1 2.624 8.52 2.5 2.624 8.57 2.1 2.624 8.57 2.5 3.624 8.52 2.1 3.624 8.52 2.5 3.624 8.57 2.1 3.624 8.57 2.5 4.21 8.52 0 4.21 8.52 2.5 4.21 8.57 0 4.21 8.57 2.5 5.554 8.52 0 5.554 8.52 2.5 5.554 8.57 0 5.554 8.57 2.5 6.454 8.52 0 6.454 8.52 2.5 6.454 8.57 0 6.454 8.57 2.5 8.57 8.52 0 8.57 8.52 2.5 8.57 8.57 0 8.57 8.57 2.5 5.504 8.52 2.1 5.504 8.52 2.5 5.504 8.57 2.1 5.504 8.57 2.5 6.504 8.52 2.1 6.504 8.52 2.5 6.504 8.57 2.1 6.504 8.57 2.5 -0.05 10.6 0 -0.05 10.6 2.5 -0.05 10.65 0 -0.05 10.65 2.5 8.57 10.6 0 8.57 10.6 2.5 8.57 10.65 0 8.57 10.65 2.5 0 8.47 0 0 8.47 2.5 0 10.7 0 0 10.7 2.5 0.05 8.47 0 0.05 8.47 2.5 0.05 10.7 0 0.05 10.7 2.5 8.47 8.47 0 8.47 8.47 2.5 8.47 10.7 0 8.47 10.7 2.5 8.52 8.47 0 8.52 8.47 2.5 8.52 10.7 0 8.52 10.7 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 2.18 -0.05 0 2.18 -0.05 2.5 2.18 0 0 2.18 0 2.5 2.08 -0.05 0 2.08 -0.05 2.5 2.08 0 0 2.08 0 2.5 8.57 -0.05 0 8.57 -0.05 2.5 8.57 0 0 8.57 0 2.5 -0.05 10.65 0 -0.05 10.65 2.5 -0.05 10.7 0 -0.05 10.7 2.5 8.57 10.65 0 8.57 10.65 2.5 8.57 10.7 0 8.57 10.7 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 4.31 0 -0.05 4.31 2.5 0 -0.05 0 0 -0.05 2.5 0 4.31 0 0 4.31 2.5 -0.05 4.21 0 -0.05 4.21 2.5 -0.05 8.57 0 -0.05 8.57 2.5 0 4.21 0 0 4.21 2.5 0 8.57 0 0 8.57 2.5 -0.05 8.47 0 -0.05 8.47 2.5 -0.05 10.7 0 -0.05 10.7 2.5 0 8.47 0 0 8.47 2.5 0 10.7 0 0 10.7 2.5 8.52 -0.05 0 8.52 -0.05 2.5 8.52 2.18 0 8.52 2.18 2.5 8.57 -0.05 0 8.57 -0.05 2.5 8.57 2.18 0 8.57 2.18 2.5 8.52 2.08 0 8.52 2.08 2.5 8.52 4.31 0 8.52 4.31 2.5 8.57 2.08 0 8.57 2.08 2.5 8.57 4.31 0 8.57 4.31 2.5 8.52 4.21 0 8.52 4.21 2.5 8.52 8.57 0 8.52 8.57 2.5 8.57 4.21 0 8.57 4.21 2.5 8.57 8.57 0 8.57 8.57 2.5 8.52 8.47 0 8.52 8.47 2.5 8.52 10.7 0 8.52 10.7 2.5 8.57 8.47 0 8.57 8.47 2.5 8.57 10.7 0 8.57 10.7 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_0_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_0_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_0_visual2.obj"/>
    <mesh name="obj/potted_plant/2/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/2/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/bed/2/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/2/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/2/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/potted_plant/3/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/3/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/chair/2/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/2/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/2/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/vase/1/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="5.26 6.325 0.1" pos="4.26 5.325 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="4.31 5.375 0.025" pos="4.26 5.325 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.115 0.05 1.25" pos="1.065 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="3.245 0.05 1.25" pos="5.325 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="1.435 0.05 1.25" pos="3.515 2.13 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="1.36 0.05 1.25" pos="7.21 2.13 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="1.115 0.05 1.25" pos="1.065 4.26 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="1.115 0.05 1.25" pos="3.195 4.26 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="1.1005 0.05 1.25" pos="5.3105 4.26 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.6295 0.05 1.25" pos="7.9405 4.26 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.405 0.05 1.25" pos="0.355 8.52 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.26 0.05 1.25" pos="1.92 8.52 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.297 0.05 1.25" pos="2.377 8.52 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.368 0.05 1.25" pos="3.942 8.52 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.672 0.05 1.25" pos="4.882 8.52 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="1.058 0.05 1.25" pos="7.512 8.52 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="4.31 0.05 1.25" pos="4.26 10.65 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 2.18 1.25" pos="0 2.13 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 2.18 1.25" pos="0 6.39 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 1.115 1.25" pos="0 9.585 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 0.439 1.25" pos="2.13 0.389 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 0.226 1.25" pos="2.13 1.954 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 1.115 1.25" pos="2.13 3.195 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="0.05 2.18 1.25" pos="2.13 6.39 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 2.18 1.25" pos="4.26 6.39 1.25" type="box" group="3"/>
    <geom name="struct/wall/col23" size="0.05 1.115 1.25" pos="8.52 1.065 1.25" type="box" group="3"/>
    <geom name="struct/wall/col24" size="0.05 1.115 1.25" pos="8.52 3.195 1.25" type="box" group="3"/>
    <geom name="struct/wall/col25" size="0.05 2.18 1.25" pos="8.52 6.39 1.25" type="box" group="3"/>
    <geom name="struct/wall/col26" size="0.05 1.115 1.25" pos="8.52 9.585 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="1.065 2.13 0.005" pos="1.065 2.13 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.701 0.579 0.441 1"/>
    <geom name="struct/room0/walls" pos="-5.10703e-15 -1.06581e-14 -6.21725e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.82 0.88 0.92 1" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.065 2.13 0.005" pos="1.065 6.39 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.811 0.821 0.839 1"/>
    <geom name="struct/room1/walls" pos="-6.66134e-15 -3.90799e-14 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.9 0.82 1" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="3.195 1.065 0.005" pos="5.325 1.065 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.704 0.729 0.702 1"/>
    <geom name="struct/room2/walls" pos="-3.90799e-14 -7.32747e-15 -9.10383e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.88 0.78 1" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="3.195 1.065 0.005" pos="5.325 3.195 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.719 0.537 0.395 1"/>
    <geom name="struct/room3/walls" pos="-4.70735e-14 -2.84217e-14 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.88 0.85 0.93 1" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="1.065 2.13 0.005" pos="3.195 6.39 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.743 0.58 0.422 1"/>
    <geom name="struct/room4/walls" pos="-1.9984e-14 -3.90799e-14 -7.77156e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.85 0.91 0.84 1" mesh="struct/room4/walls"/>
    <geom name="struct/room5/floor" size="2.13 2.13 0.005" pos="6.39 6.39 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.624 0.499 0.361 1"/>
    <geom name="struct/room5/walls" pos="-5.68434e-14 -5.68434e-14 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.8 0.84 0.86 1" mesh="struct/room5/walls"/>
    <geom name="struct/room6/floor" size="4.26 1.065 0.005" pos="4.26 9.585 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.582 0.513 0.403 1"/>
    <geom name="struct/room6/walls" pos="-3.81917e-14 -8.52651e-14 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.9 0.84 0.84 1" mesh="struct/room6/walls"/>
    <geom name="struct/exterior/walls" pos="-2.30926e-14 -2.84217e-14 -6.21725e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="4.26 5.325 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="4.26 5.325 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="1.065 3.2097 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.876 0.854 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.707 0.644 0.547 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.5537 0.3522 0" quat="0.707107 0 0 0.707107">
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
    <frame pos="1.7168 6.3109 0" quat="0 0 0 1">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="2.77556e-16 1.13659e-17 -1.16573e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.961 0.936 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" pos="-4.23273e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.973 0.971 0.958 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/col0" size="0.2483 0.1839 0.22" pos="0.09 0 0.22" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.0975 0.205 0.2041" pos="-0.2458 0 0.5841" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.38 6.134 0">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.8324 7.2624 0" quat="0 0 0 1">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.726 0.402 0.253 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.227 0.462 0.187 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.1185 0.4563 0" quat="0 0 0 1">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.881 0.897 0.879 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.214 0.234 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.14 1.4278 0" quat="0 0 0 1">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.794 0.624 0.433 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.813 0.803 0.764 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.821 0.834 0.861 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.3838 0.2538 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.212 3.0897 0">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="2.83107e-15 0 -2.44249e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.563 0.374 0.223 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="2.70617e-16 0 -3.44169e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.921 0.896 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-1.05471e-15 0 -3.9968e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.433 0.448 0.481 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.982 0.8058 0.305" pos="0.03 0 0.305" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.03 0.8058 0.535" pos="-0.982 0 0.535" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.1923 3.9212 0">
      <body name="obj/potted_plant/2/root">
        <geom name="obj/potted_plant/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.726 0.402 0.253 1" mesh="obj/potted_plant/2/visual0"/>
        <geom name="obj/potted_plant/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.227 0.462 0.187 1" mesh="obj/potted_plant/2/visual1"/>
        <geom name="obj/potted_plant/2/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/2/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.1803 5.125 0">
      <body name="obj/bed/2/root">
        <geom name="obj/bed/2/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/bed/2/visual0"/>
        <geom name="obj/bed/2/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.876 0.854 1" mesh="obj/bed/2/visual1"/>
        <geom name="obj/bed/2/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.707 0.644 0.547 1" mesh="obj/bed/2/visual2"/>
        <geom name="obj/bed/2/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/2/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.787 7.3016 0">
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
    <frame pos="8.2337 6.39 0" quat="0 0 0 1">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.328 0.223 0.143 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.06 0.06 0.071 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.099 0.109 0.15 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.7047 4.5518 0" quat="0.707107 0 0 0.707107">
      <body name="obj/chair/1/root">
        <geom name="obj/chair/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.574 0.387 0.229 1" mesh="obj/chair/1/visual0"/>
        <geom name="obj/chair/1/visual1" pos="-7.97973e-17 0 -2.27596e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.578 0.248 0.21 1" mesh="obj/chair/1/visual1"/>
        <geom name="obj/chair/1/col0" size="0.02 0.02 0.1913" pos="0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col1" size="0.02 0.02 0.1913" pos="0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col2" size="0.02 0.02 0.1913" pos="-0.2018 -0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col3" size="0.02 0.02 0.1913" pos="-0.2018 0.2068 0.1913" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col4" size="0.2218 0.2268 0.0275" pos="0 0 0.4101" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/1/col5" size="0.02 0.2268 0.2181" pos="-0.2018 0 0.6557" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.2662 8.2662 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/potted_plant/3/root">
        <geom name="obj/potted_plant/3/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/3/visual0"/>
        <geom name="obj/potted_plant/3/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/3/visual1"/>
        <geom name="obj/potted_plant/3/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/3/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.1985 10.2978 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/chair/2/root">
        <geom name="obj/chair/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.436 0.453 0.479 1" mesh="obj/chair/2/visual0"/>
        <geom name="obj/chair/2/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.222 0.222 0.239 1" mesh="obj/chair/2/visual1"/>
        <geom name="obj/chair/2/visual2" pos="-1.38778e-16 0 -6.66134e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.822 0.838 0.853 1" mesh="obj/chair/2/visual2"/>
        <geom name="obj/chair/2/col0" size="0.2449 0.055" pos="0.0243 0 0.055" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col1" size="0.03 0.1477" pos="0.0243 0 0.2577" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col2" size="0.23 0.24 0.04" pos="0.0243 0 0.4454" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col3" size="0.03 0.22 0.2639" pos="-0.1957 0 0.7493" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col4" size="0.125 0.03 0.115" pos="-0.0007 -0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/chair/2/col5" size="0.125 0.03 0.115" pos="-0.0007 0.23 0.6004" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.297 1.148 0.8879" quat="0.974425 0 0 -0.224714">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.869 0.844 0.766 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.3291 1.4383 0.8879" quat="0.348009 0 0 0.937491">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.151 0.406 0.199 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.955 0.921 0.84 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.815 0.81 0.836 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.0074 0.9976 0.8879" quat="0.274526 0 0 0.96158">
      <body name="obj/vase/1/root">
        <geom name="obj/vase/1/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.869 0.844 0.766 1" mesh="obj/vase/1/visual0"/>
        <geom name="obj/vase/1/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.1363 1.615 0.8879" quat="0.705336 0 0 0.708874">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.628 0.105 0.106 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.946 0.912 0.814 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
