name: fig2_static_a
description: static sample in the manner of the paper's figure 2 (about 10 m diagonal, mixed disc sizes)
robot: {start: [0.0, 0.0, 0.0], radius: 0.2}
goal: [7.5, 7.0]
time_limit: 60.0
obstacles:
  - {id: a, center: [1.8, 1.2], radius: 0.6}
  - {id: b, center: [3.6, 3.4], radius: 0.9}
  - {id: c, center: [2.2, 4.6], radius: 0.5}
  - {id: d, center: [5.4, 2.2], radius: 0.7}
  - {id: e, center: [5.6, 5.4], radius: 0.5}
  - {id: f, center: [6.6, 6.8], radius: 0.3}
