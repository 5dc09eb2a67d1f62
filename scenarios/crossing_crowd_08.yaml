# generated: spsoipf-make-suite --family crossing_crowd --seed 0
name: crossing_crowd_08
description: 8 walkers crossing the line to the goal
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: walker0
  center: [4.4, -6.95]
  radius: 0.25
  velocity: [0.0, 0.642]
- id: walker1
  center: [4.239, 3.603]
  radius: 0.25
  velocity: [0.0, -0.369]
- id: walker2
  center: [6.14, 3.318]
  radius: 0.25
  velocity: [0.0, -0.665]
- id: walker3
  center: [4.823, -4.22]
  radius: 0.25
  velocity: [0.0, 0.381]
- id: walker4
  center: [3.864, 2.765]
  radius: 0.25
  velocity: [0.0, -0.535]
- id: walker5
  center: [5.751, -1.719]
  radius: 0.25
  velocity: [0.0, 0.596]
- id: walker6
  center: [5.319, -3.343]
  radius: 0.25
  velocity: [0.0, 0.643]
- id: walker7
  center: [4.241, -3.778]
  radius: 0.25
  velocity: [0.0, 0.643]
