# generated: spsoipf-make-suite --family door_alone --seed 0
name: door_alone_01
description: a 0.8 m door two robots going opposite ways must take in turns (r0 alone)
robots:
- name: r0
  start: [-3.0, -0.04, 0.018]
  goal: [3.0, 0.07]
  radius: 0.2
goal_tolerance: 0.2
time_limit: 60.0
obstacles: []
map:
  resolution: 0.1
  origin: [-0.15, -3.0]
  rows: ['###', '###', '###', '###', '###', '###', '###', '###', '###', '###', '###',
    '###', '###', '###', '###', '###', '###', '###', '###', '###', '###', '###', '###',
    '###', '###', '###', '###', '###', '###', '###', '###', '###', '###', '###', '...',
    '...', '...', '...', '...', '...', '...', '...', '###', '###', '###', '###', '###',
    '###', '###', '###', '###', '###', '###', '###', '###', '###', '###', '###', '###',
    '###']
