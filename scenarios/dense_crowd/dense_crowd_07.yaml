# generated: spsoipf-make-suite --family dense_crowd --seed 0
name: dense_crowd_07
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
  - [6.551, -3.0]
  - [6.917, 0.0]
  - [7.284, 3.0]
  speed: 0.928
- id: pacer1
  radius: 0.25
  waypoints:
  - [6.989, -3.0]
  - [6.989, 3.0]
  speed: 0.957
- id: pacer2
  radius: 0.25
  waypoints:
  - [4.448, 3.0]
  - [4.448, -3.0]
  speed: 0.649
- id: pacer3
  radius: 0.25
  waypoints:
  - [7.037, 3.0]
  - [7.037, -3.0]
  speed: 0.565
- id: pacer4
  radius: 0.25
  waypoints:
  - [2.077, -3.0]
  - [2.077, 3.0]
  speed: 0.437
- id: pacer5
  radius: 0.25
  waypoints:
  - [7.001, 3.0]
  - [7.001, -3.0]
  speed: 0.887
- id: walker6
  center: [7.742, -2.94]
  radius: 0.25
  velocity: [-0.109, 0.597]
- id: walker7
  center: [7.411, -4.149]
  radius: 0.25
  velocity: [0.0, 0.548]
- id: walker8
  center: [5.861, 6.287]
  radius: 0.25
  velocity: [0.237, -0.858]
- id: walker9
  center: [6.239, 2.754]
  radius: 0.25
  velocity: [0.303, -0.825]
- id: walker10
  center: [2.541, -4.586]
  radius: 0.25
  velocity: [0.0, 0.814]
- id: walker11
  center: [4.328, 2.058]
  radius: 0.25
  velocity: [0.0, -0.427]
- id: walker12
  center: [5.461, -2.292]
  radius: 0.25
  velocity: [0.0, 0.326]
- id: walker13
  center: [2.18, -10.435]
  radius: 0.25
  velocity: [0.0, 0.986]
- id: walker14
  center: [4.361, -9.901]
  radius: 0.25
  velocity: [-0.01, 0.832]
- id: walker15
  center: [0.403, 3.824]
  radius: 0.25
  velocity: [0.228, -0.529]
- id: walker16
  center: [2.119, -4.11]
  radius: 0.25
  velocity: [0.056, 0.354]
- id: walker17
  center: [6.108, -10.45]
  radius: 0.25
  velocity: [0.0, 0.883]
- id: walker18
  center: [6.661, -2.519]
  radius: 0.25
  velocity: [0.0, 0.516]
