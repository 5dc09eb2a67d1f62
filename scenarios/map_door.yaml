name: map_door
description: a wall from the static map (occupancy cells) across the way, with a 0.9 m door off the straight line
robot: {start: [0.0, 0.0, 0.0], radius: 0.2}
goal: [8.0, 0.0]
time_limit: 60.0
obstacles:
  - {id: walker, center: [6.0, 3.5], radius: 0.25, velocity: [0.0, -0.4]}
map:
  resolution: 0.15
  origin: [3.9, -3.15]
  rows:
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - ".."
    - ".."
    - ".."
    - ".."
    - ".."
    - ".."
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
    - "##"
