"""A closed loop with no ROS: the navigator driving a World, for tests and quick tuning.

The navigator sees what the nodes would: the robot pose, and, by ``perception``, obstacle
centres and radii sampled each control tick with velocities estimated by a TrackTable
and the map's cells (``tracks``), or only a simulated laser's scans through
core.perception (``scan``), or both; with ``faults``, through the same injected faults as
the fake world's.
"""
import numpy as np

from .laser import LaserPose, LaserSpec
from .map_field import MapField, combine
from .navigator import Navigator
from .perception import Perception
from .tracking import TrackTable
from .types import RobotState, concat_tracks
from .world import World

PERCEPTIONS = ('tracks', 'scan', 'both')


def run(scenario, cfg, seed=0, control_period=0.1, faults=None, perception='tracks',
        laser=LaserSpec(), perceive=None):
    """Drive ``scenario`` to its end with ``cfg`` (through ``faults``, a core.faults.Faults,
    if given); returns (World, list of Decisions). perception: one of PERCEPTIONS; laser:
    the simulated laser (core.laser.LaserSpec), at the robot's centre; perceive: the
    core.perception.Perception to use (a default one if None)."""
    if perception not in PERCEPTIONS:
        raise ValueError(f'perception: expected one of {PERCEPTIONS}, got {perception!r}')
    cfg = cfg.with_values(goal_tolerance=scenario.goal_tolerance,
                          robot_radius=scenario.robot_radius)
    world = World(scenario)
    table = TrackTable(timeout=1.0, still_speed=cfg.static_speed)
    percept = perceive or Perception()
    rng = np.random.default_rng(seed + 1_000_003)
    nav = Navigator(cfg, np.random.default_rng(seed))
    nav.set_goal(scenario.goal)
    use_tracks, use_scan = perception != 'scan', perception != 'tracks'
    walls = MapField.from_grid_map(scenario.map) if use_tracks else None
    radii = np.array([o.radius for o in scenario.obstacles]).reshape(-1)
    command, decisions, state, next_scan = np.zeros(2), [], None, 0.0
    while world.status == 'running':
        pose, centers, kept = (world.x, world.y, world.yaw), world.obstacles_at(), \
            np.ones(len(radii), bool)
        if faults is not None:
            centers, kept = faults.tracks(centers)
            pose = faults.odometry(*pose)
        if use_scan and world.t >= next_scan - 1e-9:
            percept.process(world.scan(laser, LaserPose(), rng)[0], pose)
            next_scan += 1.0 / laser.rate
        seen = (RobotState(*pose, world.v, world.w), centers, kept, world.t)
        for state, centers, kept, stamp in faults.send(world.t, seen) if faults else [seen]:
            ids = np.flatnonzero(kept) if use_tracks else np.zeros(0, int)
            table.update_many(list(ids), centers[ids], radii[ids], np.full(len(ids), stamp))
        table.expire(world.t)
        if nav.goal is not None and state is not None:
            moving = [table.tracks(world.t)] + ([percept.tracks(world.t)] if use_scan else [])
            still = [table.tracks(world.t, cfg.static_time)] + (
                [percept.tracks(world.t, cfg.static_time)] if use_scan else [])
            d = nav.tick(world.t, state, concat_tracks(moving), concat_tracks(still),
                         combine(walls, percept.walls() if use_scan else None))
            decisions.append(d)
            if faults is None or not faults.command_lost():
                command = d.command
            if d.status != 'navigating':
                nav.goal = None
        world.advance(command[0], command[1], control_period)
    return world, decisions
