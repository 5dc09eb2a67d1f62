# generated: spsoipf-make-suite --family crossing_crowd --seed 0
name: crossing_crowd_09
description: 8 walkers crossing the line to the goal
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: walker0
  center: [2.277, 1.899]
  radius: 0.25
  velocity: [0.0, -0.447]
- id: walker1
  center: [6.823, -6.763]
  radius: 0.25
  velocity: [0.0, 0.597]
- id: walker2
  center: [6.989, -2.109]
  radius: 0.25
  velocity: [0.0, 0.605]
- id: walker3
  center: [5.716, 5.31]
  radius: 0.25
  velocity: [0.0, -0.58]
- id: walker4
  center: [3.709, 3.511]
  radius: 0.25
  velocity: [0.0, -0.341]
- id: walker5
  center: [2.224, -5.504]
  radius: 0.25
  velocity: [0.0, 0.649]
- id: walker6
  center: [4.861, 3.645]
  radius: 0.25
  velocity: [0.0, -0.464]
- id: walker7
  center: [7.864, -2.835]
  radius: 0.25
  velocity: [0.0, 0.61]
