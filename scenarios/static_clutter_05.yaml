# generated: spsoipf-make-suite --family static_clutter --seed 0
name: static_clutter_05
description: 15 static discs between start and goal
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: rock0
  center: [6.216, -0.094]
  radius: 0.413
- id: rock1
  center: [3.726, 1.568]
  radius: 0.437
- id: rock2
  center: [6.476, 0.514]
  radius: 0.44
- id: rock3
  center: [4.722, 0.776]
  radius: 0.297
- id: rock4
  center: [5.052, 2.068]
  radius: 0.439
- id: rock5
  center: [7.028, -2.174]
  radius: 0.268
- id: rock6
  center: [2.149, 1.675]
  radius: 0.309
- id: rock7
  center: [5.551, -0.591]
  radius: 0.325
- id: rock8
  center: [2.881, -0.872]
  radius: 0.362
- id: rock9
  center: [7.157, 2.47]
  radius: 0.234
- id: rock10
  center: [4.922, 1.406]
  radius: 0.322
- id: rock11
  center: [8.421, -0.072]
  radius: 0.2
- id: rock12
  center: [2.781, -0.387]
  radius: 0.423
- id: rock13
  center: [8.241, 1.888]
  radius: 0.456
- id: rock14
  center: [7.106, -2.066]
  radius: 0.242
