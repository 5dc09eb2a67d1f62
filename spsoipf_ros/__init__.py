"""SPSO-IPF local navigator for ROS 2: a pure numpy core (``spsoipf_ros.core``) and thin nodes."""
