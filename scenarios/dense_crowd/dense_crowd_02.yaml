# generated: spsoipf-make-suite --family dense_crowd --seed 0
name: dense_crowd_02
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
  - [4.765, -3.0]
  - [5.064, 0.0]
  - [5.364, 3.0]
  speed: 0.883
- id: pacer1
  radius: 0.25
  waypoints:
  - [5.181, 3.0]
  - [6.311, 0.0]
  - [7.442, -3.0]
  speed: 0.737
- id: pacer2
  radius: 0.25
  waypoints:
  - [3.597, 3.0]
  - [3.541, 0.0]
  - [3.485, -3.0]
  speed: 0.756
- id: pacer3
  radius: 0.25
  waypoints:
  - [7.728, -3.0]
  - [6.587, 0.0]
  - [5.446, 3.0]
  speed: 0.425
- id: pacer4
  radius: 0.25
  waypoints:
  - [5.02, 3.0]
  - [5.02, -3.0]
  speed: 0.377
- id: walker5
  center: [8.265, 2.086]
  radius: 0.25
  velocity: [-0.076, -0.522]
- id: walker6
  center: [5.667, 5.898]
  radius: 0.25
  velocity: [0.0, -0.544]
- id: walker7
  center: [3.398, -2.711]
  radius: 0.25
  velocity: [0.0, 0.966]
- id: walker8
  center: [2.122, -3.016]
  radius: 0.25
  velocity: [0.0, 0.465]
- id: walker9
  center: [7.365, -6.592]
  radius: 0.25
  velocity: [-0.428, 0.79]
- id: walker10
  center: [3.151, -9.397]
  radius: 0.25
  velocity: [0.0, 0.966]
- id: walker11
  center: [0.475, -2.995]
  radius: 0.25
  velocity: [0.322, 0.5]
- id: walker12
  center: [5.099, -5.236]
  radius: 0.25
  velocity: [0.0, 0.643]
- id: walker13
  center: [6.709, -5.632]
  radius: 0.25
  velocity: [-0.246, 0.436]
- id: walker14
  center: [4.744, -4.616]
  radius: 0.25
  velocity: [-0.275, 0.626]
