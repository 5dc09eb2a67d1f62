# generated: spsoipf-make-suite --family dense_crowd --seed 0
name: dense_crowd_01
description: 19 walkers crossing and pacing across the line to the goal, up to 1 m/s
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
  - [7.742, -3.0]
  - [7.742, 3.0]
  speed: 0.323
- id: pacer1
  radius: 0.25
  waypoints:
  - [6.574, -3.0]
  - [6.574, 3.0]
  speed: 0.361
- id: pacer2
  radius: 0.25
  waypoints:
  - [3.532, 3.0]
  - [3.532, -3.0]
  speed: 0.948
- id: pacer3
  radius: 0.25
  waypoints:
  - [8.822, -3.0]
  - [7.993, 0.0]
  - [7.165, 3.0]
  speed: 0.949
- id: pacer4
  radius: 0.25
  waypoints:
  - [7.251, 3.0]
  - [7.858, 0.0]
  - [8.465, -3.0]
  speed: 0.548
- id: pacer5
  radius: 0.25
  waypoints:
  - [5.632, -3.0]
  - [4.286, 0.0]
  - [2.94, 3.0]
  speed: 0.81
- id: walker6
  center: [7.813, -5.014]
  radius: 0.25
  velocity: [-0.235, 0.91]
- id: walker7
  center: [-0.651, -7.0]
  radius: 0.25
  velocity: [0.397, 0.623]
- id: walker8
  center: [6.023, -4.953]
  radius: 0.25
  velocity: [0.0, 0.373]
- id: walker9
  center: [6.848, 2.919]
  radius: 0.25
  velocity: [-0.298, -0.457]
- id: walker10
  center: [5.875, -0.755]
  radius: 0.25
  velocity: [0.0, 0.686]
- id: walker11
  center: [6.576, 4.09]
  radius: 0.25
  velocity: [0.0, -0.383]
- id: walker12
  center: [4.66, 2.556]
  radius: 0.25
  velocity: [0.0, -0.617]
- id: walker13
  center: [6.877, 9.321]
  radius: 0.25
  velocity: [0.0, -0.692]
- id: walker14
  center: [4.584, -5.28]
  radius: 0.25
  velocity: [0.0, 0.858]
- id: walker15
  center: [2.908, 10.648]
  radius: 0.25
  velocity: [0.0, -0.859]
- id: walker16
  center: [2.196, -10.104]
  radius: 0.25
  velocity: [0.0, 0.911]
- id: walker17
  center: [5.224, -1.059]
  radius: 0.25
  velocity: [0.0, 0.769]
- id: walker18
  center: [6.255, -9.289]
  radius: 0.25
  velocity: [-0.175, 0.671]
