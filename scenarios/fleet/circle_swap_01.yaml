# generated: spsoipf-make-suite --family circle_swap --seed 0
name: circle_swap_01
description: 8 robots on a 4 m circle swapping to the antipodes
robots:
- name: r0
  start: [0.536, 3.964, -1.705]
  goal: [-0.536, -3.964]
  radius: 0.2
- name: r1
  start: [-2.424, 3.182, -0.92]
  goal: [2.424, -3.182]
  radius: 0.2
- name: r2
  start: [-3.964, 0.536, -0.135]
  goal: [3.964, -0.536]
  radius: 0.2
- name: r3
  start: [-3.182, -2.424, 0.651]
  goal: [3.182, 2.424]
  radius: 0.2
- name: r4
  start: [-0.536, -3.964, 1.436]
  goal: [0.536, 3.964]
  radius: 0.2
- name: r5
  start: [2.424, -3.182, 2.222]
  goal: [-2.424, 3.182]
  radius: 0.2
- name: r6
  start: [3.964, -0.536, 3.007]
  goal: [-3.964, 0.536]
  radius: 0.2
- name: r7
  start: [3.182, 2.424, -2.491]
  goal: [-3.182, -2.424]
  radius: 0.2
goal_tolerance: 0.2
time_limit: 60.0
obstacles: []
