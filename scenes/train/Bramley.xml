<mujoco model="Bramley">
  <compiler angle="radian" meshdir="../../assets/furniture"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="obj/toilet/1/main"/>
    <default class="obj/sink/1/main"/>
    <default class="obj/couch/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/vase/0/main"/>
    <default class="obj/clock/0/main"/>
    <default class="obj/bottle/0/main"/>
  </default>

  <asset>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 2.16 0 0 2.16 0 2.5 2.16 0.05 0 2.16 0.05 2.5 -0.05 6.28 0 -0.05 6.28 2.5 -0.05 6.33 0 -0.05 6.33 2.5 0.417 6.28 0 0.417 6.28 2.5 0.417 6.33 0 0.417 6.33 2.5 1.317 6.28 0 1.317 6.28 2.5 1.317 6.33 0 1.317 6.33 2.5 2.16 6.28 0 2.16 6.28 2.5 2.16 6.33 0 2.16 6.33 2.5 0.367 6.28 2.1 0.367 6.28 2.5 0.367 6.33 2.1 0.367 6.33 2.5 1.367 6.28 2.1 1.367 6.28 2.5 1.367 6.33 2.1 1.367 6.33 2.5 0 -0.05 0 0 -0.05 2.5 0 6.38 0 0 6.38 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 6.38 0 0.05 6.38 2.5 2.06 -0.05 0 2.06 -0.05 2.5 2.06 0.674 0 2.06 0.674 2.5 2.11 -0.05 0 2.11 -0.05 2.5 2.11 0.674 0 2.11 0.674 2.5 2.06 1.574 0 2.06 1.574 2.5 2.06 2.16 0 2.06 2.16 2.5 2.11 1.574 0 2.11 1.574 2.5 2.11 2.16 0 2.11 2.16 2.5 2.06 0.624 2.1 2.06 0.624 2.5 2.06 1.624 2.1 2.06 1.624 2.5 2.11 0.624 2.1 2.11 0.624 2.5 2.11 1.624 2.1 2.11 1.624 2.5 2.06 2.06 0 2.06 2.06 2.5 2.06 2.956 0 2.06 2.956 2.5 2.11 2.06 0 2.11 2.06 2.5 2.11 2.956 0 2.11 2.956 2.5 2.06 3.856 0 2.06 3.856 2.5 2.06 4.27 0 2.06 4.27 2.5 2.11 3.856 0 2.11 3.856 2.5 2.11 4.27 0 2.11 4.27 2.5 2.06 2.906 2.1 2.06 2.906 2.5 2.06 3.906 2.1 2.06 3.906 2.5 2.11 2.906 2.1 2.11 2.906 2.5 2.11 3.906 2.1 2.11 3.906 2.5 2.06 4.17 0 2.06 4.17 2.5 2.06 6.38 0 2.06 6.38 2.5 2.11 4.17 0 2.11 4.17 2.5 2.11 6.38 0 2.11 6.38 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94"/>
    <mesh name="struct/room1/walls" vertex="2.06 0 0 2.06 0 2.5 2.06 0.05 0 2.06 0.05 2.5 6.38 0 0 6.38 0 2.5 6.38 0.05 0 6.38 0.05 2.5 2.06 2.06 0 2.06 2.06 2.5 2.06 2.11 0 2.06 2.11 2.5 6.38 2.06 0 6.38 2.06 2.5 6.38 2.11 0 6.38 2.11 2.5 2.11 -0.05 0 2.11 -0.05 2.5 2.11 0.674 0 2.11 0.674 2.5 2.16 -0.05 0 2.16 -0.05 2.5 2.16 0.674 0 2.16 0.674 2.5 2.11 1.574 0 2.11 1.574 2.5 2.11 2.16 0 2.11 2.16 2.5 2.16 1.574 0 2.16 1.574 2.5 2.16 2.16 0 2.16 2.16 2.5 2.11 0.624 2.1 2.11 0.624 2.5 2.11 1.624 2.1 2.11 1.624 2.5 2.16 0.624 2.1 2.16 0.624 2.5 2.16 1.624 2.1 2.16 1.624 2.5 6.28 -0.05 0 6.28 -0.05 2.5 6.28 2.16 0 6.28 2.16 2.5 6.33 -0.05 0 6.33 -0.05 2.5 6.33 2.16 0 6.33 2.16 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="2.06 2.11 0 2.06 2.11 2.5 2.06 2.16 0 2.06 2.16 2.5 6.38 2.11 0 6.38 2.11 2.5 6.38 2.16 0 6.38 2.16 2.5 2.06 4.17 0 2.06 4.17 2.5 2.06 4.22 0 2.06 4.22 2.5 6.38 4.17 0 6.38 4.17 2.5 6.38 4.22 0 6.38 4.22 2.5 2.11 2.06 0 2.11 2.06 2.5 2.11 2.956 0 2.11 2.956 2.5 2.16 2.06 0 2.16 2.06 2.5 2.16 2.956 0 2.16 2.956 2.5 2.11 3.856 0 2.11 3.856 2.5 2.11 4.27 0 2.11 4.27 2.5 2.16 3.856 0 2.16 3.856 2.5 2.16 4.27 0 2.16 4.27 2.5 2.11 2.906 2.1 2.11 2.906 2.5 2.11 3.906 2.1 2.11 3.906 2.5 2.16 2.906 2.1 2.16 2.906 2.5 2.16 3.906 2.1 2.16 3.906 2.5 6.28 2.06 0 6.28 2.06 2.5 6.28 4.27 0 6.28 4.27 2.5 6.33 2.06 0 6.33 2.06 2.5 6.33 4.27 0 6.33 4.27 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room3/walls" vertex="2.06 4.22 0 2.06 4.22 2.5 2.06 4.27 0 2.06 4.27 2.5 6.38 4.22 0 6.38 4.22 2.5 6.38 4.27 0 6.38 4.27 2.5 2.06 6.28 0 2.06 6.28 2.5 2.06 6.33 0 2.06 6.33 2.5 2.756 6.28 0 2.756 6.28 2.5 2.756 6.33 0 2.756 6.33 2.5 3.656 6.28 0 3.656 6.28 2.5 3.656 6.33 0 3.656 6.33 2.5 4.27 6.28 0 4.27 6.28 2.5 4.27 6.33 0 4.27 6.33 2.5 2.706 6.28 2.1 2.706 6.28 2.5 2.706 6.33 2.1 2.706 6.33 2.5 3.706 6.28 2.1 3.706 6.28 2.5 3.706 6.33 2.1 3.706 6.33 2.5 4.17 6.28 0 4.17 6.28 2.5 4.17 6.33 0 4.17 6.33 2.5 6.38 6.28 0 6.38 6.28 2.5 6.38 6.33 0 6.38 6.33 2.5 2.11 4.17 0 2.11 4.17 2.5 2.11 6.38 0 2.11 6.38 2.5 2.16 4.17 0 2.16 4.17 2.5 2.16 6.38 0 2.16 6.38 2.5 6.28 4.17 0 6.28 4.17 2.5 6.28 6.38 0 6.28 6.38 2.5 6.33 4.17 0 6.33 4.17 2.5 6.33 6.38 0 6.33 6.38 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/room4/walls" vertex="-0.05 6.33 0 -0.05 6.33 2.5 -0.05 6.38 0 -0.05 6.38 2.5 0.417 6.33 0 0.417 6.33 2.5 0.417 6.38 0 0.417 6.38 2.5 1.317 6.33 0 1.317 6.33 2.5 1.317 6.38 0 1.317 6.38 2.5 2.16 6.33 0 2.16 6.33 2.5 2.16 6.38 0 2.16 6.38 2.5 0.367 6.33 2.1 0.367 6.33 2.5 0.367 6.38 2.1 0.367 6.38 2.5 1.367 6.33 2.1 1.367 6.33 2.5 1.367 6.38 2.1 1.367 6.38 2.5 2.06 6.33 0 2.06 6.33 2.5 2.06 6.38 0 2.06 6.38 2.5 2.756 6.33 0 2.756 6.33 2.5 2.756 6.38 0 2.756 6.38 2.5 3.656 6.33 0 3.656 6.33 2.5 3.656 6.38 0 3.656 6.38 2.5 4.27 6.33 0 4.27 6.33 2.5 4.27 6.38 0 4.27 6.38 2.5 2.706 6.33 2.1 2.706 6.33 2.5 2.706 6.38 2.1 2.706 6.38 2.5 3.706 6.33 2.1 3.706 6.33 2.5 3.706 6.38 2.1 3.706 6.38 2.5 -0.05 10.5 0 -0.05 10.5 2.5 -0.05 10.55 0 -0.05 10.55 2.5 4.27 10.5 0 4.27 10.5 2.5 4.27 10.55 0 4.27 10.55 2.5 0 6.28 0 0 6.28 2.5 0 10.6 0 0 10.6 2.5 0.05 6.28 0 0.05 6.28 2.5 0.05 10.6 0 0.05 10.6 2.5 4.17 6.28 0 4.17 6.28 2.5 4.17 6.63 0 4.17 6.63 2.5 4.22 6.28 0 4.22 6.28 2.5 4.22 6.63 0 4.22 6.63 2.5 4.17 10.25 0 4.17 10.25 2.5 4.17 10.6 0 4.17 10.6 2.5 4.22 10.25 0 4.22 10.25 2.5 4.22 10.6 0 4.22 10.6 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78"/>
    <mesh name="struct/room5/walls" vertex="4.17 6.33 0 4.17 6.33 2.5 4.17 6.38 0 4.17 6.38 2.5 6.38 6.33 0 6.38 6.33 2.5 6.38 6.38 0 6.38 6.38 2.5 4.17 10.5 0 4.17 10.5 2.5 4.17 10.55 0 4.17 10.55 2.5 6.38 10.5 0 6.38 10.5 2.5 6.38 10.55 0 6.38 10.55 2.5 4.22 6.28 0 4.22 6.28 2.5 4.22 6.63 0 4.22 6.63 2.5 4.27 6.28 0 4.27 6.28 2.5 4.27 6.63 0 4.27 6.63 2.5 4.22 10.25 0 4.22 10.25 2.5 4.22 10.6 0 4.22 10.6 2.5 4.27 10.25 0 4.27 10.25 2.5 4.27 10.6 0 4.27 10.6 2.5 6.28 6.28 0 6.28 6.28 2.5 6.28 10.6 0 6.28 10.6 2.5 6.33 6.28 0 6.33 6.28 2.5 6.33 10.6 0 6.33 10.6 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 2.16 -0.05 0 2.16 -0.05 2.5 2.16 0 0 2.16 0 2.5 2.06 -0.05 0 2.06 -0.05 2.5 2.06 0 0 2.06 0 2.5 6.38 -0.05 0 6.38 -0.05 2.5 6.38 0 0 6.38 0 2.5 -0.05 10.55 0 -0.05 10.55 2.5 -0.05 10.6 0 -0.05 10.6 2.5 4.27 10.55 0 4.27 10.55 2.5 4.27 10.6 0 4.27 10.6 2.5 4.17 10.55 0 4.17 10.55 2.5 4.17 10.6 0 4.17 10.6 2.5 6.38 10.55 0 6.38 10.55 2.5 6.38 10.6 0 6.38 10.6 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 6.38 0 -0.05 6.38 2.5 0 -0.05 0 0 -0.05 2.5 0 6.38 0 0 6.38 2.5 -0.05 6.28 0 -0.05 6.28 2.5 -0.05 10.6 0 -0.05 10.6 2.5 0 6.28 0 0 6.28 2.5 0 10.6 0 0 10.6 2.5 6.33 -0.05 0 6.33 -0.05 2.5 6.33 2.16 0 6.33 2.16 2.5 6.38 -0.05 0 6.38 -0.05 2.5 6.38 2.16 0 6.38 2.16 2.5 6.33 2.06 0 6.33 2.06 2.5 6.33 4.27 0 6.33 4.27 2.5 6.38 2.06 0 6.38 2.06 2.5 6.38 4.27 0 6.38 4.27 2.5 6.33 4.17 0 6.33 4.17 2.5 6.33 6.38 0 6.33 6.38 2.5 6.38 4.17 0 6.38 4.17 2.5 6.38 6.38 0 6.38 6.38 2.5 6.33 6.28 0 6.33 6.28 2.5 6.33 10.6 0 6.33 10.6 2.5 6.38 6.28 0 6.38 6.28 2.5 6.38 10.6 0 6.38 10.6 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/1/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="obj/toilet/1/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/1/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/1/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/1/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/1/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
    <mesh name="obj/clock/0/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/0/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/0/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="4.165 6.275 0.1" pos="3.165 5.275 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="3.215 5.325 0.025" pos="3.165 5.275 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.105 0.05 1.25" pos="1.055 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="2.16 0.05 1.25" pos="4.22 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="2.16 0.05 1.25" pos="4.22 2.11 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="2.16 0.05 1.25" pos="4.22 4.22 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.2335 0.05 1.25" pos="0.1835 6.33 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.4215 0.05 1.25" pos="1.7385 6.33 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.348 0.05 1.25" pos="2.408 6.33 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.307 0.05 1.25" pos="3.963 6.33 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="1.105 0.05 1.25" pos="5.275 6.33 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="2.16 0.05 1.25" pos="2.11 10.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="1.105 0.05 1.25" pos="5.275 10.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.05 3.215 1.25" pos="0 3.165 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 2.16 1.25" pos="0 8.44 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 0.362 1.25" pos="2.11 0.312 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 0.293 1.25" pos="2.11 1.867 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 0.448 1.25" pos="2.11 2.508 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 0.207 1.25" pos="2.11 4.063 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 1.105 1.25" pos="2.11 5.275 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 0.175 1.25" pos="4.22 6.455 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 0.175 1.25" pos="4.22 10.425 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 1.105 1.25" pos="6.33 1.055 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="0.05 1.105 1.25" pos="6.33 3.165 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 1.105 1.25" pos="6.33 5.275 1.25" type="box" group="3"/>
    <geom name="struct/wall/col23" size="0.05 2.16 1.25" pos="6.33 8.44 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="1.055 3.165 0.005" pos="1.055 3.165 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.59 0.512 0.494 1"/>
    <geom name="struct/room0/walls" pos="-5.9952e-15 -1.73195e-14 -7.54952e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.9 0.82 1" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="2.11 1.055 0.005" pos="4.22 1.055 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.845 0.856 0.859 1"/>
    <geom name="struct/room1/walls" pos="-4.26326e-14 -1.02141e-14 -1.24345e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.95 0.93 0.88 1" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="2.11 1.055 0.005" pos="4.22 3.165 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.766 0.552 0.414 1"/>
    <geom name="struct/room2/walls" pos="-2.93099e-14 -2.08722e-14 -8.43769e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.88 0.78 1" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="2.11 1.055 0.005" pos="4.22 5.275 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.833 0.863 0.862 1"/>
    <geom name="struct/room3/walls" pos="-3.73035e-14 -4.70735e-14 -1.11022e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.82 0.88 0.92 1" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="2.11 2.11 0.005" pos="2.11 8.44 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.606 0.501 0.333 1"/>
    <geom name="struct/room4/walls" pos="-9.76996e-15 -4.9738e-14 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.8 0.84 0.86 1" mesh="struct/room4/walls"/>
    <geom name="struct/room5/floor" size="1.055 2.11 0.005" pos="5.275 8.44 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.742 0.785 0.731 1"/>
    <geom name="struct/room5/walls" pos="-2.93099e-14 -4.44089e-14 -6.66134e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.85 0.91 0.84 1" mesh="struct/room5/walls"/>
    <geom name="struct/exterior/walls" pos="-1.68754e-14 -2.84217e-14 -7.10543e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="3.165 5.275 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="3.165 5.275 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="1.8562 0.2538 0" quat="0 0 0 1">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.3522 1.6197 0">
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
    <frame pos="4.1492 0.4132 0" quat="0.707107 0 0 0.707107">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="2.77556e-16 1.13659e-17 -1.16573e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.961 0.936 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" pos="-4.23273e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.973 0.971 0.958 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/col0" size="0.2483 0.1839 0.22" pos="0.09 0 0.22" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.0975 0.205 0.2041" pos="-0.2458 0 0.5841" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.95 1.5388 0" quat="0 0 0 1">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.2797 3.0069 0" quat="0 0 0 1">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.876 0.854 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.707 0.644 0.547 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.3694 2.4622 0" quat="0.707107 0 0 0.707107">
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
    <frame pos="3.9612 4.5938 0" quat="0.707107 0 0 0.707107">
      <body name="obj/toilet/1/root">
        <geom name="obj/toilet/1/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.963 0.949 0.937 1" mesh="obj/toilet/1/visual0"/>
        <geom name="obj/toilet/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.818 0.807 0.791 1" mesh="obj/toilet/1/visual1"/>
        <geom name="obj/toilet/1/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.855 0.866 0.879 1" mesh="obj/toilet/1/visual2"/>
        <geom name="obj/toilet/1/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/1/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.95 5.1536 0" quat="0 0 0 1">
      <body name="obj/sink/1/root">
        <geom name="obj/sink/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/1/visual0"/>
        <geom name="obj/sink/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/1/visual1"/>
        <geom name="obj/sink/1/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/1/visual2"/>
        <geom name="obj/sink/1/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/1/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="1.7656 10.0525 0" quat="0.707107 0 0 -0.707107">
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
    <frame pos="0.2863 9.814 0">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.328 0.223 0.143 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.06 0.06 0.071 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.099 0.109 0.15 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.2976 8.407 0">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.726 0.402 0.253 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.227 0.462 0.187 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.9285 7.283 0" quat="0 0 0 1">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.881 0.897 0.879 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.214 0.234 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.95 8.2545 0" quat="0 0 0 1">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.794 0.624 0.433 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.813 0.803 0.764 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.821 0.834 0.861 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.9148 8.6655 0.8879" quat="0.981183 0 0 -0.19308">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.869 0.844 0.766 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.8799 7.9678 0.8879" quat="0.994586 0 0 -0.103912">
      <body name="obj/clock/0/root">
        <geom name="obj/clock/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.67 0.142 0.115 1" mesh="obj/clock/0/visual0"/>
        <geom name="obj/clock/0/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.951 0.945 0.905 1" mesh="obj/clock/0/visual1"/>
        <geom name="obj/clock/0/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.063 0.063 0.074 1" mesh="obj/clock/0/visual2"/>
        <geom name="obj/clock/0/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.0485 8.2854 0.8879" quat="0.997826 0 0 0.0659022">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.151 0.406 0.199 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.955 0.921 0.84 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.815 0.81 0.836 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
