# generated: spsoipf-make-suite --family static_clutter --seed 0
name: static_clutter_07
description: 15 static discs between start and goal
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: rock0
  center: [4.575, -0.686]
  radius: 0.394
- id: rock1
  center: [5.619, -0.851]
  radius: 0.383
- id: rock2
  center: [2.392, 2.218]
  radius: 0.222
- id: rock3
  center: [6.583, -1.504]
  radius: 0.274
- id: rock4
  center: [3.461, 0.061]
  radius: 0.372
- id: rock5
  center: [2.834, -2.38]
  radius: 0.318
- id: rock6
  center: [7.541, -1.683]
  radius: 0.498
- id: rock7
  center: [5.451, 1.917]
  radius: 0.477
- id: rock8
  center: [4.891, 1.446]
  radius: 0.246
- id: rock9
  center: [7.792, 0.284]
  radius: 0.377
- id: rock10
  center: [2.102, -1.388]
  radius: 0.409
- id: rock11
  center: [6.373, 0.289]
  radius: 0.241
- id: rock12
  center: [3.796, -2.439]
  radius: 0.294
- id: rock13
  center: [2.728, 1.065]
  radius: 0.415
- id: rock14
  center: [6.224, 1.084]
  radius: 0.47
