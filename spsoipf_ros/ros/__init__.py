"""ROS 2 plumbing only: the planner and fake-world nodes, send_goal, every message
conversion (convert, the CDR readers and writers), every parameter declaration (parameters),
QoS and goal delivery. Imports core."""
