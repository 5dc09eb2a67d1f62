# generated: spsoipf-make-suite --family crossing_crowd --seed 0
name: crossing_crowd_00
description: 7 walkers crossing the line to the goal
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: walker0
  center: [5.343, 6.832]
  radius: 0.25
  velocity: [0.0, -0.683]
- id: walker1
  center: [2.352, -2.684]
  radius: 0.25
  velocity: [0.0, 0.615]
- id: walker2
  center: [6.354, -2.47]
  radius: 0.25
  velocity: [0.0, 0.302]
- id: walker3
  center: [2.65, -1.998]
  radius: 0.25
  velocity: [0.0, 0.605]
- id: walker4
  center: [2.765, 3.321]
  radius: 0.25
  velocity: [0.0, -0.426]
- id: walker5
  center: [2.201, -2.167]
  radius: 0.25
  velocity: [0.0, 0.405]
- id: walker6
  center: [4.604, 2.294]
  radius: 0.25
  velocity: [0.0, -0.633]
