name: fig5_dynamic
description: dynamic environment in the manner of the paper's figure 5 (moving discs only, shuttles and crossers)
robot: {start: [0.0, 0.0, 0.0], radius: 0.2}
goal: [10.0, 2.0]
time_limit: 60.0
obstacles:
  - {id: shuttle1, radius: 0.4, waypoints: [[3.0, -2.5], [3.0, 2.5]], speed: 0.5}
  - {id: shuttle2, radius: 0.35, waypoints: [[6.5, 3.5], [6.5, -1.5]], speed: 0.6}
  - {id: crosser, center: [5.0, -4.0], radius: 0.3, velocity: [0.0, 0.45]}
  - {id: oncoming, center: [12.0, 1.6], radius: 0.3, velocity: [-0.4, 0.0]}
