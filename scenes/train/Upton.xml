<mujoco model="Upton">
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
    <default class="obj/bed/0/main"/>
    <default class="obj/bed/1/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/toilet/1/main"/>
    <default class="obj/sink/1/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/book/0/main"/>
    <default class="obj/bottle/0/main"/>
    <default class="obj/bottle/1/main"/>
    <default class="obj/vase/0/main"/>
  </default>

  <asset>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 4.37 0 0 4.37 0 2.5 4.37 0.05 0 4.37 0.05 2.5 -0.05 4.27 0 -0.05 4.27 2.5 -0.05 4.32 0 -0.05 4.32 2.5 2.143 4.27 0 2.143 4.27 2.5 2.143 4.32 0 2.143 4.32 2.5 3.043 4.27 0 3.043 4.27 2.5 3.043 4.32 0 3.043 4.32 2.5 4.37 4.27 0 4.37 4.27 2.5 4.37 4.32 0 4.37 4.32 2.5 2.093 4.27 2.1 2.093 4.27 2.5 2.093 4.32 2.1 2.093 4.32 2.5 3.093 4.27 2.1 3.093 4.27 2.5 3.093 4.32 2.1 3.093 4.32 2.5 0 -0.05 0 0 -0.05 2.5 0 4.37 0 0 4.37 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 4.37 0 0.05 4.37 2.5 4.27 -0.05 0 4.27 -0.05 2.5 4.27 0.724 0 4.27 0.724 2.5 4.32 -0.05 0 4.32 -0.05 2.5 4.32 0.724 0 4.32 0.724 2.5 4.27 1.624 0 4.27 1.624 2.5 4.27 4.37 0 4.27 4.37 2.5 4.32 1.624 0 4.32 1.624 2.5 4.32 4.37 0 4.32 4.37 2.5 4.27 0.674 2.1 4.27 0.674 2.5 4.27 1.674 2.1 4.27 1.674 2.5 4.32 0.674 2.1 4.32 0.674 2.5 4.32 1.674 2.1 4.32 1.674 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room1/walls" vertex="-0.05 4.32 0 -0.05 4.32 2.5 -0.05 4.37 0 -0.05 4.37 2.5 2.143 4.32 0 2.143 4.32 2.5 2.143 4.37 0 2.143 4.37 2.5 3.043 4.32 0 3.043 4.32 2.5 3.043 4.37 0 3.043 4.37 2.5 4.37 4.32 0 4.37 4.32 2.5 4.37 4.37 0 4.37 4.37 2.5 2.093 4.32 2.1 2.093 4.32 2.5 2.093 4.37 2.1 2.093 4.37 2.5 3.093 4.32 2.1 3.093 4.32 2.5 3.093 4.37 2.1 3.093 4.37 2.5 -0.05 6.43 0 -0.05 6.43 2.5 -0.05 6.48 0 -0.05 6.48 2.5 4.37 6.43 0 4.37 6.43 2.5 4.37 6.48 0 4.37 6.48 2.5 0 4.27 0 0 4.27 2.5 0 6.53 0 0 6.53 2.5 0.05 4.27 0 0.05 4.27 2.5 0.05 6.53 0 0.05 6.53 2.5 4.27 4.27 0 4.27 4.27 2.5 4.27 6.53 0 4.27 6.53 2.5 4.32 4.27 0 4.32 4.27 2.5 4.32 6.53 0 4.32 6.53 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room2/walls" vertex="4.27 0 0 4.27 0 2.5 4.27 0.05 0 4.27 0.05 2.5 6.53 0 0 6.53 0 2.5 6.53 0.05 0 6.53 0.05 2.5 4.27 4.27 0 4.27 4.27 2.5 4.27 4.32 0 4.27 4.32 2.5 5.229 4.27 0 5.229 4.27 2.5 5.229 4.32 0 5.229 4.32 2.5 6.129 4.27 0 6.129 4.27 2.5 6.129 4.32 0 6.129 4.32 2.5 6.53 4.27 0 6.53 4.27 2.5 6.53 4.32 0 6.53 4.32 2.5 5.179 4.27 2.1 5.179 4.27 2.5 5.179 4.32 2.1 5.179 4.32 2.5 6.179 4.27 2.1 6.179 4.27 2.5 6.179 4.32 2.1 6.179 4.32 2.5 4.32 -0.05 0 4.32 -0.05 2.5 4.32 0.724 0 4.32 0.724 2.5 4.37 -0.05 0 4.37 -0.05 2.5 4.37 0.724 0 4.37 0.724 2.5 4.32 1.624 0 4.32 1.624 2.5 4.32 4.37 0 4.32 4.37 2.5 4.37 1.624 0 4.37 1.624 2.5 4.37 4.37 0 4.37 4.37 2.5 4.32 0.674 2.1 4.32 0.674 2.5 4.32 1.674 2.1 4.32 1.674 2.5 4.37 0.674 2.1 4.37 0.674 2.5 4.37 1.674 2.1 4.37 1.674 2.5 6.43 -0.05 0 6.43 -0.05 2.5 6.43 2.499 0 6.43 2.499 2.5 6.48 -0.05 0 6.48 -0.05 2.5 6.48 2.499 0 6.48 2.499 2.5 6.43 3.399 0 6.43 3.399 2.5 6.43 4.37 0 6.43 4.37 2.5 6.48 3.399 0 6.48 3.399 2.5 6.48 4.37 0 6.48 4.37 2.5 6.43 2.449 2.1 6.43 2.449 2.5 6.43 3.449 2.1 6.43 3.449 2.5 6.48 2.449 2.1 6.48 2.449 2.5 6.48 3.449 2.1 6.48 3.449 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78"/>
    <mesh name="struct/room3/walls" vertex="6.43 0 0 6.43 0 2.5 6.43 0.05 0 6.43 0.05 2.5 8.69 0 0 8.69 0 2.5 8.69 0.05 0 8.69 0.05 2.5 6.43 4.27 0 6.43 4.27 2.5 6.43 4.32 0 6.43 4.32 2.5 8.69 4.27 0 8.69 4.27 2.5 8.69 4.32 0 8.69 4.32 2.5 6.48 -0.05 0 6.48 -0.05 2.5 6.48 2.499 0 6.48 2.499 2.5 6.53 -0.05 0 6.53 -0.05 2.5 6.53 2.499 0 6.53 2.499 2.5 6.48 3.399 0 6.48 3.399 2.5 6.48 4.37 0 6.48 4.37 2.5 6.53 3.399 0 6.53 3.399 2.5 6.53 4.37 0 6.53 4.37 2.5 6.48 2.449 2.1 6.48 2.449 2.5 6.48 3.449 2.1 6.48 3.449 2.5 6.53 2.449 2.1 6.53 2.449 2.5 6.53 3.449 2.1 6.53 3.449 2.5 8.59 -0.05 0 8.59 -0.05 2.5 8.59 4.37 0 8.59 4.37 2.5 8.64 -0.05 0 8.64 -0.05 2.5 8.64 4.37 0 8.64 4.37 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room4/walls" vertex="4.27 4.32 0 4.27 4.32 2.5 4.27 4.37 0 4.27 4.37 2.5 5.229 4.32 0 5.229 4.32 2.5 5.229 4.37 0 5.229 4.37 2.5 6.129 4.32 0 6.129 4.32 2.5 6.129 4.37 0 6.129 4.37 2.5 6.53 4.32 0 6.53 4.32 2.5 6.53 4.37 0 6.53 4.37 2.5 5.179 4.32 2.1 5.179 4.32 2.5 5.179 4.37 2.1 5.179 4.37 2.5 6.179 4.32 2.1 6.179 4.32 2.5 6.179 4.37 2.1 6.179 4.37 2.5 6.43 4.32 0 6.43 4.32 2.5 6.43 4.37 0 6.43 4.37 2.5 8.69 4.32 0 8.69 4.32 2.5 8.69 4.37 0 8.69 4.37 2.5 4.27 6.43 0 4.27 6.43 2.5 4.27 6.48 0 4.27 6.48 2.5 8.69 6.43 0 8.69 6.43 2.5 8.69 6.48 0 8.69 6.48 2.5 4.32 4.27 0 4.32 4.27 2.5 4.32 6.53 0 4.32 6.53 2.5 4.37 4.27 0 4.37 4.27 2.5 4.37 6.53 0 4.37 6.53 2.5 8.59 4.27 0 8.59 4.27 2.5 8.59 5.225 0 8.59 5.225 2.5 8.64 4.27 0 8.64 4.27 2.5 8.64 5.225 0 8.64 5.225 2.5 8.59 6.125 0 8.59 6.125 2.5 8.59 6.53 0 8.59 6.53 2.5 8.64 6.125 0 8.64 6.125 2.5 8.64 6.53 0 8.64 6.53 2.5 8.59 5.175 2.1 8.59 5.175 2.5 8.59 6.175 2.1 8.59 6.175 2.5 8.64 5.175 2.1 8.64 5.175 2.5 8.64 6.175 2.1 8.64 6.175 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70"/>
    <mesh name="struct/room5/walls" vertex="8.59 0 0 8.59 0 2.5 8.59 0.05 0 8.59 0.05 2.5 10.85 0 0 10.85 0 2.5 10.85 0.05 0 10.85 0.05 2.5 8.59 6.43 0 8.59 6.43 2.5 8.59 6.48 0 8.59 6.48 2.5 10.85 6.43 0 10.85 6.43 2.5 10.85 6.48 0 10.85 6.48 2.5 8.64 -0.05 0 8.64 -0.05 2.5 8.64 4.37 0 8.64 4.37 2.5 8.69 -0.05 0 8.69 -0.05 2.5 8.69 4.37 0 8.69 4.37 2.5 8.64 4.27 0 8.64 4.27 2.5 8.64 5.225 0 8.64 5.225 2.5 8.69 4.27 0 8.69 4.27 2.5 8.69 5.225 0 8.69 5.225 2.5 8.64 6.125 0 8.64 6.125 2.5 8.64 6.53 0 8.64 6.53 2.5 8.69 6.125 0 8.69 6.125 2.5 8.69 6.53 0 8.69 6.53 2.5 8.64 5.175 2.1 8.64 5.175 2.5 8.64 6.175 2.1 8.64 6.175 2.5 8.69 5.175 2.1 8.69 5.175 2.5 8.69 6.175 2.1 8.69 6.175 2.5 10.75 -0.05 0 10.75 -0.05 2.5 10.75 6.53 0 10.75 6.53 2.5 10.8 -0.05 0 10.8 -0.05 2.5 10.8 6.53 0 10.8 6.53 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 4.37 -0.05 0 4.37 -0.05 2.5 4.37 0 0 4.37 0 2.5 4.27 -0.05 0 4.27 -0.05 2.5 4.27 0 0 4.27 0 2.5 6.53 -0.05 0 6.53 -0.05 2.5 6.53 0 0 6.53 0 2.5 6.43 -0.05 0 6.43 -0.05 2.5 6.43 0 0 6.43 0 2.5 8.69 -0.05 0 8.69 -0.05 2.5 8.69 0 0 8.69 0 2.5 8.59 -0.05 0 8.59 -0.05 2.5 8.59 0 0 8.59 0 2.5 10.85 -0.05 0 10.85 -0.05 2.5 10.85 0 0 10.85 0 2.5 -0.05 6.48 0 -0.05 6.48 2.5 -0.05 6.53 0 -0.05 6.53 2.5 4.37 6.48 0 4.37 6.48 2.5 4.37 6.53 0 4.37 6.53 2.5 4.27 6.48 0 4.27 6.48 2.5 4.27 6.53 0 4.27 6.53 2.5 8.69 6.48 0 8.69 6.48 2.5 8.69 6.53 0 8.69 6.53 2.5 8.59 6.48 0 8.59 6.48 2.5 8.59 6.53 0 8.59 6.53 2.5 10.85 6.48 0 10.85 6.48 2.5 10.85 6.53 0 10.85 6.53 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 4.37 0 -0.05 4.37 2.5 0 -0.05 0 0 -0.05 2.5 0 4.37 0 0 4.37 2.5 -0.05 4.27 0 -0.05 4.27 2.5 -0.05 6.53 0 -0.05 6.53 2.5 0 4.27 0 0 4.27 2.5 0 6.53 0 0 6.53 2.5 10.8 -0.05 0 10.8 -0.05 2.5 10.8 6.53 0 10.8 6.53 2.5 10.85 -0.05 0 10.85 -0.05 2.5 10.85 6.53 0 10.85 6.53 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/couch/1/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/1/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/1/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_1_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_1_visual1.obj"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/toilet/1/visual0" content_type="model/obj" file="meshes/toilet_1_visual0.obj"/>
    <mesh name="obj/toilet/1/visual1" content_type="model/obj" file="meshes/toilet_1_visual1.obj"/>
    <mesh name="obj/toilet/1/visual2" content_type="model/obj" file="meshes/toilet_1_visual2.obj"/>
    <mesh name="obj/sink/1/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/1/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/refrigerator/0/visual0" content_type="model/obj" file="meshes/refrigerator_0_visual0.obj"/>
    <mesh name="obj/refrigerator/0/visual1" content_type="model/obj" file="meshes/refrigerator_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual0" content_type="model/obj" file="meshes/counter_0_visual0.obj"/>
    <mesh name="obj/counter/0/visual1" content_type="model/obj" file="meshes/counter_0_visual1.obj"/>
    <mesh name="obj/counter/0/visual2" content_type="model/obj" file="meshes/counter_0_visual2.obj"/>
    <mesh name="obj/book/0/visual0" content_type="model/obj" file="meshes/book_0_visual0.obj"/>
    <mesh name="obj/book/0/visual1" content_type="model/obj" file="meshes/book_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/0/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/0/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/bottle/1/visual0" content_type="model/obj" file="meshes/bottle_0_visual0.obj"/>
    <mesh name="obj/bottle/1/visual1" content_type="model/obj" file="meshes/bottle_0_visual1.obj"/>
    <mesh name="obj/bottle/1/visual2" content_type="model/obj" file="meshes/bottle_0_visual2.obj"/>
    <mesh name="obj/vase/0/visual0" content_type="model/obj" file="meshes/vase_0_visual0.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="6.4 4.24 0.1" pos="5.4 3.24 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="5.45 3.29 0.025" pos="5.4 3.24 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="2.21 0.05 1.25" pos="2.16 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="1.13 0.05 1.25" pos="5.4 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="1.13 0.05 1.25" pos="7.56 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="1.13 0.05 1.25" pos="9.72 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="1.0965 0.05 1.25" pos="1.0465 4.32 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.6635 0.05 1.25" pos="3.7065 4.32 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.4795 0.05 1.25" pos="4.7495 4.32 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.2005 0.05 1.25" pos="6.3295 4.32 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="1.13 0.05 1.25" pos="7.56 4.32 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="2.21 0.05 1.25" pos="2.16 6.48 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="2.21 0.05 1.25" pos="6.48 6.48 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="1.13 0.05 1.25" pos="9.72 6.48 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.05 2.21 1.25" pos="0 2.16 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="0.05 1.13 1.25" pos="0 5.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.05 0.387 1.25" pos="4.32 0.337 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="0.05 1.373 1.25" pos="4.32 2.997 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 1.13 1.25" pos="4.32 5.4 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 1.2745 1.25" pos="6.48 1.2245 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 0.4855 1.25" pos="6.48 3.8845 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 2.21 1.25" pos="8.64 2.16 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 0.4775 1.25" pos="8.64 4.7475 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="0.05 0.2025 1.25" pos="8.64 6.3275 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 3.29 1.25" pos="10.8 3.24 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="2.16 2.16 0.005" pos="2.16 2.16 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.65 0.453 0.329 1"/>
    <geom name="struct/room0/walls" pos="-1.68754e-14 -1.68754e-14 -1.02141e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.9 0.82 1" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="2.16 1.08 0.005" pos="2.16 5.4 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.733 0.596 0.444 1"/>
    <geom name="struct/room1/walls" pos="-1.9984e-14 -5.06262e-14 -1.17684e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.88 0.85 0.93 1" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="1.08 2.16 0.005" pos="5.4 2.16 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.757 0.578 0.438 1"/>
    <geom name="struct/room2/walls" pos="-2.84217e-14 -1.06581e-14 -6.88338e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.95 0.93 0.88 1" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="1.08 2.16 0.005" pos="7.56 2.16 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.793 0.864 0.912 1"/>
    <geom name="struct/room3/walls" pos="-5.06262e-14 -1.42109e-14 -8.43769e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.8 0.84 0.86 1" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="2.16 1.08 0.005" pos="6.48 5.4 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.798 0.812 0.856 1"/>
    <geom name="struct/room4/walls" pos="-5.9508e-14 -5.06262e-14 -1.19904e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.82 0.88 0.92 1" mesh="struct/room4/walls"/>
    <geom name="struct/room5/floor" size="1.08 3.24 0.005" pos="9.72 3.24 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.763 0.756 0.718 1"/>
    <geom name="struct/room5/walls" pos="-6.03961e-14 -1.9984e-14 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.85 0.91 0.84 1" mesh="struct/room5/walls"/>
    <geom name="struct/exterior/walls" pos="-4.79616e-14 -2.88658e-14 -1.11022e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="5.4 3.24 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="5.4 3.24 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="0.527 3.1672 0">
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
    <frame pos="4.05 3.6118 0" quat="0 0 0 1">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.224 0.225 0.243 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.101 0.111 0.151 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.014 0.527 0" quat="0.707107 0 0 0.707107">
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
    <frame pos="3.2697 5.9207 0" quat="0 0 0 1">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.876 0.854 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.707 0.644 0.547 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.8571 1.0503 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.876 0.854 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.707 0.644 0.547 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.5738 0.2538 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.908 0.906 0.889 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.172 0.366 0.162 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1538 0.1538 0.2071" pos="0 0 0.2071" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.08 0.08 0.4042" pos="0 0 0.8183" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.2268 2.0044 0" quat="0 0 0 1">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="2.77556e-16 1.13659e-17 -1.16573e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.961 0.936 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" pos="-4.23273e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.973 0.971 0.958 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/col0" size="0.2483 0.1839 0.22" pos="0.09 0 0.22" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.0975 0.205 0.2041" pos="-0.2458 0 0.5841" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.606 3.94 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.2943 6.1062 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/toilet/1/root">
        <geom name="obj/toilet/1/visual0" pos="-5.06539e-16 1.11072e-26 -3.10862e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.963 0.949 0.937 1" mesh="obj/toilet/1/visual0"/>
        <geom name="obj/toilet/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.818 0.807 0.791 1" mesh="obj/toilet/1/visual1"/>
        <geom name="obj/toilet/1/visual2" pos="3.88578e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.855 0.866 0.879 1" mesh="obj/toilet/1/visual2"/>
        <geom name="obj/toilet/1/col0" size="0.075 0.2 0.4213" pos="-0.2288 0 0.4213" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/1/col1" size="0.2288 0.17 0.095" pos="0.075 0 0.335" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.3622 6.1 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/sink/1/root">
        <geom name="obj/sink/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/1/visual0"/>
        <geom name="obj/sink/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/1/visual1"/>
        <geom name="obj/sink/1/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/1/visual2"/>
        <geom name="obj/sink/1/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/1/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.0415 3.3188 0">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.881 0.897 0.879 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.214 0.234 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.02 4.2903 0">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.794 0.624 0.433 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.813 0.803 0.764 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.821 0.834 0.861 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.994 4.242 0.8879" quat="0.814053 0 0 -0.580791">
      <body name="obj/book/0/root">
        <geom name="obj/book/0/visual0" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.628 0.105 0.106 1" mesh="obj/book/0/visual0"/>
        <geom name="obj/book/0/visual1" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.946 0.912 0.814 1" mesh="obj/book/0/visual1"/>
        <geom name="obj/book/0/col0" size="0.0776 0.1092 0.0192" pos="0 0 0.0192" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.1628 4.7437 0.8879" quat="0.307007 0 0 0.951707">
      <body name="obj/bottle/0/root">
        <geom name="obj/bottle/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.151 0.406 0.199 1" mesh="obj/bottle/0/visual0"/>
        <geom name="obj/bottle/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.955 0.921 0.84 1" mesh="obj/bottle/0/visual1"/>
        <geom name="obj/bottle/0/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.815 0.81 0.836 1" mesh="obj/bottle/0/visual2"/>
        <geom name="obj/bottle/0/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.1482 3.8629 0.8879" quat="0.953832 0 0 0.300341">
      <body name="obj/bottle/1/root">
        <geom name="obj/bottle/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.151 0.406 0.199 1" mesh="obj/bottle/1/visual0"/>
        <geom name="obj/bottle/1/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.955 0.921 0.84 1" mesh="obj/bottle/1/visual1"/>
        <geom name="obj/bottle/1/visual2" pos="0 0 -1.60982e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.815 0.81 0.836 1" mesh="obj/bottle/1/visual2"/>
        <geom name="obj/bottle/1/col0" size="0.0349 0.1554" pos="0 0 0.1554" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.9431 4.5787 0.8879" quat="0.977937 0 0 0.2089">
      <body name="obj/vase/0/root">
        <geom name="obj/vase/0/visual0" pos="0 0 -3.60822e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.869 0.844 0.766 1" mesh="obj/vase/0/visual0"/>
        <geom name="obj/vase/0/col0" size="0.045 0.1459" pos="0 0 0.1459" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
