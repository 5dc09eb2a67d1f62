# generated: spsoipf-make-suite --family static_clutter --seed 0
name: static_clutter_02
description: 12 static discs between start and goal
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: rock0
  center: [8.2, 2.155]
  radius: 0.22
- id: rock1
  center: [2.541, -2.297]
  radius: 0.303
- id: rock2
  center: [8.308, 1.16]
  radius: 0.329
- id: rock3
  center: [7.73, 0.572]
  radius: 0.49
- id: rock4
  center: [7.257, -2.358]
  radius: 0.369
- id: rock5
  center: [4.86, 1.096]
  radius: 0.278
- id: rock6
  center: [3.127, -2.42]
  radius: 0.273
- id: rock7
  center: [7.113, 1.29]
  radius: 0.466
- id: rock8
  center: [7.965, 0.064]
  radius: 0.268
- id: rock9
  center: [3.363, 2.146]
  radius: 0.237
- id: rock10
  center: [5.273, -2.17]
  radius: 0.286
- id: rock11
  center: [4.599, 1.707]
  radius: 0.376
