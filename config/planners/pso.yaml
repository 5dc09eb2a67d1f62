# The paper's "mere PSO": the swarm over goal distance and the collision barrier, no
# potential field, no kinematic, speed, smoothness or heading terms.
/**/spsoipf_planner:
  ros__parameters:
    braking_check: false
    manoeuvres: false
    guidance: false
    cost_terms: [goal_distance, barrier]
