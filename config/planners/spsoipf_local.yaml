# SPSO-IPF as the paper has it: purely reactive, attraction straight at the goal, no global
# guidance (the full method otherwise).
/**/spsoipf_planner:
  ros__parameters:
    guidance: false
