name: crossing_walker
description: a walker crosses the straight path from the left at 0.6 m/s
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
obstacles:
  - {id: walker, center: [5.0, 4.0], radius: 0.3, velocity: [0.0, -0.6]}
