"""A closed loop with no ROS: the navigator driving a World, for tests and quick tuning.

The navigator sees what the nodes would: the robot pose, and obstacle centres and radii
sampled each control tick, velocities estimated by a TrackTable, the map's cells.
"""
import numpy as np

from .map_field import MapField
from .navigator import Navigator
from .tracking import TrackTable
from .types import RobotState
from .world import World


def run(scenario, cfg, seed=0, control_period=0.1):
    """Drive ``scenario`` to its end with ``cfg``; returns (World, list of Decisions)."""
    cfg = cfg.with_values(goal_tolerance=scenario.goal_tolerance,
                          robot_radius=scenario.robot_radius)
    world = World(scenario)
    table = TrackTable(timeout=1.0, still_speed=cfg.static_speed)
    nav = Navigator(cfg, np.random.default_rng(seed))
    nav.set_goal(scenario.goal)
    walls = MapField.from_grid_map(scenario.map)
    command, decisions = np.zeros(2), []
    while world.status == 'running':
        for i, (c, o) in enumerate(zip(world.obstacles_at(), scenario.obstacles)):
            table.update(i, c, o.radius, world.t)
        state = RobotState(world.x, world.y, world.yaw, world.v, world.w)
        if nav.goal is not None:
            d = nav.tick(world.t, state, table.tracks(world.t),
                         table.tracks(world.t, cfg.static_time), walls)
            decisions.append(d)
            command = d.command
            if d.status != 'navigating':
                nav.goal = None
        world.advance(command[0], command[1], control_period)
    return world, decisions
