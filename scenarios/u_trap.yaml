name: u_trap
description: U-shaped trap of discs opening towards the robot, goal behind it (a local minimum for local methods)
robot: {start: [0.0, 0.0, 0.0], radius: 0.2}
goal: [7.0, 0.0]
time_limit: 90.0
obstacles:
  - {id: back0, center: [4.5, -1.5], radius: 0.3}
  - {id: back1, center: [4.5, -1.0], radius: 0.3}
  - {id: back2, center: [4.5, -0.5], radius: 0.3}
  - {id: back3, center: [4.5, 0.0], radius: 0.3}
  - {id: back4, center: [4.5, 0.5], radius: 0.3}
  - {id: back5, center: [4.5, 1.0], radius: 0.3}
  - {id: back6, center: [4.5, 1.5], radius: 0.3}
  - {id: top0, center: [4.0, 1.5], radius: 0.3}
  - {id: top1, center: [3.5, 1.5], radius: 0.3}
  - {id: top2, center: [3.0, 1.5], radius: 0.3}
  - {id: bottom0, center: [4.0, -1.5], radius: 0.3}
  - {id: bottom1, center: [3.5, -1.5], radius: 0.3}
  - {id: bottom2, center: [3.0, -1.5], radius: 0.3}
