# The paper's "mere PF": steer down the improved potential (Ge & Cui goal factor,
# predictive d0), no swarm, no search.
/**/spsoipf_planner:
  ros__parameters:
    braking_check: false
    guidance: false
    optimizer: gradient
