# A TurtleBot3 Burger with its LDS-01 laser and wheel odometry, no map, no tracker:
#   ros2 run spsoipf_ros planner --ros-args --params-file \
#     $(ros2 pkg prefix spsoipf_ros)/share/spsoipf_ros/config/examples/turtlebot3_burger.yaml
# Limits from the TurtleBot3 e-Manual (Burger: 0.22 m/s, 2.84 rad/s); base_scan sits
# 32 mm behind base_link in its URDF; LDS-01: 360 beams, 0.12-3.5 m, 5 Hz. The rest is
# config/planner.yaml's.
/**/spsoipf_planner:
  ros__parameters:
    robot_radius: 0.105
    max_linear_velocity: 0.22
    max_angular_velocity: 2.84
    max_linear_acceleration: 1.0
    max_angular_acceleration: 3.0
    goal_tolerance: 0.1
    safety_margin: 0.03
    laser_x: -0.032
    laser_y: 0.0
    laser_yaw: 0.0
    scan_range_noise: 0.015
    scan_max_age: 0.4
    max_circle_diameter: 0.8
    local_map_size: 8.0
    stamped: false
