name: headon_walker
description: a walker comes head-on along the path at 0.5 m/s
robot:
  start: [0.0, 0.0, 0.0]
  radius: 0.2
goal: [10.0, 0.0]
obstacles:
  - {id: walker, center: [10.0, 0.05], radius: 0.3, velocity: [-0.5, 0.0]}
