name: mixed
description: static circles, a crossing walker and a shuttling guard (like the paper's figure 7)
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 2.0]
obstacles:
  - {id: rock1, center: [2.5, 0.5], radius: 0.5}
  - {id: rock2, center: [6.5, 1.0], radius: 0.6}
  - {id: rock3, center: [8.0, 3.2], radius: 0.4}
  - {id: walker, center: [4.5, -3.0], radius: 0.3, velocity: [0.0, 0.5]}
  - id: guard
    radius: 0.3
    waypoints: [[8.5, -1.0], [8.5, 4.0]]
    speed: 0.5
