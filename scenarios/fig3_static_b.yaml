name: fig3_static_b
description: static sample in the manner of the paper's figure 3 (about 7.6 m, a row of discs across the way)
robot: {start: [0.0, 1.0, 0.0], radius: 0.2}
goal: [7.0, -1.5]
time_limit: 60.0
obstacles:
  - {id: a, center: [2.5, 1.0], radius: 0.5}
  - {id: b, center: [2.8, -0.6], radius: 0.5}
  - {id: c, center: [4.4, 0.2], radius: 0.6}
  - {id: d, center: [4.8, -1.9], radius: 0.5}
  - {id: e, center: [6.0, 0.6], radius: 0.4}
