<mujoco model="Carrow">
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
    <default class="obj/chair/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/potted_plant/1/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/bed/1/main"/>
    <default class="obj/tv/1/main"/>
    <default class="obj/chair/1/main"/>
  </default>

  <asset>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 3.99 0 0 3.99 0 2.5 3.99 0.05 0 3.99 0.05 2.5 -0.05 3.89 0 -0.05 3.89 2.5 -0.05 3.94 0 -0.05 3.94 2.5 2.296 3.89 0 2.296 3.89 2.5 2.296 3.94 0 2.296 3.94 2.5 3.196 3.89 0 3.196 3.89 2.5 3.196 3.94 0 3.196 3.94 2.5 3.99 3.89 0 3.99 3.89 2.5 3.99 3.94 0 3.99 3.94 2.5 2.246 3.89 2.1 2.246 3.89 2.5 2.246 3.94 2.1 2.246 3.94 2.5 3.246 3.89 2.1 3.246 3.89 2.5 3.246 3.94 2.1 3.246 3.94 2.5 0 -0.05 0 0 -0.05 2.5 0 3.99 0 0 3.99 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 3.99 0 0.05 3.99 2.5 3.89 -0.05 0 3.89 -0.05 2.5 3.89 2.256 0 3.89 2.256 2.5 3.94 -0.05 0 3.94 -0.05 2.5 3.94 2.256 0 3.94 2.256 2.5 3.89 3.156 0 3.89 3.156 2.5 3.89 3.99 0 3.89 3.99 2.5 3.94 3.156 0 3.94 3.156 2.5 3.94 3.99 0 3.94 3.99 2.5 3.89 2.206 2.1 3.89 2.206 2.5 3.89 3.206 2.1 3.89 3.206 2.5 3.94 2.206 2.1 3.94 2.206 2.5 3.94 3.206 2.1 3.94 3.206 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room1/walls" vertex="-0.05 3.94 0 -0.05 3.94 2.5 -0.05 3.99 0 -0.05 3.99 2.5 2.296 3.94 0 2.296 3.94 2.5 2.296 3.99 0 2.296 3.99 2.5 3.196 3.94 0 3.196 3.94 2.5 3.196 3.99 0 3.196 3.99 2.5 3.99 3.94 0 3.99 3.94 2.5 3.99 3.99 0 3.99 3.99 2.5 2.246 3.94 2.1 2.246 3.94 2.5 2.246 3.99 2.1 2.246 3.99 2.5 3.246 3.94 2.1 3.246 3.94 2.5 3.246 3.99 2.1 3.246 3.99 2.5 -0.05 5.86 0 -0.05 5.86 2.5 -0.05 5.91 0 -0.05 5.91 2.5 3.99 5.86 0 3.99 5.86 2.5 3.99 5.91 0 3.99 5.91 2.5 0 3.89 0 0 3.89 2.5 0 5.96 0 0 5.96 2.5 0.05 3.89 0 0.05 3.89 2.5 0.05 5.96 0 0.05 5.96 2.5 3.89 3.89 0 3.89 3.89 2.5 3.89 5.96 0 3.89 5.96 2.5 3.94 3.89 0 3.94 3.89 2.5 3.94 5.96 0 3.94 5.96 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="3.89 0 0 3.89 0 2.5 3.89 0.05 0 3.89 0.05 2.5 5.96 0 0 5.96 0 2.5 5.96 0.05 0 5.96 0.05 2.5 3.89 5.86 0 3.89 5.86 2.5 3.89 5.91 0 3.89 5.91 2.5 5.96 5.86 0 5.96 5.86 2.5 5.96 5.91 0 5.96 5.91 2.5 3.94 -0.05 0 3.94 -0.05 2.5 3.94 2.256 0 3.94 2.256 2.5 3.99 -0.05 0 3.99 -0.05 2.5 3.99 2.256 0 3.99 2.256 2.5 3.94 3.156 0 3.94 3.156 2.5 3.94 3.99 0 3.94 3.99 2.5 3.99 3.156 0 3.99 3.156 2.5 3.99 3.99 0 3.99 3.99 2.5 3.94 2.206 2.1 3.94 2.206 2.5 3.94 3.206 2.1 3.94 3.206 2.5 3.99 2.206 2.1 3.99 2.206 2.5 3.99 3.206 2.1 3.99 3.206 2.5 3.94 3.89 0 3.94 3.89 2.5 3.94 5.96 0 3.94 5.96 2.5 3.99 3.89 0 3.99 3.89 2.5 3.99 5.96 0 3.99 5.96 2.5 5.86 -0.05 0 5.86 -0.05 2.5 5.86 1.462 0 5.86 1.462 2.5 5.91 -0.05 0 5.91 -0.05 2.5 5.91 1.462 0 5.91 1.462 2.5 5.86 2.362 0 5.86 2.362 2.5 5.86 5.96 0 5.86 5.96 2.5 5.91 2.362 0 5.91 2.362 2.5 5.91 5.96 0 5.91 5.96 2.5 5.86 1.412 2.1 5.86 1.412 2.5 5.86 2.412 2.1 5.86 2.412 2.5 5.91 1.412 2.1 5.91 1.412 2.5 5.91 2.412 2.1 5.91 2.412 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="struct/room3/walls" vertex="5.86 0 0 5.86 0 2.5 5.86 0.05 0 5.86 0.05 2.5 7.93 0 0 7.93 0 2.5 7.93 0.05 0 7.93 0.05 2.5 5.86 5.86 0 5.86 5.86 2.5 5.86 5.91 0 5.86 5.91 2.5 7.93 5.86 0 7.93 5.86 2.5 7.93 5.91 0 7.93 5.91 2.5 5.91 -0.05 0 5.91 -0.05 2.5 5.91 1.462 0 5.91 1.462 2.5 5.96 -0.05 0 5.96 -0.05 2.5 5.96 1.462 0 5.96 1.462 2.5 5.91 2.362 0 5.91 2.362 2.5 5.91 5.96 0 5.91 5.96 2.5 5.96 2.362 0 5.96 2.362 2.5 5.96 5.96 0 5.96 5.96 2.5 5.91 1.412 2.1 5.91 1.412 2.5 5.91 2.412 2.1 5.91 2.412 2.5 5.96 1.412 2.1 5.96 1.412 2.5 5.96 2.412 2.1 5.96 2.412 2.5 7.83 -0.05 0 7.83 -0.05 2.5 7.83 2.467 0 7.83 2.467 2.5 7.88 -0.05 0 7.88 -0.05 2.5 7.88 2.467 0 7.88 2.467 2.5 7.83 3.367 0 7.83 3.367 2.5 7.83 5.96 0 7.83 5.96 2.5 7.88 3.367 0 7.88 3.367 2.5 7.88 5.96 0 7.88 5.96 2.5 7.83 2.417 2.1 7.83 2.417 2.5 7.83 3.417 2.1 7.83 3.417 2.5 7.88 2.417 2.1 7.88 2.417 2.5 7.88 3.417 2.1 7.88 3.417 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room4/walls" vertex="7.83 0 0 7.83 0 2.5 7.83 0.05 0 7.83 0.05 2.5 9.9 0 0 9.9 0 2.5 9.9 0.05 0 9.9 0.05 2.5 7.83 5.86 0 7.83 5.86 2.5 7.83 5.91 0 7.83 5.91 2.5 9.9 5.86 0 9.9 5.86 2.5 9.9 5.91 0 9.9 5.91 2.5 7.88 -0.05 0 7.88 -0.05 2.5 7.88 2.467 0 7.88 2.467 2.5 7.93 -0.05 0 7.93 -0.05 2.5 7.93 2.467 0 7.93 2.467 2.5 7.88 3.367 0 7.88 3.367 2.5 7.88 5.96 0 7.88 5.96 2.5 7.93 3.367 0 7.93 3.367 2.5 7.93 5.96 0 7.93 5.96 2.5 7.88 2.417 2.1 7.88 2.417 2.5 7.88 3.417 2.1 7.88 3.417 2.5 7.93 2.417 2.1 7.93 2.417 2.5 7.93 3.417 2.1 7.93 3.417 2.5 9.8 -0.05 0 9.8 -0.05 2.5 9.8 5.96 0 9.8 5.96 2.5 9.85 -0.05 0 9.85 -0.05 2.5 9.85 5.96 0 9.85 5.96 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 3.99 -0.05 0 3.99 -0.05 2.5 3.99 0 0 3.99 0 2.5 3.89 -0.05 0 3.89 -0.05 2.5 3.89 0 0 3.89 0 2.5 5.96 -0.05 0 5.96 -0.05 2.5 5.96 0 0 5.96 0 2.5 5.86 -0.05 0 5.86 -0.05 2.5 5.86 0 0 5.86 0 2.5 7.93 -0.05 0 7.93 -0.05 2.5 7.93 0 0 7.93 0 2.5 7.83 -0.05 0 7.83 -0.05 2.5 7.83 0 0 7.83 0 2.5 9.9 -0.05 0 9.9 -0.05 2.5 9.9 0 0 9.9 0 2.5 -0.05 5.91 0 -0.05 5.91 2.5 -0.05 5.96 0 -0.05 5.96 2.5 3.99 5.91 0 3.99 5.91 2.5 3.99 5.96 0 3.99 5.96 2.5 3.89 5.91 0 3.89 5.91 2.5 3.89 5.96 0 3.89 5.96 2.5 5.96 5.91 0 5.96 5.91 2.5 5.96 5.96 0 5.96 5.96 2.5 5.86 5.91 0 5.86 5.91 2.5 5.86 5.96 0 5.86 5.96 2.5 7.93 5.91 0 7.93 5.91 2.5 7.93 5.96 0 7.93 5.96 2.5 7.83 5.91 0 7.83 5.91 2.5 7.83 5.96 0 7.83 5.96 2.5 9.9 5.91 0 9.9 5.91 2.5 9.9 5.96 0 9.9 5.96 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 3.99 0 -0.05 3.99 2.5 0 -0.05 0 0 -0.05 2.5 0 3.99 0 0 3.99 2.5 -0.05 3.89 0 -0.05 3.89 2.5 -0.05 5.96 0 -0.05 5.96 2.5 0 3.89 0 0 3.89 2.5 0 5.96 0 0 5.96 2.5 9.85 -0.05 0 9.85 -0.05 2.5 9.85 5.96 0 9.85 5.96 2.5 9.9 -0.05 0 9.9 -0.05 2.5 9.9 5.96 0 9.9 5.96 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_0_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_0_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_0_visual2.obj"/>
    <mesh name="obj/couch/1/visual0" content_type="model/obj" file="meshes/couch_1_visual0.obj"/>
    <mesh name="obj/couch/1/visual1" content_type="model/obj" file="meshes/couch_1_visual1.obj"/>
    <mesh name="obj/couch/1/visual2" content_type="model/obj" file="meshes/couch_1_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_2_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_2_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_2_visual2.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/potted_plant/1/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/1/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="obj/tv/1/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/1/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/1/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="5.925 3.955 0.1" pos="4.925 2.955 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="4.975 3.005 0.025" pos="4.925 2.955 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="2.02 0.05 1.25" pos="1.97 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.035 0.05 1.25" pos="4.925 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="1.035 0.05 1.25" pos="6.895 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="1.035 0.05 1.25" pos="8.865 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="1.173 0.05 1.25" pos="1.123 3.94 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.397 0.05 1.25" pos="3.593 3.94 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="2.02 0.05 1.25" pos="1.97 5.91 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="1.035 0.05 1.25" pos="4.925 5.91 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="1.035 0.05 1.25" pos="6.895 5.91 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="1.035 0.05 1.25" pos="8.865 5.91 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.05 2.02 1.25" pos="0 1.97 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.05 1.035 1.25" pos="0 4.925 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 1.153 1.25" pos="3.94 1.103 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 0.417 1.25" pos="3.94 3.573 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 1.035 1.25" pos="3.94 4.925 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 0.756 1.25" pos="5.91 0.706 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 1.799 1.25" pos="5.91 4.161 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 1.2585 1.25" pos="7.88 1.2085 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 1.2965 1.25" pos="7.88 4.6635 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 3.005 1.25" pos="9.85 2.955 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="1.97 1.97 0.005" pos="1.97 1.97 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.587 0.427 0.319 1"/>
    <geom name="struct/room0/walls" pos="-1.17684e-14 -1.17684e-14 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.9 0.82 1" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.97 0.985 0.005" pos="1.97 4.925 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.832 0.801 0.923 1"/>
    <geom name="struct/room1/walls" pos="-2.08722e-14 -5.24025e-14 -1.35447e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.85 0.91 0.84 1" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="0.985 2.955 0.005" pos="4.925 2.955 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.677 0.566 0.373 1"/>
    <geom name="struct/room2/walls" pos="-2.66454e-14 -1.59872e-14 -6.66134e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.82 0.88 0.92 1" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="0.985 2.955 0.005" pos="6.895 2.955 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.712 0.72 0.684 1"/>
    <geom name="struct/room3/walls" pos="-3.64153e-14 -1.59872e-14 -6.66134e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.9 0.84 0.84 1" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="0.985 2.955 0.005" pos="8.865 2.955 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.723 0.567 0.455 1"/>
    <geom name="struct/room4/walls" pos="-5.50671e-14 -1.82077e-14 -7.77156e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.88 0.85 0.93 1" mesh="struct/room4/walls"/>
    <geom name="struct/exterior/walls" pos="-4.35207e-14 -2.62013e-14 -1.06581e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="4.925 2.955 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="4.925 2.955 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="0.4975 3.1428 0">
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
    <frame pos="3.6537 1.3731 0" quat="0 0 0 1">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" pos="-1.14492e-16 0 -1.38778e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.328 0.223 0.143 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.06 0.06 0.071 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="6.59195e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.099 0.109 0.15 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2103 0.651 0.2341" pos="-0.006 0 0.2341" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.0465 0.5762 0.3642" pos="-0.0695 0 0.8324" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.8754 0.4975 0" quat="0.707107 0 0 0.707107">
      <body name="obj/couch/1/root">
        <geom name="obj/couch/1/visual0" pos="3.05311e-16 0 -2.16493e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.301 0.425 0.32 1" mesh="obj/couch/1/visual0"/>
        <geom name="obj/couch/1/visual1" pos="-1.94289e-16 0 -3.21965e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.468 0.486 0.524 1" mesh="obj/couch/1/visual1"/>
        <geom name="obj/couch/1/visual2" pos="4.26205e-18 0 -4.02456e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.062 0.063 0.073 1" mesh="obj/couch/1/visual2"/>
        <geom name="obj/couch/1/col0" size="0.4275 0.7364 0.265" pos="0 0 0.265" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col1" size="0.09 0.5764 0.1447" pos="-0.3375 0 0.6747" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col2" size="0.4275 0.08 0.055" pos="0 -0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/couch/1/col3" size="0.4275 0.08 0.055" pos="0 0.6564 0.585" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.654 0.3522 0" quat="0.707107 0 0 0.707107">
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
    <frame pos="0.2976 1.6556 0">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.726 0.402 0.253 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.227 0.462 0.187 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.6862 3.6862 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/1/root">
        <geom name="obj/potted_plant/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/1/visual0"/>
        <geom name="obj/potted_plant/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/1/visual1"/>
        <geom name="obj/potted_plant/1/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/1/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.3738 4.8098 0">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.963 0.949 0.937 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.818 0.807 0.791 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.855 0.866 0.879 1" mesh="obj/toilet/0/visual2"/>
        <geom name="obj/toilet/0/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.2675 5.53 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.925 4.8597 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.876 0.854 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.707 0.644 0.547 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="6.7511 5.5085 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.881 0.897 0.879 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.214 0.234 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.865 4.8597 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.876 0.854 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.707 0.644 0.547 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.58 2.2483 0" quat="0 0 0 1">
      <body name="obj/tv/1/root">
        <geom name="obj/tv/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.224 0.225 0.243 1" mesh="obj/tv/1/visual0"/>
        <geom name="obj/tv/1/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/tv/1/visual1"/>
        <geom name="obj/tv/1/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.101 0.111 0.151 1" mesh="obj/tv/1/visual2"/>
        <geom name="obj/tv/1/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/1/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/1/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.3554 0.2918 0" quat="0.707107 0 0 0.707107">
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
  </worldbody>
</mujoco>
