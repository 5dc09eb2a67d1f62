# generated: spsoipf-make-suite --family circle_swap --seed 0
name: circle_swap_00
description: 4 robots on a 4 m circle swapping to the antipodes
robots:
- name: r0
  start: [2.968, -2.681, 2.407]
  goal: [-2.968, 2.681]
  radius: 0.2
- name: r1
  start: [2.681, 2.968, -2.305]
  goal: [-2.681, -2.968]
  radius: 0.2
- name: r2
  start: [-2.968, 2.681, -0.735]
  goal: [2.968, -2.681]
  radius: 0.2
- name: r3
  start: [-2.681, -2.968, 0.836]
  goal: [2.681, 2.968]
  radius: 0.2
goal_tolerance: 0.2
time_limit: 60.0
obstacles: []
