# The classic (Khatib) artificial potential field: gradient steering, fixed influence
# distance, no goal factor in the repulsion (so it shows the GNRON failure).
/**/spsoipf_planner:
  ros__parameters:
    braking_check: false
    guidance: false
    optimizer: gradient
    repulsion_goal_power: 0.0
    fixed_influence_distance: 1.0
