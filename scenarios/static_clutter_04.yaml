# generated: spsoipf-make-suite --family static_clutter --seed 0
name: static_clutter_04
description: 16 static discs between start and goal
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: rock0
  center: [7.525, -2.468]
  radius: 0.219
- id: rock1
  center: [3.23, 1.363]
  radius: 0.418
- id: rock2
  center: [2.489, 2.391]
  radius: 0.226
- id: rock3
  center: [6.19, 0.449]
  radius: 0.319
- id: rock4
  center: [6.502, -0.902]
  radius: 0.462
- id: rock5
  center: [2.669, -1.562]
  radius: 0.342
- id: rock6
  center: [4.269, 0.863]
  radius: 0.474
- id: rock7
  center: [7.872, -1.524]
  radius: 0.43
- id: rock8
  center: [5.43, 0.388]
  radius: 0.475
- id: rock9
  center: [5.548, 0.511]
  radius: 0.238
- id: rock10
  center: [2.859, 2.312]
  radius: 0.222
- id: rock11
  center: [5.182, -2.139]
  radius: 0.221
- id: rock12
  center: [5.164, -0.0]
  radius: 0.461
- id: rock13
  center: [2.123, 1.22]
  radius: 0.39
- id: rock14
  center: [8.374, -1.614]
  radius: 0.349
- id: rock15
  center: [5.5, -0.56]
  radius: 0.249
