"""A closed loop with no ROS: the navigator driving a World, for tests and quick tuning.

The navigator sees what the nodes would: the robot pose, and obstacle centres and radii
sampled each control tick, velocities estimated by a TrackTable, the map's cells; with
``faults``, through the same injected faults as the fake world's.
"""
import numpy as np

from .map_field import MapField
from .navigator import Navigator
from .tracking import TrackTable
from .types import RobotState
from .world import World


def run(scenario, cfg, seed=0, control_period=0.1, faults=None):
    """Drive ``scenario`` to its end with ``cfg`` (through ``faults``, a core.faults.Faults,
    if given); returns (World, list of Decisions)."""
    cfg = cfg.with_values(goal_tolerance=scenario.goal_tolerance,
                          robot_radius=scenario.robot_radius)
    world = World(scenario)
    table = TrackTable(timeout=1.0, still_speed=cfg.static_speed)
    nav = Navigator(cfg, np.random.default_rng(seed))
    nav.set_goal(scenario.goal)
    walls = MapField.from_grid_map(scenario.map)
    radii = np.array([o.radius for o in scenario.obstacles]).reshape(-1)
    command, decisions, state = np.zeros(2), [], None
    while world.status == 'running':
        pose, centers, kept = (world.x, world.y, world.yaw), world.obstacles_at(), \
            np.ones(len(radii), bool)
        if faults is not None:
            centers, kept = faults.tracks(centers)
            pose = faults.odometry(*pose)
        seen = (RobotState(*pose, world.v, world.w), centers, kept, world.t)
        for state, centers, kept, stamp in faults.send(world.t, seen) if faults else [seen]:
            ids = np.flatnonzero(kept)          # what arrives now, late if delayed
            table.update_many(list(ids), centers[ids], radii[ids], np.full(len(ids), stamp))
        table.expire(world.t)
        if nav.goal is not None and state is not None:
            d = nav.tick(world.t, state, table.tracks(world.t),
                         table.tracks(world.t, cfg.static_time), walls)
            decisions.append(d)
            if faults is None or not faults.command_lost():
                command = d.command
            if d.status != 'navigating':
                nav.goal = None
        world.advance(command[0], command[1], control_period)
    return world, decisions
