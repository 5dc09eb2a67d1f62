# generated: spsoipf-make-suite --family static_clutter --seed 0
name: static_clutter_00
description: 16 static discs between start and goal
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: rock0
  center: [3.389, 0.207]
  radius: 0.416
- id: rock1
  center: [1.787, -1.001]
  radius: 0.358
- id: rock2
  center: [1.616, -0.387]
  radius: 0.293
- id: rock3
  center: [7.193, -2.358]
  radius: 0.346
- id: rock4
  center: [7.889, -1.879]
  radius: 0.467
- id: rock5
  center: [5.746, 0.853]
  radius: 0.48
- id: rock6
  center: [6.606, 0.736]
  radius: 0.307
- id: rock7
  center: [5.305, 0.577]
  radius: 0.371
- id: rock8
  center: [8.046, -0.582]
  radius: 0.297
- id: rock9
  center: [7.211, 2.486]
  radius: 0.378
- id: rock10
  center: [1.519, 2.404]
  radius: 0.301
- id: rock11
  center: [7.502, 0.928]
  radius: 0.317
- id: rock12
  center: [1.735, 0.752]
  radius: 0.467
- id: rock13
  center: [6.608, 0.942]
  radius: 0.268
- id: rock14
  center: [2.73, -0.555]
  radius: 0.387
- id: rock15
  center: [7.542, -1.825]
  radius: 0.225
