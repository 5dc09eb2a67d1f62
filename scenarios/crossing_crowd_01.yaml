# generated: spsoipf-make-suite --family crossing_crowd --seed 0
name: crossing_crowd_01
description: 7 walkers crossing the line to the goal
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: walker0
  center: [3.389, -1.995]
  radius: 0.25
  velocity: [0.0, 0.438]
- id: walker1
  center: [5.66, -4.141]
  radius: 0.25
  velocity: [0.0, 0.493]
- id: walker2
  center: [7.476, 1.745]
  radius: 0.25
  velocity: [0.0, -0.303]
- id: walker3
  center: [4.292, 2.133]
  radius: 0.25
  velocity: [0.0, -0.333]
- id: walker4
  center: [4.131, 0.819]
  radius: 0.25
  velocity: [0.0, -0.382]
- id: walker5
  center: [3.719, 4.35]
  radius: 0.25
  velocity: [0.0, -0.372]
- id: walker6
  center: [5.526, 3.754]
  radius: 0.25
  velocity: [0.0, -0.595]
