# SPSO-IPF, the full method: the defaults of config/planner.yaml, nothing overridden.
# Use: ros2 run spsoipf_ros planner --ros-args --params-file <this file>
/**/spsoipf_planner:
  ros__parameters: {}
