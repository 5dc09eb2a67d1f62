# generated: spsoipf-make-suite --family dense_crowd --seed 0
name: dense_crowd_05
description: 16 walkers crossing and pacing across the line to the goal, up to 1 m/s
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
  - [6.766, -3.0]
  - [6.766, 3.0]
  speed: 0.964
- id: pacer1
  radius: 0.25
  waypoints:
  - [2.923, 3.0]
  - [2.923, -3.0]
  speed: 0.699
- id: pacer2
  radius: 0.25
  waypoints:
  - [3.751, 3.0]
  - [4.237, 0.0]
  - [4.723, -3.0]
  speed: 0.921
- id: pacer3
  radius: 0.25
  waypoints:
  - [4.564, -3.0]
  - [4.564, 3.0]
  speed: 0.489
- id: pacer4
  radius: 0.25
  waypoints:
  - [1.081, -3.0]
  - [2.113, 0.0]
  - [3.145, 3.0]
  speed: 0.416
- id: walker5
  center: [7.209, 2.818]
  radius: 0.25
  velocity: [0.1, -0.738]
- id: walker6
  center: [6.237, 5.987]
  radius: 0.25
  velocity: [0.0, -0.664]
- id: walker7
  center: [8.715, -7.523]
  radius: 0.25
  velocity: [-0.269, 0.576]
- id: walker8
  center: [5.009, 9.754]
  radius: 0.25
  velocity: [0.0, -0.906]
- id: walker9
  center: [7.529, -2.71]
  radius: 0.25
  velocity: [0.0, 0.805]
- id: walker10
  center: [7.187, -5.849]
  radius: 0.25
  velocity: [-0.278, 0.455]
- id: walker11
  center: [5.989, 3.956]
  radius: 0.25
  velocity: [0.0, -0.423]
- id: walker12
  center: [6.546, 1.906]
  radius: 0.25
  velocity: [0.0, -0.819]
- id: walker13
  center: [3.482, 3.161]
  radius: 0.25
  velocity: [0.0, -0.434]
- id: walker14
  center: [3.008, 10.134]
  radius: 0.25
  velocity: [0.0, -0.729]
- id: walker15
  center: [3.588, 1.914]
  radius: 0.25
  velocity: [0.0, -0.906]
