# generated: spsoipf-make-suite --family dense_crowd --seed 0
name: dense_crowd_00
description: 19 walkers crossing and pacing across the line to the goal, up to 1 m/s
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
  - [7.765, -3.0]
  - [7.162, 0.0]
  - [6.56, 3.0]
  speed: 0.525
- id: pacer1
  radius: 0.25
  waypoints:
  - [7.137, 3.0]
  - [6.131, 0.0]
  - [5.125, -3.0]
  speed: 0.524
- id: pacer2
  radius: 0.25
  waypoints:
  - [7.45, -3.0]
  - [7.45, 3.0]
  speed: 0.679
- id: pacer3
  radius: 0.25
  waypoints:
  - [3.872, 3.0]
  - [3.302, 0.0]
  - [2.731, -3.0]
  speed: 0.926
- id: pacer4
  radius: 0.25
  waypoints:
  - [3.477, 3.0]
  - [3.941, 0.0]
  - [4.405, -3.0]
  speed: 0.586
- id: pacer5
  radius: 0.25
  waypoints:
  - [7.234, 3.0]
  - [6.082, 0.0]
  - [4.929, -3.0]
  speed: 0.987
- id: walker6
  center: [2.835, 4.121]
  radius: 0.25
  velocity: [0.0, -0.632]
- id: walker7
  center: [6.596, -0.895]
  radius: 0.25
  velocity: [0.0, 0.458]
- id: walker8
  center: [4.985, 2.185]
  radius: 0.25
  velocity: [0.257, -0.501]
- id: walker9
  center: [4.15, -1.479]
  radius: 0.25
  velocity: [0.111, 0.595]
- id: walker10
  center: [5.48, -8.722]
  radius: 0.25
  velocity: [0.0, 0.706]
- id: walker11
  center: [2.726, 0.617]
  radius: 0.25
  velocity: [-0.017, -0.565]
- id: walker12
  center: [2.994, 7.291]
  radius: 0.25
  velocity: [0.0, -0.937]
- id: walker13
  center: [6.733, 2.666]
  radius: 0.25
  velocity: [0.0, -0.796]
- id: walker14
  center: [7.453, 7.223]
  radius: 0.25
  velocity: [0.0, -0.781]
- id: walker15
  center: [6.592, -3.888]
  radius: 0.25
  velocity: [0.0, 0.426]
- id: walker16
  center: [2.03, -3.721]
  radius: 0.25
  velocity: [0.0, 0.697]
- id: walker17
  center: [5.038, -2.653]
  radius: 0.25
  velocity: [0.0, 0.649]
- id: walker18
  center: [7.959, 7.863]
  radius: 0.25
  velocity: [0.0, -0.671]
