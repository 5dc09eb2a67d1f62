# generated: spsoipf-make-suite --family crossing_crowd --seed 0
name: crossing_crowd_04
description: 6 walkers crossing the line to the goal
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: walker0
  center: [7.501, 6.212]
  radius: 0.25
  velocity: [0.0, -0.691]
- id: walker1
  center: [5.51, -4.191]
  radius: 0.25
  velocity: [0.0, 0.588]
- id: walker2
  center: [5.703, 1.778]
  radius: 0.25
  velocity: [0.0, -0.487]
- id: walker3
  center: [2.342, 3.374]
  radius: 0.25
  velocity: [0.0, -0.503]
- id: walker4
  center: [6.547, -7.124]
  radius: 0.25
  velocity: [0.0, 0.643]
- id: walker5
  center: [6.593, 4.172]
  radius: 0.25
  velocity: [0.0, -0.668]
