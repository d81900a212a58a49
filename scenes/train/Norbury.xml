<mujoco model="Norbury">
  <compiler angle="radian" meshdir="../../assets/furniture"/>

  <option timestep="0.004" integrator="implicitfast"/>

  <visual>
    <quality shadowsize="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.35 0.35 0.35" specular="0 0 0"/>
  </visual>

  <default>
    <default class="obj/toilet/0/main"/>
    <default class="obj/sink/0/main"/>
    <default class="obj/couch/0/main"/>
    <default class="obj/tv/0/main"/>
    <default class="obj/chair/0/main"/>
    <default class="obj/potted_plant/0/main"/>
    <default class="obj/bed/0/main"/>
    <default class="obj/chair/1/main"/>
    <default class="obj/bed/1/main"/>
    <default class="obj/toilet/1/main"/>
    <default class="obj/sink/1/main"/>
    <default class="obj/bed/2/main"/>
    <default class="obj/refrigerator/0/main"/>
    <default class="obj/counter/0/main"/>
    <default class="obj/oven/0/main"/>
    <default class="obj/clock/0/main"/>
    <default class="obj/clock/1/main"/>
    <default class="obj/clock/2/main"/>
  </default>

  <asset>
    <mesh name="struct/room0/walls" vertex="-0.05 0 0 -0.05 0 2.5 -0.05 0.05 0 -0.05 0.05 2.5 3.75 0 0 3.75 0 2.5 3.75 0.05 0 3.75 0.05 2.5 -0.05 1.8 0 -0.05 1.8 2.5 -0.05 1.85 0 -0.05 1.85 2.5 0.905 1.8 0 0.905 1.8 2.5 0.905 1.85 0 0.905 1.85 2.5 1.805 1.8 0 1.805 1.8 2.5 1.805 1.85 0 1.805 1.85 2.5 3.75 1.8 0 3.75 1.8 2.5 3.75 1.85 0 3.75 1.85 2.5 0.855 1.8 2.1 0.855 1.8 2.5 0.855 1.85 2.1 0.855 1.85 2.5 1.855 1.8 2.1 1.855 1.8 2.5 1.855 1.85 2.1 1.855 1.85 2.5 0 -0.05 0 0 -0.05 2.5 0 1.9 0 0 1.9 2.5 0.05 -0.05 0 0.05 -0.05 2.5 0.05 1.9 0 0.05 1.9 2.5 3.65 -0.05 0 3.65 -0.05 2.5 3.65 1.9 0 3.65 1.9 2.5 3.7 -0.05 0 3.7 -0.05 2.5 3.7 1.9 0 3.7 1.9 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room1/walls" vertex="-0.05 1.85 0 -0.05 1.85 2.5 -0.05 1.9 0 -0.05 1.9 2.5 0.905 1.85 0 0.905 1.85 2.5 0.905 1.9 0 0.905 1.9 2.5 1.805 1.85 0 1.805 1.85 2.5 1.805 1.9 0 1.805 1.9 2.5 3.75 1.85 0 3.75 1.85 2.5 3.75 1.9 0 3.75 1.9 2.5 0.855 1.85 2.1 0.855 1.85 2.5 0.855 1.9 2.1 0.855 1.9 2.5 1.855 1.85 2.1 1.855 1.85 2.5 1.855 1.9 2.1 1.855 1.9 2.5 -0.05 5.5 0 -0.05 5.5 2.5 -0.05 5.55 0 -0.05 5.55 2.5 3.75 5.5 0 3.75 5.5 2.5 3.75 5.55 0 3.75 5.55 2.5 0 1.8 0 0 1.8 2.5 0 5.6 0 0 5.6 2.5 0.05 1.8 0 0.05 1.8 2.5 0.05 5.6 0 0.05 5.6 2.5 3.65 1.8 0 3.65 1.8 2.5 3.65 2.714 0 3.65 2.714 2.5 3.7 1.8 0 3.7 1.8 2.5 3.7 2.714 0 3.7 2.714 2.5 3.65 3.614 0 3.65 3.614 2.5 3.65 5.6 0 3.65 5.6 2.5 3.7 3.614 0 3.7 3.614 2.5 3.7 5.6 0 3.7 5.6 2.5 3.65 2.664 2.1 3.65 2.664 2.5 3.65 3.664 2.1 3.65 3.664 2.5 3.7 2.664 2.1 3.7 2.664 2.5 3.7 3.664 2.1 3.7 3.664 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62"/>
    <mesh name="struct/room2/walls" vertex="3.65 0 0 3.65 0 2.5 3.65 0.05 0 3.65 0.05 2.5 5.6 0 0 5.6 0 2.5 5.6 0.05 0 5.6 0.05 2.5 3.65 5.5 0 3.65 5.5 2.5 3.65 5.55 0 3.65 5.55 2.5 5.6 5.5 0 5.6 5.5 2.5 5.6 5.55 0 5.6 5.55 2.5 3.7 -0.05 0 3.7 -0.05 2.5 3.7 1.9 0 3.7 1.9 2.5 3.75 -0.05 0 3.75 -0.05 2.5 3.75 1.9 0 3.75 1.9 2.5 3.7 1.8 0 3.7 1.8 2.5 3.7 2.714 0 3.7 2.714 2.5 3.75 1.8 0 3.75 1.8 2.5 3.75 2.714 0 3.75 2.714 2.5 3.7 3.614 0 3.7 3.614 2.5 3.7 5.6 0 3.7 5.6 2.5 3.75 3.614 0 3.75 3.614 2.5 3.75 5.6 0 3.75 5.6 2.5 3.7 2.664 2.1 3.7 2.664 2.5 3.7 3.664 2.1 3.7 3.664 2.5 3.75 2.664 2.1 3.75 2.664 2.5 3.75 3.664 2.1 3.75 3.664 2.5 5.5 -0.05 0 5.5 -0.05 2.5 5.5 3.75 0 5.5 3.75 2.5 5.55 -0.05 0 5.55 -0.05 2.5 5.55 3.75 0 5.55 3.75 2.5 5.5 3.65 0 5.5 3.65 2.5 5.5 4.103 0 5.5 4.103 2.5 5.55 3.65 0 5.55 3.65 2.5 5.55 4.103 0 5.55 4.103 2.5 5.5 5.003 0 5.5 5.003 2.5 5.5 5.6 0 5.5 5.6 2.5 5.55 5.003 0 5.55 5.003 2.5 5.55 5.6 0 5.55 5.6 2.5 5.5 4.053 2.1 5.5 4.053 2.5 5.5 5.053 2.1 5.5 5.053 2.5 5.55 4.053 2.1 5.55 4.053 2.5 5.55 5.053 2.1 5.55 5.053 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78"/>
    <mesh name="struct/room3/walls" vertex="5.5 0 0 5.5 0 2.5 5.5 0.05 0 5.5 0.05 2.5 7.45 0 0 7.45 0 2.5 7.45 0.05 0 7.45 0.05 2.5 5.5 3.65 0 5.5 3.65 2.5 5.5 3.7 0 5.5 3.7 2.5 5.978 3.65 0 5.978 3.65 2.5 5.978 3.7 0 5.978 3.7 2.5 6.878 3.65 0 6.878 3.65 2.5 6.878 3.7 0 6.878 3.7 2.5 7.45 3.65 0 7.45 3.65 2.5 7.45 3.7 0 7.45 3.7 2.5 5.928 3.65 2.1 5.928 3.65 2.5 5.928 3.7 2.1 5.928 3.7 2.5 6.928 3.65 2.1 6.928 3.65 2.5 6.928 3.7 2.1 6.928 3.7 2.5 5.55 -0.05 0 5.55 -0.05 2.5 5.55 3.75 0 5.55 3.75 2.5 5.6 -0.05 0 5.6 -0.05 2.5 5.6 3.75 0 5.6 3.75 2.5 7.35 -0.05 0 7.35 -0.05 2.5 7.35 3.75 0 7.35 3.75 2.5 7.4 -0.05 0 7.4 -0.05 2.5 7.4 3.75 0 7.4 3.75 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room4/walls" vertex="7.35 0 0 7.35 0 2.5 7.35 0.05 0 7.35 0.05 2.5 9.3 0 0 9.3 0 2.5 9.3 0.05 0 9.3 0.05 2.5 7.35 3.65 0 7.35 3.65 2.5 7.35 3.7 0 7.35 3.7 2.5 7.907 3.65 0 7.907 3.65 2.5 7.907 3.7 0 7.907 3.7 2.5 8.807 3.65 0 8.807 3.65 2.5 8.807 3.7 0 8.807 3.7 2.5 9.3 3.65 0 9.3 3.65 2.5 9.3 3.7 0 9.3 3.7 2.5 7.857 3.65 2.1 7.857 3.65 2.5 7.857 3.7 2.1 7.857 3.7 2.5 8.857 3.65 2.1 8.857 3.65 2.5 8.857 3.7 2.1 8.857 3.7 2.5 7.4 -0.05 0 7.4 -0.05 2.5 7.4 3.75 0 7.4 3.75 2.5 7.45 -0.05 0 7.45 -0.05 2.5 7.45 3.75 0 7.45 3.75 2.5 9.2 -0.05 0 9.2 -0.05 2.5 9.2 3.75 0 9.2 3.75 2.5 9.25 -0.05 0 9.25 -0.05 2.5 9.25 3.75 0 9.25 3.75 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room5/walls" vertex="9.2 0 0 9.2 0 2.5 9.2 0.05 0 9.2 0.05 2.5 11.15 0 0 11.15 0 2.5 11.15 0.05 0 11.15 0.05 2.5 9.2 3.65 0 9.2 3.65 2.5 9.2 3.7 0 9.2 3.7 2.5 9.729 3.65 0 9.729 3.65 2.5 9.729 3.7 0 9.729 3.7 2.5 10.629 3.65 0 10.629 3.65 2.5 10.629 3.7 0 10.629 3.7 2.5 11.15 3.65 0 11.15 3.65 2.5 11.15 3.7 0 11.15 3.7 2.5 9.679 3.65 2.1 9.679 3.65 2.5 9.679 3.7 2.1 9.679 3.7 2.5 10.679 3.65 2.1 10.679 3.65 2.5 10.679 3.7 2.1 10.679 3.7 2.5 9.25 -0.05 0 9.25 -0.05 2.5 9.25 3.75 0 9.25 3.75 2.5 9.3 -0.05 0 9.3 -0.05 2.5 9.3 3.75 0 9.3 3.75 2.5 11.05 -0.05 0 11.05 -0.05 2.5 11.05 3.75 0 11.05 3.75 2.5 11.1 -0.05 0 11.1 -0.05 2.5 11.1 3.75 0 11.1 3.75 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46"/>
    <mesh name="struct/room6/walls" vertex="5.5 3.7 0 5.5 3.7 2.5 5.5 3.75 0 5.5 3.75 2.5 5.978 3.7 0 5.978 3.7 2.5 5.978 3.75 0 5.978 3.75 2.5 6.878 3.7 0 6.878 3.7 2.5 6.878 3.75 0 6.878 3.75 2.5 7.45 3.7 0 7.45 3.7 2.5 7.45 3.75 0 7.45 3.75 2.5 5.928 3.7 2.1 5.928 3.7 2.5 5.928 3.75 2.1 5.928 3.75 2.5 6.928 3.7 2.1 6.928 3.7 2.5 6.928 3.75 2.1 6.928 3.75 2.5 7.35 3.7 0 7.35 3.7 2.5 7.35 3.75 0 7.35 3.75 2.5 7.907 3.7 0 7.907 3.7 2.5 7.907 3.75 0 7.907 3.75 2.5 8.807 3.7 0 8.807 3.7 2.5 8.807 3.75 0 8.807 3.75 2.5 9.3 3.7 0 9.3 3.7 2.5 9.3 3.75 0 9.3 3.75 2.5 7.857 3.7 2.1 7.857 3.7 2.5 7.857 3.75 2.1 7.857 3.75 2.5 8.857 3.7 2.1 8.857 3.7 2.5 8.857 3.75 2.1 8.857 3.75 2.5 9.2 3.7 0 9.2 3.7 2.5 9.2 3.75 0 9.2 3.75 2.5 9.729 3.7 0 9.729 3.7 2.5 9.729 3.75 0 9.729 3.75 2.5 10.629 3.7 0 10.629 3.7 2.5 10.629 3.75 0 10.629 3.75 2.5 11.15 3.7 0 11.15 3.7 2.5 11.15 3.75 0 11.15 3.75 2.5 9.679 3.7 2.1 9.679 3.7 2.5 9.679 3.75 2.1 9.679 3.75 2.5 10.679 3.7 2.1 10.679 3.7 2.5 10.679 3.75 2.1 10.679 3.75 2.5 5.5 5.5 0 5.5 5.5 2.5 5.5 5.55 0 5.5 5.55 2.5 11.15 5.5 0 11.15 5.5 2.5 11.15 5.55 0 11.15 5.55 2.5 5.55 3.65 0 5.55 3.65 2.5 5.55 4.103 0 5.55 4.103 2.5 5.6 3.65 0 5.6 3.65 2.5 5.6 4.103 0 5.6 4.103 2.5 5.55 5.003 0 5.55 5.003 2.5 5.55 5.6 0 5.55 5.6 2.5 5.6 5.003 0 5.6 5.003 2.5 5.6 5.6 0 5.6 5.6 2.5 5.55 4.053 2.1 5.55 4.053 2.5 5.55 5.053 2.1 5.55 5.053 2.5 5.6 4.053 2.1 5.6 4.053 2.5 5.6 5.053 2.1 5.6 5.053 2.5 11.05 3.65 0 11.05 3.65 2.5 11.05 5.6 0 11.05 5.6 2.5 11.1 3.65 0 11.1 3.65 2.5 11.1 5.6 0 11.1 5.6 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94 97 99 96 100 97 96 96 99 98 98 100 96 97 103 99 101 97 100 101 103 97 99 103 98 102 100 98 98 103 102 102 101 100 103 101 102 105 107 104 108 105 104 104 107 106 106 108 104 105 111 107 109 105 108 109 111 105 107 111 106 110 108 106 106 111 110 110 109 108 111 109 110"/>
    <mesh name="struct/exterior/walls" vertex="-0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 0 0 -0.05 0 2.5 3.75 -0.05 0 3.75 -0.05 2.5 3.75 0 0 3.75 0 2.5 3.65 -0.05 0 3.65 -0.05 2.5 3.65 0 0 3.65 0 2.5 5.6 -0.05 0 5.6 -0.05 2.5 5.6 0 0 5.6 0 2.5 5.5 -0.05 0 5.5 -0.05 2.5 5.5 0 0 5.5 0 2.5 7.45 -0.05 0 7.45 -0.05 2.5 7.45 0 0 7.45 0 2.5 7.35 -0.05 0 7.35 -0.05 2.5 7.35 0 0 7.35 0 2.5 9.3 -0.05 0 9.3 -0.05 2.5 9.3 0 0 9.3 0 2.5 9.2 -0.05 0 9.2 -0.05 2.5 9.2 0 0 9.2 0 2.5 11.15 -0.05 0 11.15 -0.05 2.5 11.15 0 0 11.15 0 2.5 -0.05 5.55 0 -0.05 5.55 2.5 -0.05 5.6 0 -0.05 5.6 2.5 3.75 5.55 0 3.75 5.55 2.5 3.75 5.6 0 3.75 5.6 2.5 3.65 5.55 0 3.65 5.55 2.5 3.65 5.6 0 3.65 5.6 2.5 5.6 5.55 0 5.6 5.55 2.5 5.6 5.6 0 5.6 5.6 2.5 5.5 5.55 0 5.5 5.55 2.5 5.5 5.6 0 5.5 5.6 2.5 11.15 5.55 0 11.15 5.55 2.5 11.15 5.6 0 11.15 5.6 2.5 -0.05 -0.05 0 -0.05 -0.05 2.5 -0.05 1.9 0 -0.05 1.9 2.5 0 -0.05 0 0 -0.05 2.5 0 1.9 0 0 1.9 2.5 -0.05 1.8 0 -0.05 1.8 2.5 -0.05 5.6 0 -0.05 5.6 2.5 0 1.8 0 0 1.8 2.5 0 5.6 0 0 5.6 2.5 11.1 -0.05 0 11.1 -0.05 2.5 11.1 3.75 0 11.1 3.75 2.5 11.15 -0.05 0 11.15 -0.05 2.5 11.15 3.75 0 11.15 3.75 2.5 11.1 3.65 0 11.1 3.65 2.5 11.1 5.6 0 11.1 5.6 2.5 11.15 3.65 0 11.15 3.65 2.5 11.15 5.6 0 11.15 5.6 2.5" face="1 3 0 4 1 0 0 3 2 2 4 0 1 7 3 5 1 4 5 7 1 3 7 2 6 4 2 2 7 6 6 5 4 7 5 6 9 11 8 12 9 8 8 11 10 10 12 8 9 15 11 13 9 12 13 15 9 11 15 10 14 12 10 10 15 14 14 13 12 15 13 14 17 19 16 20 17 16 16 19 18 18 20 16 17 23 19 21 17 20 21 23 17 19 23 18 22 20 18 18 23 22 22 21 20 23 21 22 25 27 24 28 25 24 24 27 26 26 28 24 25 31 27 29 25 28 29 31 25 27 31 26 30 28 26 26 31 30 30 29 28 31 29 30 33 35 32 36 33 32 32 35 34 34 36 32 33 39 35 37 33 36 37 39 33 35 39 34 38 36 34 34 39 38 38 37 36 39 37 38 41 43 40 44 41 40 40 43 42 42 44 40 41 47 43 45 41 44 45 47 41 43 47 42 46 44 42 42 47 46 46 45 44 47 45 46 49 51 48 52 49 48 48 51 50 50 52 48 49 55 51 53 49 52 53 55 49 51 55 50 54 52 50 50 55 54 54 53 52 55 53 54 57 59 56 60 57 56 56 59 58 58 60 56 57 63 59 61 57 60 61 63 57 59 63 58 62 60 58 58 63 62 62 61 60 63 61 62 65 67 64 68 65 64 64 67 66 66 68 64 65 71 67 69 65 68 69 71 65 67 71 66 70 68 66 66 71 70 70 69 68 71 69 70 73 75 72 76 73 72 72 75 74 74 76 72 73 79 75 77 73 76 77 79 73 75 79 74 78 76 74 74 79 78 78 77 76 79 77 78 81 83 80 84 81 80 80 83 82 82 84 80 81 87 83 85 81 84 85 87 81 83 87 82 86 84 82 82 87 86 86 85 84 87 85 86 89 91 88 92 89 88 88 91 90 90 92 88 89 95 91 93 89 92 93 95 89 91 95 90 94 92 90 90 95 94 94 93 92 95 93 94"/>
    <mesh name="obj/toilet/0/visual0" content_type="model/obj" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="obj/toilet/0/visual1" content_type="model/obj" file="meshes/toilet_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/0/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/0/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/couch/0/visual0" content_type="model/obj" file="meshes/couch_0_visual0.obj"/>
    <mesh name="obj/couch/0/visual1" content_type="model/obj" file="meshes/couch_0_visual1.obj"/>
    <mesh name="obj/couch/0/visual2" content_type="model/obj" file="meshes/couch_0_visual2.obj"/>
    <mesh name="obj/tv/0/visual0" content_type="model/obj" file="meshes/tv_1_visual0.obj"/>
    <mesh name="obj/tv/0/visual1" content_type="model/obj" file="meshes/tv_1_visual1.obj"/>
    <mesh name="obj/tv/0/visual2" content_type="model/obj" file="meshes/tv_1_visual2.obj"/>
    <mesh name="obj/chair/0/visual0" content_type="model/obj" file="meshes/chair_1_visual0.obj"/>
    <mesh name="obj/chair/0/visual1" content_type="model/obj" file="meshes/chair_1_visual1.obj"/>
    <mesh name="obj/chair/0/visual2" content_type="model/obj" file="meshes/chair_1_visual2.obj"/>
    <mesh name="obj/potted_plant/0/visual0" content_type="model/obj" file="meshes/potted_plant_0_visual0.obj"/>
    <mesh name="obj/potted_plant/0/visual1" content_type="model/obj" file="meshes/potted_plant_0_visual1.obj"/>
    <mesh name="obj/bed/0/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/0/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/0/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="obj/chair/1/visual0" content_type="model/obj" file="meshes/chair_0_visual0.obj"/>
    <mesh name="obj/chair/1/visual1" content_type="model/obj" file="meshes/chair_0_visual1.obj"/>
    <mesh name="obj/bed/1/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/1/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/1/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
    <mesh name="obj/toilet/1/visual0" content_type="model/obj" file="meshes/toilet_0_visual0.obj"/>
    <mesh name="obj/toilet/1/visual1" content_type="model/obj" file="meshes/toilet_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual0" content_type="model/obj" file="meshes/sink_0_visual0.obj"/>
    <mesh name="obj/sink/1/visual1" content_type="model/obj" file="meshes/sink_0_visual1.obj"/>
    <mesh name="obj/sink/1/visual2" content_type="model/obj" file="meshes/sink_0_visual2.obj"/>
    <mesh name="obj/bed/2/visual0" content_type="model/obj" file="meshes/bed_1_visual0.obj"/>
    <mesh name="obj/bed/2/visual1" content_type="model/obj" file="meshes/bed_1_visual1.obj"/>
    <mesh name="obj/bed/2/visual2" content_type="model/obj" file="meshes/bed_1_visual2.obj"/>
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
    <mesh name="obj/clock/1/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/1/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/1/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
    <mesh name="obj/clock/2/visual0" content_type="model/obj" file="meshes/clock_0_visual0.obj"/>
    <mesh name="obj/clock/2/visual1" content_type="model/obj" file="meshes/clock_0_visual1.obj"/>
    <mesh name="obj/clock/2/visual2" content_type="model/obj" file="meshes/clock_0_visual2.obj"/>
  </asset>

  <worldbody>
    <geom name="struct/floor/col" size="6.55 3.775 0.1" pos="5.55 2.775 0" type="plane" group="3"/>
    <geom name="struct/ceiling" size="5.6 2.825 0.025" pos="5.55 2.775 2.525" type="box" contype="0" conaffinity="0" group="1" rgba="0.96 0.96 0.95 1"/>
    <geom name="struct/wall/col0" size="1.9 0.05 1.25" pos="1.85 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col1" size="0.975 0.05 1.25" pos="4.625 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col2" size="0.975 0.05 1.25" pos="6.475 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col3" size="0.975 0.05 1.25" pos="8.325 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col4" size="0.975 0.05 1.25" pos="10.175 0 1.25" type="box" group="3"/>
    <geom name="struct/wall/col5" size="0.4775 0.05 1.25" pos="0.4275 1.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col6" size="0.9725 0.05 1.25" pos="2.7775 1.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col7" size="0.239 0.05 1.25" pos="5.739 3.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col8" size="0.286 0.05 1.25" pos="7.164 3.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col9" size="0.2785 0.05 1.25" pos="7.6285 3.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col10" size="0.2465 0.05 1.25" pos="9.0535 3.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col11" size="0.2645 0.05 1.25" pos="9.4645 3.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col12" size="0.2605 0.05 1.25" pos="10.8895 3.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col13" size="1.9 0.05 1.25" pos="1.85 5.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col14" size="0.975 0.05 1.25" pos="4.625 5.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col15" size="2.825 0.05 1.25" pos="8.325 5.55 1.25" type="box" group="3"/>
    <geom name="struct/wall/col16" size="0.05 0.975 1.25" pos="0 0.925 1.25" type="box" group="3"/>
    <geom name="struct/wall/col17" size="0.05 1.9 1.25" pos="0 3.7 1.25" type="box" group="3"/>
    <geom name="struct/wall/col18" size="0.05 0.975 1.25" pos="3.7 0.925 1.25" type="box" group="3"/>
    <geom name="struct/wall/col19" size="0.05 0.457 1.25" pos="3.7 2.257 1.25" type="box" group="3"/>
    <geom name="struct/wall/col20" size="0.05 0.993 1.25" pos="3.7 4.607 1.25" type="box" group="3"/>
    <geom name="struct/wall/col21" size="0.05 1.9 1.25" pos="5.55 1.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col22" size="0.05 0.2265 1.25" pos="5.55 3.8765 1.25" type="box" group="3"/>
    <geom name="struct/wall/col23" size="0.05 0.2985 1.25" pos="5.55 5.3015 1.25" type="box" group="3"/>
    <geom name="struct/wall/col24" size="0.05 1.9 1.25" pos="7.4 1.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col25" size="0.05 1.9 1.25" pos="9.25 1.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col26" size="0.05 1.9 1.25" pos="11.1 1.85 1.25" type="box" group="3"/>
    <geom name="struct/wall/col27" size="0.05 0.975 1.25" pos="11.1 4.625 1.25" type="box" group="3"/>
    <geom name="struct/room0/floor" size="1.85 0.925 0.005" pos="1.85 0.925 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.769 0.89 0.907 1"/>
    <geom name="struct/room0/walls" pos="-1.4877e-14 -7.21645e-15 -1.02141e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.88 0.78 1" mesh="struct/room0/walls"/>
    <geom name="struct/room1/floor" size="1.85 1.85 0.005" pos="1.85 3.7 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.666 0.445 0.335 1"/>
    <geom name="struct/room1/walls" pos="-1.59872e-14 -3.37508e-14 -1.13243e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.82 0.88 0.92 1" mesh="struct/room1/walls"/>
    <geom name="struct/room2/floor" size="0.925 2.775 0.005" pos="4.625 2.775 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.702 0.591 0.458 1"/>
    <geom name="struct/room2/walls" pos="-2.4869e-14 -1.46549e-14 -6.66134e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.85 0.91 0.84 1" mesh="struct/room2/walls"/>
    <geom name="struct/room3/floor" size="0.925 1.85 0.005" pos="6.475 1.85 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.734 0.554 0.41 1"/>
    <geom name="struct/room3/walls" pos="-3.4639e-14 -9.10383e-15 -6.88338e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.9 0.84 0.84 1" mesh="struct/room3/walls"/>
    <geom name="struct/room4/floor" size="0.925 1.85 0.005" pos="8.325 1.85 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.759 0.876 0.909 1"/>
    <geom name="struct/room4/walls" pos="-5.15143e-14 -1.06581e-14 -7.99361e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.8 0.84 0.86 1" mesh="struct/room4/walls"/>
    <geom name="struct/room5/floor" size="0.925 1.85 0.005" pos="10.175 1.85 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.677 0.611 0.426 1"/>
    <geom name="struct/room5/walls" pos="-5.50671e-14 -9.10383e-15 -6.21725e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.95 0.93 0.88 1" mesh="struct/room5/walls"/>
    <geom name="struct/room6/floor" size="2.775 0.925 0.005" pos="8.325 4.625 -0.005" type="box" contype="0" conaffinity="0" group="1" rgba="0.76 0.768 0.696 1"/>
    <geom name="struct/room6/walls" pos="-6.75016e-14 -3.73035e-14 -1.04361e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.93 0.9 0.82 1" mesh="struct/room6/walls"/>
    <geom name="struct/exterior/walls" pos="-4.9738e-14 -2.44249e-14 -1.04361e-14" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.6 0.6 0.62 1" mesh="struct/exterior/walls"/>
    <light name="struct/light0" castshadow="false" pos="5.55 2.775 4.5" dir="0.282216 0.188144 -0.940721" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <light name="struct/light1" castshadow="false" pos="5.55 2.775 4.5" dir="-0.357771 -0.268328 -0.894427" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05" type="directional"/>
    <frame pos="0.4132 0.4619 0">
      <body name="obj/toilet/0/root">
        <geom name="obj/toilet/0/visual0" pos="2.77556e-16 1.13659e-17 -1.16573e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.961 0.936 1" mesh="obj/toilet/0/visual0"/>
        <geom name="obj/toilet/0/visual1" pos="-4.23273e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.973 0.971 0.958 1" mesh="obj/toilet/0/visual1"/>
        <geom name="obj/toilet/0/col0" size="0.2483 0.1839 0.22" pos="0.09 0 0.22" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/0/col1" size="0.0975 0.205 0.2041" pos="-0.2458 0 0.5841" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="3.32 1.0974 0" quat="0 0 0 1">
      <body name="obj/sink/0/root">
        <geom name="obj/sink/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/0/visual0"/>
        <geom name="obj/sink/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/0/visual1"/>
        <geom name="obj/sink/0/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/0/visual2"/>
        <geom name="obj/sink/0/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/0/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="0.527 4.2274 0">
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
    <frame pos="3.43 4.7 0" quat="0 0 0 1">
      <body name="obj/tv/0/root">
        <geom name="obj/tv/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.224 0.225 0.243 1" mesh="obj/tv/0/visual0"/>
        <geom name="obj/tv/0/visual1" pos="1.04083e-16 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/tv/0/visual1"/>
        <geom name="obj/tv/0/visual2" pos="4.85723e-17 0 -2.33147e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.101 0.111 0.151 1" mesh="obj/tv/0/visual2"/>
        <geom name="obj/tv/0/col0" size="0.2 0.3 0.015" pos="0 0 0.015" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col1" size="0.03 0.05 0.26" pos="-0.09 0 0.29" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/tv/0/col2" size="0.0515 0.5846 0.3332" pos="-0.0685 0 0.8832" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="2.0631 5.1009 0" quat="0.707107 0 0 -0.707107">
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
    <frame pos="3.3612 2.1777 0" quat="0.707107 0 0 0.707107">
      <body name="obj/potted_plant/0/root">
        <geom name="obj/potted_plant/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.726 0.402 0.253 1" mesh="obj/potted_plant/0/visual0"/>
        <geom name="obj/potted_plant/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.227 0.462 0.187 1" mesh="obj/potted_plant/0/visual1"/>
        <geom name="obj/potted_plant/0/col0" size="0.1862 0.1853" pos="0.0118 0.0032 0.1853" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/potted_plant/0/col1" size="0.1942 0.2975" pos="0.0118 0.0032 0.6681" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="4.6851 1.0503 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/0/root">
        <geom name="obj/bed/0/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/bed/0/visual0"/>
        <geom name="obj/bed/0/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.876 0.854 1" mesh="obj/bed/0/visual1"/>
        <geom name="obj/bed/0/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.707 0.644 0.547 1" mesh="obj/bed/0/visual2"/>
        <geom name="obj/bed/0/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/0/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="5.2582 3.3924 0" quat="0 0 0 1">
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
    <frame pos="6.1093 1.0503 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/1/root">
        <geom name="obj/bed/1/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/bed/1/visual0"/>
        <geom name="obj/bed/1/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.876 0.854 1" mesh="obj/bed/1/visual1"/>
        <geom name="obj/bed/1/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.707 0.644 0.547 1" mesh="obj/bed/1/visual2"/>
        <geom name="obj/bed/1/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/1/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.8368 2.1446 0" quat="0 0 0 1">
      <body name="obj/toilet/1/root">
        <geom name="obj/toilet/1/visual0" pos="2.77556e-16 1.13659e-17 -1.16573e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.947 0.961 0.936 1" mesh="obj/toilet/1/visual0"/>
        <geom name="obj/toilet/1/visual1" pos="-4.23273e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.973 0.971 0.958 1" mesh="obj/toilet/1/visual1"/>
        <geom name="obj/toilet/1/col0" size="0.2483 0.1839 0.22" pos="0.09 0 0.22" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/toilet/1/col1" size="0.0975 0.205 0.2041" pos="-0.2458 0 0.5841" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.78 0.8086 0">
      <body name="obj/sink/1/root">
        <geom name="obj/sink/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.803 0.629 0.44 1" mesh="obj/sink/1/visual0"/>
        <geom name="obj/sink/1/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.596 0.594 0.575 1" mesh="obj/sink/1/visual1"/>
        <geom name="obj/sink/1/visual2" pos="1.09288e-16 -8.23994e-18 -7.32747e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.841 0.861 0.87 1" mesh="obj/sink/1/visual2"/>
        <geom name="obj/sink/1/col0" size="0.31 0.3981 0.4569" pos="0 0 0.4569" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/sink/1/col1" size="0.03 0.12" pos="-0.25 0 1.0337" type="cylinder" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="10.1707 1.0503 0" quat="0.707107 0 0 0.707107">
      <body name="obj/bed/2/root">
        <geom name="obj/bed/2/visual0" pos="-1.70003e-16 0 -3.33067e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.061 0.061 0.072 1" mesh="obj/bed/2/visual0"/>
        <geom name="obj/bed/2/visual1" pos="3.747e-16 0 -3.38618e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.903 0.876 0.854 1" mesh="obj/bed/2/visual1"/>
        <geom name="obj/bed/2/visual2" pos="-2.77556e-15 0 -3.88578e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.707 0.644 0.547 1" mesh="obj/bed/2/visual2"/>
        <geom name="obj/bed/2/col0" size="0.9553 0.486 0.31" pos="0.025 0 0.31" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
        <geom name="obj/bed/2/col1" size="0.025 0.486 0.463" pos="-0.9553 0 0.463" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.2892 5.1485 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/refrigerator/0/root">
        <geom name="obj/refrigerator/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.881 0.897 0.879 1" mesh="obj/refrigerator/0/visual0"/>
        <geom name="obj/refrigerator/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.213 0.214 0.234 1" mesh="obj/refrigerator/0/visual1"/>
        <geom name="obj/refrigerator/0/col0" size="0.3155 0.3729 0.897" pos="-0.016 0 0.897" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.2607 5.17 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/counter/0/root">
        <geom name="obj/counter/0/visual0" pos="-3.46945e-17 0 -1.05471e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.794 0.624 0.433 1" mesh="obj/counter/0/visual0"/>
        <geom name="obj/counter/0/visual1" pos="0 0 -4.66294e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.813 0.803 0.764 1" mesh="obj/counter/0/visual1"/>
        <geom name="obj/counter/0/visual2" pos="-7.77156e-16 0 -1.88738e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.821 0.834 0.861 1" mesh="obj/counter/0/visual2"/>
        <geom name="obj/counter/0/col0" size="0.31 0.5886 0.4439" pos="0 0 0.4439" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="9.1555 5.159 0" quat="0.707107 0 0 -0.707107">
      <body name="obj/oven/0/root">
        <geom name="obj/oven/0/visual0" pos="-3.98986e-17 8.47033e-21 -1.22125e-15" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.728 0.744 0.761 1" mesh="obj/oven/0/visual0"/>
        <geom name="obj/oven/0/visual1" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.062 0.06 0.072 1" mesh="obj/oven/0/visual1"/>
        <geom name="obj/oven/0/col0" size="0.31 0.2962 0.4583" pos="-0.011 0 0.4583" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.6237 5.1198 0.8879" quat="0.987259 0 0 -0.159121">
      <body name="obj/clock/0/root">
        <geom name="obj/clock/0/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.67 0.142 0.115 1" mesh="obj/clock/0/visual0"/>
        <geom name="obj/clock/0/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.951 0.945 0.905 1" mesh="obj/clock/0/visual1"/>
        <geom name="obj/clock/0/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.063 0.063 0.074 1" mesh="obj/clock/0/visual2"/>
        <geom name="obj/clock/0/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="8.3699 5.1068 0.8879" quat="0.841361 0 0 0.540474">
      <body name="obj/clock/1/root">
        <geom name="obj/clock/1/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.67 0.142 0.115 1" mesh="obj/clock/1/visual0"/>
        <geom name="obj/clock/1/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.951 0.945 0.905 1" mesh="obj/clock/1/visual1"/>
        <geom name="obj/clock/1/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.063 0.063 0.074 1" mesh="obj/clock/1/visual2"/>
        <geom name="obj/clock/1/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
    <frame pos="7.9459 5.1824 0.8879" quat="0.950019 0 0 0.312192">
      <body name="obj/clock/2/root">
        <geom name="obj/clock/2/visual0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.67 0.142 0.115 1" mesh="obj/clock/2/visual0"/>
        <geom name="obj/clock/2/visual1" pos="-5.89806e-17 0 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.951 0.945 0.905 1" mesh="obj/clock/2/visual1"/>
        <geom name="obj/clock/2/visual2" pos="-7.28584e-17 -8.23994e-18 -3.88578e-16" quat="1 0 0 0" type="mesh" contype="0" conaffinity="0" group="1" rgba="0.063 0.063 0.074 1" mesh="obj/clock/2/visual2"/>
        <geom name="obj/clock/2/col0" size="0.03 0.1 0.1268" pos="-0.005 0 0.1268" type="box" group="3" rgba="0.9 0.3 0.3 0.4"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
