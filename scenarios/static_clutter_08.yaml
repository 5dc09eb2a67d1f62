# generated: spsoipf-make-suite --family static_clutter --seed 0
name: static_clutter_08
description: 13 static discs between start and goal
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: rock0
  center: [3.173, -1.338]
  radius: 0.447
- id: rock1
  center: [7.253, 1.244]
  radius: 0.317
- id: rock2
  center: [5.595, 0.719]
  radius: 0.34
- id: rock3
  center: [4.836, 1.129]
  radius: 0.447
- id: rock4
  center: [3.293, -2.086]
  radius: 0.404
- id: rock5
  center: [2.009, -0.736]
  radius: 0.451
- id: rock6
  center: [1.625, 0.099]
  radius: 0.427
- id: rock7
  center: [5.56, -0.366]
  radius: 0.407
- id: rock8
  center: [2.838, -2.297]
  radius: 0.474
- id: rock9
  center: [8.329, -1.53]
  radius: 0.447
- id: rock10
  center: [2.252, 2.225]
  radius: 0.254
- id: rock11
  center: [4.665, -1.687]
  radius: 0.424
- id: rock12
  center: [4.263, 1.76]
  radius: 0.226
