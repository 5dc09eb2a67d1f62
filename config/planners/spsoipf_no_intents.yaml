# SPSO-IPF without intents: peers predicted at constant velocity from their tracks,
# as any moving obstacle (the fleet benchmark's side-by-side of intent sharing).
/**/spsoipf_planner:
  ros__parameters:
    share_intents: false
