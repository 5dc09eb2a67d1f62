name: static_circles
description: 10 m through a field of static circles (like the paper's figure 2)
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
obstacles:
  - {id: a, center: [2.5, 0.3], radius: 0.5}
  - {id: b, center: [4.5, -0.7], radius: 0.6}
  - {id: c, center: [5.5, 1.0], radius: 0.5}
  - {id: d, center: [7.5, 0.1], radius: 0.7}
  - {id: e, center: [8.5, -1.5], radius: 0.4}
