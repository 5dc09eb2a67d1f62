name: narrow_gap
description: two large discs leave a 0.6 m gap (robot diameter 0.4 m) straight on the way
robot: {start: [0.0, 0.0, 0.0], radius: 0.2}
goal: [8.0, 0.0]
time_limit: 60.0
obstacles:
  - {id: upper, center: [4.0, 1.8], radius: 1.5}
  - {id: lower, center: [4.0, -1.8], radius: 1.5}
  - {id: wall_up, center: [4.0, 4.5], radius: 1.5}
  - {id: wall_down, center: [4.0, -4.5], radius: 1.5}
