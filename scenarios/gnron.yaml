name: gnron
description: goal 0.3 m from the surface of a large obstacle (goal non-reachable with obstacles nearby)
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [6.0, 0.0]
obstacles:
  - {id: big, center: [7.8, 0.0], radius: 1.5}
