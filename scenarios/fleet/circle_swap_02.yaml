# generated: spsoipf-make-suite --family circle_swap --seed 0
name: circle_swap_02
description: 12 robots on a 4 m circle swapping to the antipodes
robots:
- name: r0
  start: [-3.386, 2.13, -0.561]
  goal: [3.386, -2.13]
  radius: 0.2
- name: r1
  start: [-3.997, 0.151, -0.038]
  goal: [3.997, -0.151]
  radius: 0.2
- name: r2
  start: [-3.537, -1.868, 0.486]
  goal: [3.537, 1.868]
  radius: 0.2
- name: r3
  start: [-2.13, -3.386, 1.009]
  goal: [2.13, 3.386]
  radius: 0.2
- name: r4
  start: [-0.151, -3.997, 1.533]
  goal: [0.151, 3.997]
  radius: 0.2
- name: r5
  start: [1.868, -3.537, 2.057]
  goal: [-1.868, 3.537]
  radius: 0.2
- name: r6
  start: [3.386, -2.13, 2.58]
  goal: [-3.386, 2.13]
  radius: 0.2
- name: r7
  start: [3.997, -0.151, 3.104]
  goal: [-3.997, 0.151]
  radius: 0.2
- name: r8
  start: [3.537, 1.868, -2.656]
  goal: [-3.537, -1.868]
  radius: 0.2
- name: r9
  start: [2.13, 3.386, -2.132]
  goal: [-2.13, -3.386]
  radius: 0.2
- name: r10
  start: [0.151, 3.997, -1.609]
  goal: [-0.151, -3.997]
  radius: 0.2
- name: r11
  start: [-1.868, 3.537, -1.085]
  goal: [1.868, -3.537]
  radius: 0.2
goal_tolerance: 0.2
time_limit: 60.0
obstacles: []
