# generated: spsoipf-make-suite --family swap_walkers --seed 0
name: swap_walkers_02
description: two robots swapping head-on among 5 crossing walkers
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
  center: [-0.077, -2.581]
  radius: 0.25
  velocity: [0.0, 0.534]
- id: walker1
  center: [-1.665, 2.513]
  radius: 0.25
  velocity: [0.0, -0.372]
- id: walker2
  center: [2.483, -4.113]
  radius: 0.25
  velocity: [0.0, 0.7]
- id: walker3
  center: [-1.483, -1.969]
  radius: 0.25
  velocity: [0.0, 0.626]
- id: walker4
  center: [1.492, 5.599]
  radius: 0.25
  velocity: [0.0, -0.69]
