# generated: spsoipf-make-suite --family crossing_crowd --seed 0
name: crossing_crowd_07
description: 6 walkers crossing the line to the goal
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: walker0
  center: [6.962, -1.175]
  radius: 0.25
  velocity: [0.0, 0.361]
- id: walker1
  center: [2.264, 2.778]
  radius: 0.25
  velocity: [0.0, -0.308]
- id: walker2
  center: [4.773, 4.098]
  radius: 0.25
  velocity: [0.0, -0.547]
- id: walker3
  center: [7.783, 2.315]
  radius: 0.25
  velocity: [0.0, -0.513]
- id: walker4
  center: [5.748, -1.755]
  radius: 0.25
  velocity: [0.0, 0.344]
- id: walker5
  center: [5.683, -4.391]
  radius: 0.25
  velocity: [0.0, 0.377]
