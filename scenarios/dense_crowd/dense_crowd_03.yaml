# generated: spsoipf-make-suite --family dense_crowd --seed 0
name: dense_crowd_03
description: 14 walkers crossing and pacing across the line to the goal, up to 1 m/s
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: pacer0
  radius: 0.25
  waypoints:
  - [3.12, 3.0]
  - [2.64, 0.0]
  - [2.159, -3.0]
  speed: 0.402
- id: pacer1
  radius: 0.25
  waypoints:
  - [2.547, 3.0]
  - [2.547, -3.0]
  speed: 0.641
- id: pacer2
  radius: 0.25
  waypoints:
  - [3.035, -3.0]
  - [3.035, 3.0]
  speed: 0.479
- id: pacer3
  radius: 0.25
  waypoints:
  - [2.996, 3.0]
  - [2.41, 0.0]
  - [1.823, -3.0]
  speed: 0.375
- id: walker4
  center: [7.232, 5.783]
  radius: 0.25
  velocity: [0.0, -0.577]
- id: walker5
  center: [4.483, 2.415]
  radius: 0.25
  velocity: [0.186, -0.366]
- id: walker6
  center: [3.849, 3.96]
  radius: 0.25
  velocity: [0.0, -0.991]
- id: walker7
  center: [3.227, -0.935]
  radius: 0.25
  velocity: [0.0, 0.848]
- id: walker8
  center: [6.28, 3.63]
  radius: 0.25
  velocity: [0.0, -0.392]
- id: walker9
  center: [3.948, -6.127]
  radius: 0.25
  velocity: [0.0, 0.937]
- id: walker10
  center: [5.661, -7.774]
  radius: 0.25
  velocity: [0.0, 0.888]
- id: walker11
  center: [2.044, -7.296]
  radius: 0.25
  velocity: [0.0, 0.533]
- id: walker12
  center: [5.64, -7.723]
  radius: 0.25
  velocity: [0.0, 0.61]
- id: walker13
  center: [2.846, 5.944]
  radius: 0.25
  velocity: [0.287, -0.724]
