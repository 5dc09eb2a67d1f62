"""A closed loop with no ROS: navigators driving a World, for tests and quick tuning.

Each robot's navigator sees what the nodes would: its pose, and, by ``perception``,
obstacle centres and radii (the other robots among them) sampled each control tick with
velocities estimated by a TrackTable and the map's cells (``tracks``), or only a
simulated laser's scans through core.perception.pipeline (``scan``), or both; with ``faults`` (one
robot only), through the same injected faults as the fake world's; with ``intents``, the
other robots' plans of the tick before (core.pilot.intents), as over DDS.
"""
import numpy as np

from ..base.types import RobotState
from ..guidance.map_field import MapField, combine
from ..perception.laser import LaserPose, LaserSpec
from ..perception.pipeline import Perception, perceived
from ..perception.tracking import TrackTable
from ..pilot.intents import Intent, IntentBoard
from ..pilot.navigator import Navigator
from .scenario import require_single
from .world import World

PERCEPTIONS = ('tracks', 'scan', 'both')


def robot_seed(seed, robot):
    """The seed of robot ``robot``'s (index) planner in a run seeded ``seed``."""
    return seed + 7919 * robot


class _Driver:
    """One robot's navigator with what it perceives and the command it sent."""

    def __init__(self, spec, cfg, seed, perceive, intents):
        self.cfg = cfg.with_values(goal_tolerance=spec.goal_tolerance, robot_radius=spec.radius)
        self.table = TrackTable(timeout=1.0, still_speed=self.cfg.static_speed)
        self.percept = perceive or Perception()
        self.nav = Navigator(self.cfg, np.random.default_rng(seed))
        self.nav.set_goal(spec.goal)
        self.board = IntentBoard.of(spec.name, self.cfg) if intents else None
        self.command, self.decisions, self.state, self.next_scan = np.zeros(2), [], None, 0.0

    def tick(self, world, i, faults, use_tracks, use_scan, laser, walls, rng, period):
        """Perceive robot i's world now and decide, as the planner node does, for a
        command held ``period`` [s] (the control period); returns the command in force (2,)."""
        body, cfg, now = world.bodies[i], self.cfg, world.t
        centers, radii = world.discs(i)
        pose, kept = (body.x, body.y, body.yaw), np.ones(len(radii), bool)
        if faults is not None:
            centers, kept = faults.tracks(centers)
            pose = faults.odometry(*pose)
        if use_scan and now >= self.next_scan - 1e-9:
            self.percept.process(world.scan(laser, LaserPose(), rng, i)[0], pose)
            self.next_scan += 1.0 / laser.rate
        seen = (RobotState(*pose, body.v, body.w), centers, kept, now)
        for self.state, centers, kept, stamp in faults.send(now, seen) if faults else [seen]:
            ids = np.flatnonzero(kept) if use_tracks else np.zeros(0, int)
            self.table.update_many(list(ids), centers[ids], radii[ids],
                                   np.full(len(ids), stamp))
        self.table.expire(now)
        if self.nav.goal is None or self.state is None:
            return self.command
        tracks, still = perceived(now, self.table, self.percept if use_scan else None,
                                  cfg.static_time)
        if self.board is not None:
            tracks = self.board.apply(tracks, now, self.nav.goal, cfg.robot_radius)[0]
        d = self.nav.tick(now, self.state, tracks, still,
                          combine(walls, self.percept.walls() if use_scan else None),
                          period, period)
        self.decisions.append(d)
        if faults is None or not faults.command_lost():
            self.command = d.command
        if d.status != 'navigating':
            self.nav.goal = None
        return self.command

    def intent(self, name, now, body):
        """This robot's plan of the last tick as an Intent, or None (none once its body is
        no longer running: parked at its goal, it plans no more, as a planner node that
        stopped publishes nothing)."""
        step = self.decisions[-1].step if self.decisions and body.status == 'running' else None
        if step is None or step.path is None:
            return None
        points = np.vstack([[body.x, body.y], step.path[:, :2]])
        return Intent(name, now + np.concatenate([[0.0], step.times]), points)


def run_fleet(scenario, cfg, seed=0, control_period=0.1, faults=None,
              perception='tracks', laser=LaserSpec(), perceive=None, intents=True,
              seeds=None, start_delay=0.0):
    """Drive every robot of ``scenario`` to the end of the run with ``cfg``, robot i's
    planner seeded robot_seed(seed, i) (or seeds[i]); returns (World, [list of Decisions]
    per robot).
    perception: one of PERCEPTIONS; laser: the simulated laser (core.perception.laser.LaserSpec),
    at each robot's centre; perceive: the core.perception.pipeline.Perception to use (one robot; a
    default one each if None); faults (core.sim.faults.Faults): one robot only; intents: the
    robots share their plans; start_delay: how long [s] the robots stand before their
    first tick (a goal sent late, a node starting) while the walkers walk."""
    if perception not in PERCEPTIONS:
        raise ValueError(f'perception: expected one of {PERCEPTIONS}, got {perception!r}')
    if len(scenario.robots) > 1 and (faults is not None or perceive is not None):
        raise ValueError('faults, perceive: only for a scenario with one robot')
    world = World(scenario)
    seeds = seeds or [robot_seed(seed, i) for i in range(len(scenario.robots))]
    drivers = [_Driver(r, cfg, s, perceive, intents) for r, s in zip(scenario.robots, seeds)]
    rng = np.random.default_rng(seed + 1_000_003)
    use_tracks, use_scan = perception != 'scan', perception != 'tracks'
    walls = MapField.from_grid_map(scenario.map) if use_tracks else None
    while world.status == 'running':
        commands = [d.tick(world, i, faults, use_tracks, use_scan, laser, walls, rng,
                           control_period)
                    if world.bodies[i].status == 'running' and world.t >= start_delay - 1e-9
                    else np.zeros(2) for i, d in enumerate(drivers)]
        if intents and len(drivers) > 1:
            said = [d.intent(r.name, world.t, b)
                    for d, r, b in zip(drivers, scenario.robots, world.bodies)]
            for d in drivers:
                for intent in said:
                    if intent is not None:
                        d.board.add(intent)
        world.advance_all(commands, control_period)
    return world, [d.decisions for d in drivers]


def run(scenario, cfg, seed=0, control_period=0.1, faults=None, perception='tracks',
        laser=LaserSpec(), perceive=None, start_delay=0.0):
    """Drive a one-robot ``scenario`` to its end (run_fleet); returns (World, list of
    Decisions)."""
    require_single(scenario, 'closed_loop.run')
    world, decisions = run_fleet(scenario, cfg, seed, control_period, faults, perception,
                                 laser, perceive, intents=False, start_delay=start_delay)
    return world, decisions[0]
