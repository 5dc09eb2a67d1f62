# generated: spsoipf-make-suite --family static_clutter --seed 0
name: static_clutter_06
description: 13 static discs between start and goal
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: rock0
  center: [7.248, 1.338]
  radius: 0.469
- id: rock1
  center: [8.373, 0.353]
  radius: 0.375
- id: rock2
  center: [7.407, -2.031]
  radius: 0.212
- id: rock3
  center: [4.469, -0.543]
  radius: 0.413
- id: rock4
  center: [8.358, -2.131]
  radius: 0.371
- id: rock5
  center: [8.318, -0.119]
  radius: 0.448
- id: rock6
  center: [5.026, -0.357]
  radius: 0.36
- id: rock7
  center: [6.774, -0.381]
  radius: 0.444
- id: rock8
  center: [7.897, 0.432]
  radius: 0.499
- id: rock9
  center: [4.833, -1.887]
  radius: 0.305
- id: rock10
  center: [7.547, 2.169]
  radius: 0.251
- id: rock11
  center: [6.411, 0.92]
  radius: 0.318
- id: rock12
  center: [3.557, 1.619]
  radius: 0.426
