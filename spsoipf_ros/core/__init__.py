"""The navigator in pure numpy/scipy: no rclpy, no message types, so every equation can be
tested alone. Its packages, each importing only those listed before it:

- ``base``: arrays and their compiled kernels, robot and obstacle types, kinematics, geometry.
- ``method``: what the paper defines: potentials, influence distance, cost terms, the
  smoothed swarm, the braking check, the planning step and its configuration.
- ``guidance``: the static world (map, discs standing), its cost-to-go and when to replan.
- ``perception``: from laser scans to obstacle tracks and a rolling grid.
- ``pilot``: the control loop's state across ticks (goal, progress, recovery, the guidance
  worker, fleet intents) and what becomes of the inputs before a tick.
- ``sim``: scenarios, the simulated world, faults, and the pure closed loop.
"""
