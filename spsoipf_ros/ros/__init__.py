"""ROS 2 plumbing around the core: message conversion, parameters and the nodes."""
