# The non-smooth PSO-PF of the paper's ref. [15]: swarm over the potential field with a fixed
# influence distance, without the smoothness and kinematic terms.
/**/spsoipf_planner:
  ros__parameters:
    braking_check: false
    manoeuvres: false
    guidance: false
    cost_terms: [attraction, repulsion, speed, heading, barrier]
    fixed_influence_distance: 1.0
