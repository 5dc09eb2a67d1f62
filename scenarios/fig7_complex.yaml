name: fig7_complex
description: complex static plus dynamic environment in the manner of the paper's figure 7
robot: {start: [0.0, 0.0, 0.0], radius: 0.2}
goal: [11.0, 0.5]
time_limit: 60.0
obstacles:
  - {id: s1, center: [2.0, 0.6], radius: 0.5}
  - {id: s2, center: [3.5, -1.2], radius: 0.6}
  - {id: s3, center: [5.5, 1.0], radius: 0.7}
  - {id: s4, center: [7.5, -0.8], radius: 0.5}
  - {id: s5, center: [9.2, 1.4], radius: 0.4}
  - {id: m1, center: [4.5, 4.0], radius: 0.3, velocity: [0.0, -0.5]}
  - {id: m2, center: [8.5, -4.0], radius: 0.3, velocity: [0.0, 0.4]}
  - {id: m3, radius: 0.35, waypoints: [[6.5, -2.5], [6.5, 2.8]], speed: 0.4}
  - {id: m4, center: [14.0, 0.3], radius: 0.3, velocity: [-0.5, 0.0]}
