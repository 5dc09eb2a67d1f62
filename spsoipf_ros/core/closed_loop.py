"""A closed loop with no ROS: the planner driving a World, for tests and quick tuning.

The planner sees what the nodes would: the robot pose, and obstacle centres and radii
sampled each control tick, velocities estimated by a TrackTable.
"""
import numpy as np

from .planner import goal_reached, plan
from .tracking import TrackTable
from .types import RobotState
from .world import World


def run(scenario, cfg, seed=0, control_period=0.1):
    """Drive ``scenario`` to its end with ``cfg``; returns (World, list of tick info dicts)."""
    cfg = cfg.with_values(goal_tolerance=scenario.goal_tolerance,
                          robot_radius=scenario.robot_radius)
    world = World(scenario)
    table = TrackTable(timeout=1.0)
    rng = np.random.default_rng(seed)
    swarm, command, infos = None, np.zeros(2), []
    while world.status == 'running':
        for i, (c, o) in enumerate(zip(world.obstacles_at(), scenario.obstacles)):
            table.update(i, c, o.radius, world.t)
        state = RobotState(world.x, world.y, world.yaw, world.v, world.w)
        if goal_reached(state, scenario.goal, cfg.goal_tolerance):
            command = np.zeros(2)
        else:
            step = plan(state, scenario.goal, table.tracks(world.t), cfg, rng, swarm, command)
            swarm, command = step.swarm, step.command
            infos.append(step.info)
        world.advance(command[0], command[1], control_period)
    return world, infos
