# SPSO-IPF sharing intents without the roundabout: a robot follows its guidance however
# many peers cross its course (the fleet benchmark's measure of the roundabout).
/**/spsoipf_planner:
  ros__parameters:
    fleet_roundabout: 0.0
