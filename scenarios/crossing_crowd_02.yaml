# generated: spsoipf-make-suite --family crossing_crowd --seed 0
name: crossing_crowd_02
description: 6 walkers crossing the line to the goal
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: walker0
  center: [3.233, 5.113]
  radius: 0.25
  velocity: [0.0, -0.522]
- id: walker1
  center: [2.633, -3.514]
  radius: 0.25
  velocity: [0.0, 0.472]
- id: walker2
  center: [4.423, 2.322]
  radius: 0.25
  velocity: [0.0, -0.327]
- id: walker3
  center: [7.194, -3.855]
  radius: 0.25
  velocity: [0.0, 0.478]
- id: walker4
  center: [6.706, -1.729]
  radius: 0.25
  velocity: [0.0, 0.598]
- id: walker5
  center: [6.863, 2.109]
  radius: 0.25
  velocity: [0.0, -0.607]
