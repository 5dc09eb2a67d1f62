# generated: spsoipf-make-suite --family crossing_crowd --seed 0
name: crossing_crowd_03
description: 5 walkers crossing the line to the goal
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: walker0
  center: [6.611, -5.885]
  radius: 0.25
  velocity: [0.0, 0.527]
- id: walker1
  center: [6.462, -4.91]
  radius: 0.25
  velocity: [0.0, 0.549]
- id: walker2
  center: [2.523, 2.046]
  radius: 0.25
  velocity: [0.0, -0.597]
- id: walker3
  center: [3.964, -5.391]
  radius: 0.25
  velocity: [0.0, 0.563]
- id: walker4
  center: [2.616, -6.697]
  radius: 0.25
  velocity: [0.0, 0.57]
