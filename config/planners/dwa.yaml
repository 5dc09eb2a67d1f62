# The dynamic window approach (Fox et al. 1997), as ROS's DWB local planner does it: a
# sampled grid of target commands reached at the acceleration limits, scored by heading,
# goal distance, obstacle proximity and speed, inadmissible (colliding) commands barred.
/**/spsoipf_planner:
  ros__parameters:
    braking_check: false
    manoeuvres: false
    optimizer: grid
    guidance: false
    grid_v: 11
    grid_w: 21
    cost_terms: [heading, goal_distance, proximity, speed, barrier]
    heading_weight: 1.0
    goal_distance_weight: 0.5
    proximity_weight: 1.0
    proximity_distance: 0.5
    speed_weight: 0.5
