# generated: spsoipf-make-suite --family dense_crowd --seed 0
name: dense_crowd_08
description: 20 walkers crossing and pacing across the line to the goal, up to 1 m/s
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
  - [7.996, -3.0]
  - [6.934, 0.0]
  - [5.871, 3.0]
  speed: 0.614
- id: pacer1
  radius: 0.25
  waypoints:
  - [7.18, 3.0]
  - [7.083, 0.0]
  - [6.986, -3.0]
  speed: 0.779
- id: pacer2
  radius: 0.25
  waypoints:
  - [6.954, -3.0]
  - [6.954, 3.0]
  speed: 0.932
- id: pacer3
  radius: 0.25
  waypoints:
  - [5.665, 3.0]
  - [5.665, -3.0]
  speed: 0.887
- id: pacer4
  radius: 0.25
  waypoints:
  - [2.568, 3.0]
  - [2.568, -3.0]
  speed: 0.334
- id: pacer5
  radius: 0.25
  waypoints:
  - [3.077, -3.0]
  - [4.337, 0.0]
  - [5.597, 3.0]
  speed: 0.965
- id: walker6
  center: [6.953, -6.99]
  radius: 0.25
  velocity: [0.0, 0.964]
- id: walker7
  center: [6.324, 3.276]
  radius: 0.25
  velocity: [0.0, -0.397]
- id: walker8
  center: [2.601, 7.941]
  radius: 0.25
  velocity: [0.0, -0.568]
- id: walker9
  center: [4.568, 5.985]
  radius: 0.25
  velocity: [0.0, -0.757]
- id: walker10
  center: [10.861, 6.359]
  radius: 0.25
  velocity: [-0.345, -0.647]
- id: walker11
  center: [2.505, -9.656]
  radius: 0.25
  velocity: [0.0, 0.929]
- id: walker12
  center: [7.504, 1.902]
  radius: 0.25
  velocity: [0.0, -0.506]
- id: walker13
  center: [2.19, -1.015]
  radius: 0.25
  velocity: [0.0, 0.728]
- id: walker14
  center: [7.851, 5.511]
  radius: 0.25
  velocity: [0.0, -0.479]
- id: walker15
  center: [6.203, 8.121]
  radius: 0.25
  velocity: [0.0, -0.596]
- id: walker16
  center: [4.56, 1.163]
  radius: 0.25
  velocity: [0.0, -0.656]
- id: walker17
  center: [4.115, 5.263]
  radius: 0.25
  velocity: [0.0, -0.486]
- id: walker18
  center: [7.649, 1.906]
  radius: 0.25
  velocity: [0.0, -0.629]
- id: walker19
  center: [3.933, -6.064]
  radius: 0.25
  velocity: [-0.028, 0.612]
