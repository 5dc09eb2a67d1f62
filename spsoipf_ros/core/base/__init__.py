"""Arrays and compiled kernels, the robot's and the obstacles' types, unicycle kinematics
and box geometry: what every other core package builds on. Imports nothing of the project."""
