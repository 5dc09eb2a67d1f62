# generated: spsoipf-make-suite --family static_clutter --seed 0
name: static_clutter_03
description: 16 static discs between start and goal
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: rock0
  center: [5.379, 1.614]
  radius: 0.493
- id: rock1
  center: [7.168, -0.423]
  radius: 0.433
- id: rock2
  center: [5.423, 1.649]
  radius: 0.293
- id: rock3
  center: [3.519, -2.45]
  radius: 0.281
- id: rock4
  center: [4.39, -0.675]
  radius: 0.459
- id: rock5
  center: [7.227, -2.107]
  radius: 0.464
- id: rock6
  center: [5.886, 0.763]
  radius: 0.353
- id: rock7
  center: [8.214, -1.131]
  radius: 0.303
- id: rock8
  center: [4.086, 1.013]
  radius: 0.498
- id: rock9
  center: [5.368, 2.219]
  radius: 0.295
- id: rock10
  center: [5.657, -1.866]
  radius: 0.255
- id: rock11
  center: [7.438, 1.824]
  radius: 0.464
- id: rock12
  center: [2.518, -2.203]
  radius: 0.444
- id: rock13
  center: [4.346, -0.596]
  radius: 0.4
- id: rock14
  center: [7.87, -0.351]
  radius: 0.488
- id: rock15
  center: [1.801, -0.056]
  radius: 0.478
