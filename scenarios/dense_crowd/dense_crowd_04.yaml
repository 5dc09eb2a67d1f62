# generated: spsoipf-make-suite --family dense_crowd --seed 0
name: dense_crowd_04
description: 15 walkers crossing and pacing across the line to the goal, up to 1 m/s
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: pacer0
  radius: 0.25
  waypoints:
  - [7.195, -3.0]
  - [7.195, 3.0]
  speed: 0.512
- id: pacer1
  radius: 0.25
  waypoints:
  - [4.439, -3.0]
  - [4.439, 3.0]
  speed: 0.42
- id: pacer2
  radius: 0.25
  waypoints:
  - [4.227, 3.0]
  - [3.474, 0.0]
  - [2.721, -3.0]
  speed: 0.792
- id: pacer3
  radius: 0.25
  waypoints:
  - [7.166, 3.0]
  - [6.642, 0.0]
  - [6.118, -3.0]
  speed: 0.859
- id: pacer4
  radius: 0.25
  waypoints:
  - [6.074, -3.0]
  - [7.467, 0.0]
  - [8.859, 3.0]
  speed: 0.73
- id: walker5
  center: [2.671, 2.457]
  radius: 0.25
  velocity: [0.0, -0.499]
- id: walker6
  center: [2.702, -0.547]
  radius: 0.25
  velocity: [-0.246, 0.441]
- id: walker7
  center: [7.57, -1.801]
  radius: 0.25
  velocity: [0.121, 0.692]
- id: walker8
  center: [2.18, -3.016]
  radius: 0.25
  velocity: [0.232, 0.479]
- id: walker9
  center: [4.683, 8.504]
  radius: 0.25
  velocity: [0.0, -0.778]
- id: walker10
  center: [4.639, -7.106]
  radius: 0.25
  velocity: [0.0, 0.871]
- id: walker11
  center: [3.42, 2.783]
  radius: 0.25
  velocity: [-0.243, -0.747]
- id: walker12
  center: [4.625, -3.834]
  radius: 0.25
  velocity: [0.0, 0.302]
- id: walker13
  center: [4.024, -8.059]
  radius: 0.25
  velocity: [0.0, 0.686]
- id: walker14
  center: [3.27, 6.881]
  radius: 0.25
  velocity: [0.0, -0.951]
