# SPSO-IPF sharing intents without a priority between robots: each predicts every peer
# along its intent (the fleet benchmark's measure of the priority rule).
/**/spsoipf_planner:
  ros__parameters:
    fleet_priority: none
