# SPSO-IPF without passive safety: no braking check after the optimiser and none of its
# crowd terms (people, evasion), as before they came; the ablation of issue 15's work.
/**/spsoipf_planner:
  ros__parameters:
    braking_check: false
    cost_terms: [attraction, repulsion, kinematic, speed, smoothness, heading, barrier]
