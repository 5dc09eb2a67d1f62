# generated: spsoipf-make-suite --family dense_crowd --seed 0
name: dense_crowd_09
description: 16 walkers crossing and pacing across the line to the goal, up to 1 m/s
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
goal_tolerance: 0.2
time_limit: 60.0
obstacles:
- id: pacer0
  radius: 0.25
  waypoints:
  - [3.305, 3.0]
  - [3.305, -3.0]
  speed: 0.743
- id: pacer1
  radius: 0.25
  waypoints:
  - [5.251, 3.0]
  - [6.335, 0.0]
  - [7.419, -3.0]
  speed: 0.556
- id: pacer2
  radius: 0.25
  waypoints:
  - [2.487, -3.0]
  - [3.941, 0.0]
  - [5.395, 3.0]
  speed: 0.882
- id: pacer3
  radius: 0.25
  waypoints:
  - [6.119, 3.0]
  - [4.832, 0.0]
  - [3.544, -3.0]
  speed: 0.858
- id: pacer4
  radius: 0.25
  waypoints:
  - [2.105, 3.0]
  - [2.105, -3.0]
  speed: 0.463
- id: walker5
  center: [7.914, -9.913]
  radius: 0.25
  velocity: [0.0, 0.933]
- id: walker6
  center: [6.108, 7.67]
  radius: 0.25
  velocity: [0.0, -0.776]
- id: walker7
  center: [5.684, -6.957]
  radius: 0.25
  velocity: [-0.184, 0.829]
- id: walker8
  center: [5.907, 0.553]
  radius: 0.25
  velocity: [0.0, -0.363]
- id: walker9
  center: [4.296, -4.761]
  radius: 0.25
  velocity: [0.0, 0.416]
- id: walker10
  center: [5.686, -8.445]
  radius: 0.25
  velocity: [0.197, 0.761]
- id: walker11
  center: [6.203, 3.139]
  radius: 0.25
  velocity: [0.0, -0.43]
- id: walker12
  center: [4.088, 0.644]
  radius: 0.25
  velocity: [0.0, -0.396]
- id: walker13
  center: [6.174, 4.585]
  radius: 0.25
  velocity: [0.0, -0.877]
- id: walker14
  center: [4.37, 3.747]
  radius: 0.25
  velocity: [0.125, -0.314]
- id: walker15
  center: [3.395, -4.058]
  radius: 0.25
  velocity: [0.03, 0.511]
