# generated: spsoipf-make-suite --family convoy --seed 0
name: convoy_01
description: a convoy of three overtaking a walker going its way at 0.3 m/s
robots:
- name: r0
  start: [0.0, 0.0, 0.0]
  goal: [10.0, 0.0]
  radius: 0.2
- name: r1
  start: [-0.894, 0.0, 0.0]
  goal: [9.106, 0.0]
  radius: 0.2
- name: r2
  start: [-1.788, 0.0, 0.0]
  goal: [8.212, 0.0]
  radius: 0.2
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: walker
  center: [2.169, 0.0]
  radius: 0.25
  velocity: [0.3, 0.0]
