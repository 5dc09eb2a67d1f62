# generated: spsoipf-make-suite --family swap_walkers --seed 0
name: swap_walkers_01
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
  center: [2.293, 1.213]
  radius: 0.25
  velocity: [0.0, -0.327]
- id: walker1
  center: [-2.594, -2.783]
  radius: 0.25
  velocity: [0.0, 0.618]
- id: walker2
  center: [1.866, 0.569]
  radius: 0.25
  velocity: [0.0, -0.5]
- id: walker3
  center: [2.007, 2.937]
  radius: 0.25
  velocity: [0.0, -0.512]
- id: walker4
  center: [-0.58, 5.899]
  radius: 0.25
  velocity: [0.0, -0.684]
