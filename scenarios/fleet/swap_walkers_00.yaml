# generated: spsoipf-make-suite --family swap_walkers --seed 0
name: swap_walkers_00
description: two robots swapping head-on among 4 crossing walkers
robots:
- name: r0
  start: [-4.0, 0.0, 0.0]
  goal: [4.0, 0.0]
  radius: 0.2
- name: r1
  start: [4.0, 0.0, 3.142]
  goal: [-4.0, 0.0]
  radius: 0.2
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: walker0
  center: [-1.72, -3.54]
  radius: 0.25
  velocity: [0.0, 0.518]
- id: walker1
  center: [0.199, -3.786]
  radius: 0.25
  velocity: [0.0, 0.63]
- id: walker2
  center: [-2.213, -0.516]
  radius: 0.25
  velocity: [0.0, 0.307]
- id: walker3
  center: [0.453, 1.599]
  radius: 0.25
  velocity: [0.0, -0.314]
