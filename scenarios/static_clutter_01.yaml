# generated: spsoipf-make-suite --family static_clutter --seed 0
name: static_clutter_01
description: 15 static discs between start and goal
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: rock0
  center: [7.329, -1.007]
  radius: 0.338
- id: rock1
  center: [7.01, 0.86]
  radius: 0.427
- id: rock2
  center: [3.176, -1.502]
  radius: 0.349
- id: rock3
  center: [7.635, 2.211]
  radius: 0.359
- id: rock4
  center: [1.91, -0.674]
  radius: 0.436
- id: rock5
  center: [3.853, -1.973]
  radius: 0.324
- id: rock6
  center: [2.552, 0.646]
  radius: 0.42
- id: rock7
  center: [4.652, 2.136]
  radius: 0.413
- id: rock8
  center: [7.074, -0.298]
  radius: 0.48
- id: rock9
  center: [3.114, 2.273]
  radius: 0.234
- id: rock10
  center: [1.864, -0.001]
  radius: 0.419
- id: rock11
  center: [4.332, -0.374]
  radius: 0.478
- id: rock12
  center: [2.89, 0.601]
  radius: 0.49
- id: rock13
  center: [2.135, 2.475]
  radius: 0.204
- id: rock14
  center: [5.562, 2.245]
  radius: 0.459
