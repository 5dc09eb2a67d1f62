"""Simulation: the scenario format, the simulated world and its laser, injected faults, and
the pure closed loop (planner and world in one process, no ROS). Imports every other core
package."""
