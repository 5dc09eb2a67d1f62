# generated: spsoipf-make-suite --family dense_crowd --seed 0
name: dense_crowd_06
description: 21 walkers crossing and pacing across the line to the goal, up to 1 m/s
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
  - [3.367, -3.0]
  - [3.367, 3.0]
  speed: 0.934
- id: pacer1
  radius: 0.25
  waypoints:
  - [4.098, -3.0]
  - [5.06, 0.0]
  - [6.022, 3.0]
  speed: 0.657
- id: pacer2
  radius: 0.25
  waypoints:
  - [3.269, -3.0]
  - [2.175, 0.0]
  - [1.082, 3.0]
  speed: 0.484
- id: pacer3
  radius: 0.25
  waypoints:
  - [5.36, -3.0]
  - [5.36, 3.0]
  speed: 0.657
- id: pacer4
  radius: 0.25
  waypoints:
  - [2.933, -3.0]
  - [2.933, 3.0]
  speed: 0.443
- id: pacer5
  radius: 0.25
  waypoints:
  - [4.239, 3.0]
  - [3.742, 0.0]
  - [3.246, -3.0]
  speed: 0.596
- id: pacer6
  radius: 0.25
  waypoints:
  - [5.135, 3.0]
  - [5.135, -3.0]
  speed: 0.416
- id: walker7
  center: [5.345, -9.639]
  radius: 0.25
  velocity: [0.057, 0.93]
- id: walker8
  center: [7.381, -5.797]
  radius: 0.25
  velocity: [0.0, 0.879]
- id: walker9
  center: [7.425, -3.867]
  radius: 0.25
  velocity: [0.0, 0.992]
- id: walker10
  center: [3.987, 1.093]
  radius: 0.25
  velocity: [0.0, -0.682]
- id: walker11
  center: [2.933, -4.935]
  radius: 0.25
  velocity: [0.0, 0.925]
- id: walker12
  center: [7.498, -5.799]
  radius: 0.25
  velocity: [0.0, 0.427]
- id: walker13
  center: [8.049, 4.263]
  radius: 0.25
  velocity: [-0.122, -0.66]
- id: walker14
  center: [7.609, -4.814]
  radius: 0.25
  velocity: [0.0, 0.451]
- id: walker15
  center: [4.478, -11.613]
  radius: 0.25
  velocity: [0.0, 0.965]
- id: walker16
  center: [6.568, 8.431]
  radius: 0.25
  velocity: [0.0, -0.858]
- id: walker17
  center: [5.787, -3.792]
  radius: 0.25
  velocity: [-0.312, 0.763]
- id: walker18
  center: [-0.377, -5.73]
  radius: 0.25
  velocity: [0.456, 0.715]
- id: walker19
  center: [7.001, 11.877]
  radius: 0.25
  velocity: [-0.092, -0.849]
- id: walker20
  center: [7.243, -2.654]
  radius: 0.25
  velocity: [-0.084, 0.754]
