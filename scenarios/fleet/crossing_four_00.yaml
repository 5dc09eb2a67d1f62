# generated: spsoipf-make-suite --family crossing_four --seed 0
name: crossing_four_00
description: four robots crossing through the centre from four sides
robots:
- name: r0
  start: [-4.382, 0.0, 0.0]
  goal: [4.382, 0.0]
  radius: 0.2
- name: r1
  start: [4.548, 0.0, 3.142]
  goal: [-4.548, 0.0]
  radius: 0.2
- name: r2
  start: [0.0, -4.411, 1.571]
  goal: [0.0, 4.411]
  radius: 0.2
- name: r3
  start: [0.0, 4.369, -1.571]
  goal: [0.0, -4.369]
  radius: 0.2
goal_tolerance: 0.2
time_limit: 60.0
obstacles: []
