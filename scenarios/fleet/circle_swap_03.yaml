# generated: spsoipf-make-suite --family circle_swap --seed 0
name: circle_swap_03
description: 16 robots on a 4 m circle swapping to the antipodes
robots:
- name: r0
  start: [-3.778, 1.315, -0.335]
  goal: [3.778, -1.315]
  radius: 0.2
- name: r1
  start: [-3.993, -0.231, 0.058]
  goal: [3.993, 0.231]
  radius: 0.2
- name: r2
  start: [-3.601, -1.742, 0.45]
  goal: [3.601, 1.742]
  radius: 0.2
- name: r3
  start: [-2.66, -2.987, 0.843]
  goal: [2.66, 2.987]
  radius: 0.2
- name: r4
  start: [-1.315, -3.778, 1.236]
  goal: [1.315, 3.778]
  radius: 0.2
- name: r5
  start: [0.231, -3.993, 1.629]
  goal: [-0.231, 3.993]
  radius: 0.2
- name: r6
  start: [1.742, -3.601, 2.021]
  goal: [-1.742, 3.601]
  radius: 0.2
- name: r7
  start: [2.987, -2.66, 2.414]
  goal: [-2.987, 2.66]
  radius: 0.2
- name: r8
  start: [3.778, -1.315, 2.807]
  goal: [-3.778, 1.315]
  radius: 0.2
- name: r9
  start: [3.993, 0.231, -3.084]
  goal: [-3.993, -0.231]
  radius: 0.2
- name: r10
  start: [3.601, 1.742, -2.691]
  goal: [-3.601, -1.742]
  radius: 0.2
- name: r11
  start: [2.66, 2.987, -2.298]
  goal: [-2.66, -2.987]
  radius: 0.2
- name: r12
  start: [1.315, 3.778, -1.906]
  goal: [-1.315, -3.778]
  radius: 0.2
- name: r13
  start: [-0.231, 3.993, -1.513]
  goal: [0.231, -3.993]
  radius: 0.2
- name: r14
  start: [-1.742, 3.601, -1.12]
  goal: [1.742, -3.601]
  radius: 0.2
- name: r15
  start: [-2.987, 2.66, -0.728]
  goal: [2.987, -2.66]
  radius: 0.2
goal_tolerance: 0.2
time_limit: 60.0
obstacles: []
