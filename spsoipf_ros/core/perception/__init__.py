"""From a laser scan to what the planner sees: the beams placed at the robot's pose,
segments, fitted circles, Kalman tracks with their velocities, and a rolling occupancy grid.
Imports core.base, core.method and core.guidance (the grid is a map field)."""
