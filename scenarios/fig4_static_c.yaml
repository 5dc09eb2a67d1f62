name: fig4_static_c
description: static sample in the manner of the paper's figure 4 (about 11.5 m through a denser field)
robot: {start: [0.0, 0.0, 0.0], radius: 0.2}
goal: [10.5, 4.0]
time_limit: 60.0
obstacles:
  - {id: a, center: [1.5, 0.8], radius: 0.4}
  - {id: b, center: [2.6, -0.4], radius: 0.5}
  - {id: c, center: [3.2, 1.8], radius: 0.6}
  - {id: d, center: [4.6, 0.4], radius: 0.5}
  - {id: e, center: [5.2, 3.0], radius: 0.7}
  - {id: f, center: [6.4, 1.2], radius: 0.4}
  - {id: g, center: [7.4, 2.6], radius: 0.5}
  - {id: h, center: [8.2, 4.6], radius: 0.5}
  - {id: i, center: [9.0, 2.8], radius: 0.4}
