# generated: spsoipf-make-suite --family crossing_crowd --seed 0
name: crossing_crowd_05
description: 7 walkers crossing the line to the goal
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: walker0
  center: [3.3, -1.782]
  radius: 0.25
  velocity: [0.0, 0.45]
- id: walker1
  center: [7.442, -2.132]
  radius: 0.25
  velocity: [0.0, 0.648]
- id: walker2
  center: [7.273, -4.789]
  radius: 0.25
  velocity: [0.0, 0.619]
- id: walker3
  center: [6.172, 0.834]
  radius: 0.25
  velocity: [0.0, -0.328]
- id: walker4
  center: [4.806, 4.043]
  radius: 0.25
  velocity: [0.0, -0.52]
- id: walker5
  center: [7.705, 0.627]
  radius: 0.25
  velocity: [0.0, -0.308]
- id: walker6
  center: [6.732, -5.741]
  radius: 0.25
  velocity: [0.0, 0.51]
