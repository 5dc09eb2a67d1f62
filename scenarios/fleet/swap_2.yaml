name: swap_2
description: two robots swapping head-on along one line, a perfectly symmetric encounter
robots:
  - {name: r0, start: [-3.0, 0.0, 0.0], goal: [3.0, 0.0], radius: 0.2}
  - {name: r1, start: [3.0, 0.0, 3.14159265], goal: [-3.0, 0.0], radius: 0.2}
time_limit: 40.0
