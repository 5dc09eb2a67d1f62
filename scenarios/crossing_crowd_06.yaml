# generated: spsoipf-make-suite --family crossing_crowd --seed 0
name: crossing_crowd_06
description: 5 walkers crossing the line to the goal
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: walker0
  center: [6.629, -1.555]
  radius: 0.25
  velocity: [0.0, 0.449]
- id: walker1
  center: [2.057, -6.228]
  radius: 0.25
  velocity: [0.0, 0.557]
- id: walker2
  center: [4.203, 4.983]
  radius: 0.25
  velocity: [0.0, -0.437]
- id: walker3
  center: [4.223, -1.88]
  radius: 0.25
  velocity: [0.0, 0.514]
- id: walker4
  center: [6.956, -4.299]
  radius: 0.25
  velocity: [0.0, 0.462]
