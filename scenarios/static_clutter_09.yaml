# generated: spsoipf-make-suite --family static_clutter --seed 0
name: static_clutter_09
description: 13 static discs between start and goal
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: rock0
  center: [4.481, 1.083]
  radius: 0.373
- id: rock1
  center: [4.277, 2.403]
  radius: 0.361
- id: rock2
  center: [2.915, 0.373]
  radius: 0.402
- id: rock3
  center: [8.065, 2.417]
  radius: 0.428
- id: rock4
  center: [2.163, 1.685]
  radius: 0.233
- id: rock5
  center: [1.534, 1.391]
  radius: 0.387
- id: rock6
  center: [3.76, 1.942]
  radius: 0.324
- id: rock7
  center: [8.435, 0.657]
  radius: 0.384
- id: rock8
  center: [3.353, -0.718]
  radius: 0.408
- id: rock9
  center: [7.315, 0.141]
  radius: 0.376
- id: rock10
  center: [2.712, -1.367]
  radius: 0.42
- id: rock11
  center: [5.605, 1.388]
  radius: 0.356
- id: rock12
  center: [8.209, -1.65]
  radius: 0.339
