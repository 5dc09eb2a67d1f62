# The dynamic window approach with the global guidance: DWB scoring towards the farthest
# point in sight on a shortest path through the static world, as Nav2 pairs DWB with a
# global planner.
/**/spsoipf_planner:
  ros__parameters:
    braking_check: false
    manoeuvres: false
    optimizer: grid
    grid_v: 11
    grid_w: 21
    cost_terms: [heading, goal_distance, proximity, speed, barrier]
    heading_weight: 1.0
    goal_distance_weight: 0.5
    proximity_weight: 1.0
    proximity_distance: 0.5
    speed_weight: 0.5
