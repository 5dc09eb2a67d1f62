# generated: spsoipf-make-suite --family convoy --seed 0
name: convoy_02
description: a convoy of three overtaking a walker going its way at 0.3 m/s
robots:
- name: r0
  start: [0.0, 0.0, 0.0]
  goal: [10.0, 0.0]
  radius: 0.2
- name: r1
  start: [-1.169, 0.0, 0.0]
  goal: [8.831, 0.0]
  radius: 0.2
- name: r2
  start: [-2.339, 0.0, 0.0]
  goal: [7.661, 0.0]
  radius: 0.2
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: walker
  center: [1.659, 0.0]
  radius: 0.25
  velocity: [0.3, 0.0]
