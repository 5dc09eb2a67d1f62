"""Intent sharing between robots running this planner: each publishes where it means to
go (its chosen rollout, stamped, with its id), and each predicts a peer along the
peer's published path instead of at constant velocity while it is fresh.

A peer is matched to one of the obstacle tracks by position: the track nearest to where
the intent puts the peer now, within ``gate`` [m]; tracks without a matching intent keep
constant velocity. With the ``name`` priority a robot predicts the peers it has priority
over (:func:`has_priority`) as standing where they are, so they, seeing its intent,
yield, and it does not yield back: at a door one goes first instead of both waiting. That
is what the objective plans with (Tracks.assumed); the braking check takes every peer
where its intent puts it. But a peer within GOAL_ZONE of the robot's goal is predicted
along its intent: standing there it would wait for the robot forever, the robot for it.
"""
import re
from dataclasses import dataclass

import numpy as np

from ..base.types import PATH_DT, Tracks, finite_array

GOAL_ZONE = 1.0
"""[m] beyond the two radii: a peer this near the robot's goal is not yielded to by
assumption (see above)."""
PATH_STEPS = 41
"""Points of a matched track's path (core.base.types.Tracks.path): 4 s at PATH_DT."""


@dataclass(frozen=True)
class Intent:
    """A robot's published plan: robot (its id, the namespace), times (P,) [s] on the
    clock the stamps are on, increasing, and points (P, 2) [m] where it means to be then."""

    robot: str
    times: np.ndarray
    points: np.ndarray

    def __post_init__(self):
        t = finite_array('intent.times', self.times, (None,))
        p = finite_array('intent.points', self.points, (len(t), 2))
        if len(t) < 2 or np.any(np.diff(t) <= 0):
            raise ValueError('intent.times: expected at least 2 increasing times')
        object.__setattr__(self, 'times', t)
        object.__setattr__(self, 'points', p)

    def at(self, t):
        """Positions at times t (T,) [s] -> (T, 2) [m]: linear between the points, the
        first before them, on along the last step's velocity after them."""
        t = np.asarray(t, dtype=float)
        out = np.stack([np.interp(t, self.times, self.points[:, i]) for i in (0, 1)], -1)
        after = t > self.times[-1]
        if after.any():
            u = (self.points[-1] - self.points[-2]) / (self.times[-1] - self.times[-2])
            out[after] = self.points[-1] + (t[after] - self.times[-1])[:, None] * u
        return out


ROUNDABOUT_CORRIDOR = 0.8
"""[m] A peer's intent passing this near a robot's straight course to its goal crosses it."""
ROUNDABOUT_AHEAD = 4.0
"""[m] How far along that course crossings count."""
ROUNDABOUT_STEPS = 30
"""Points of each peer's path looked at (at PATH_DT: its next 3 s)."""
ROUNDABOUT_EXIT = 3.0
"""[m] Within this distance of its goal a robot makes for the goal instead of going round
(two turning radii at full speed and the turn-rate limit: 2 x 0.8 / 0.52 m, so it can turn
onto the goal, where leaving the ring later swept it wide past the goal)."""
ROUNDABOUT_PEERS = 2
"""Peers that must cross the course for the roundabout to act (one peer is a swap or a
door, which the priority rule settles)."""


def roundabout_point(position, goal, tracks, radius):
    """Where a robot at ``position`` (2,) [m] bound for ``goal`` (2,) [m] aims when the
    paths (core.base.types.Tracks.path) of ROUNDABOUT_PEERS or more of the fleet's peers
    (Tracks.peer) cross its straight course within ROUNDABOUT_AHEAD: ``radius`` [m] to the
    right of the mean of where they cross it, so that every robot of a crowd converging on
    one place keeps that place on its left and they turn round it one way (a roundabout)
    instead of queueing for it; within ROUNDABOUT_EXIT of the goal it leaves the ring.
    -> (2,) [m], or None where the rule does not act."""
    if tracks.peer is None or tracks.path is None or tracks.peer.sum() < ROUNDABOUT_PEERS:
        return None
    position, goal = np.asarray(position, dtype=float), np.asarray(goal, dtype=float)
    course = goal - position
    length = float(np.hypot(*course))
    if length < ROUNDABOUT_EXIT:
        return None
    u = course / length
    rel = tracks.path[tracks.peer][:, :ROUNDABOUT_STEPS] - position       # (J, S, 2)
    along, across = rel @ u, rel @ np.array([-u[1], u[0]])
    near = (np.abs(across) < ROUNDABOUT_CORRIDOR) & (along > 0) \
        & (along < min(length, ROUNDABOUT_AHEAD))
    crossing = near.any(axis=1)
    if crossing.sum() < ROUNDABOUT_PEERS:
        return None
    d = np.mean([r[n].mean(axis=0) for r, n in zip(rel[crossing], near[crossing])], axis=0)
    dist = float(np.hypot(*d))                # d: from the robot to where they cross
    if dist < 0.3 or d @ u <= 0:              # on it already, or behind
        return None
    return position + d + radius * np.array([d[1], -d[0]]) / dist


def name_key(name):
    """Sort key of a robot name, numbers by value: r2 before r10."""
    return tuple((0, int(part), '') if part.isdigit() else (1, 0, part)
                 for part in re.split(r'(\d+)', name) if part)


def has_priority(own, peer):
    """True when robot ``own`` goes before robot ``peer`` by name (numbers by value)."""
    return name_key(own) < name_key(peer)


class IntentBoard:
    """The newest intent of every peer, for robot ``own``. timeout [s]: how long an intent
    is used after the time of its first point; gate [m]: how far a track may be from where
    an intent puts its robot now and still be that robot; priority: 'none' or 'name'
    (core.method.config's fleet_priority)."""

    def __init__(self, own, timeout=0.5, gate=0.5, priority='none'):
        self.own, self.timeout, self.gate, self.priority = own, timeout, gate, priority
        self.intents = {}

    @classmethod
    def of(cls, own, cfg):
        """A board with a PlannerConfig's intent_timeout, intent_gate and fleet_priority."""
        return cls(own, cfg.intent_timeout, cfg.intent_gate, cfg.fleet_priority)

    def add(self, intent):
        """Keep ``intent`` unless it is this robot's own or older than the one held."""
        held = self.intents.get(intent.robot)
        if intent.robot != self.own and (held is None or held.times[0] <= intent.times[0]):
            self.intents[intent.robot] = intent

    def fresh(self, now):
        """The intents not older than ``timeout`` at now [s] (dropping the stale ones)."""
        self.intents = {k: i for k, i in self.intents.items()
                        if now - i.times[0] <= self.timeout}
        return list(self.intents.values())

    def _yields(self, robot, clear):
        """By the priority rule, the objective assumes peer ``robot`` stands where it is:
        this robot goes first, and the peer is farther than GOAL_ZONE (``clear`` [m], its
        clearance to this robot at its goal) from this robot's goal."""
        return self.priority == 'name' and has_priority(self.own, robot) and clear > GOAL_ZONE

    def apply(self, tracks, now, goal=None, radius=0.0):
        """``tracks`` (core.base.types.Tracks, predicted to now [s]) with the matched peers'
        paths and, as their velocity, the one their path has now (d0 reads it), marked as
        ``peer``, and what the priority rule has the objective assume (:meth:`_yields`;
        ``goal`` (2,) [m] and ``radius`` [m], this robot's) as ``assumed``, beside what
        ``tracks`` had it assume already (the laser's tracks whose motion is not yet
        evident, core.perception.kalman_tracker); returns (Tracks, {robot: track index})."""
        intents = self.fresh(now)
        if not intents or not len(tracks):
            return tracks, {}
        where = np.array([i.at(np.array([now]))[0] for i in intents])        # (I, 2)
        d = np.linalg.norm(where[:, None] - tracks.centers[None], axis=-1)   # (I, M)
        matched = {}
        for flat in np.argsort(d, axis=None):                 # greedy, nearest pairs first
            a, m = np.unravel_index(flat, d.shape)
            if d[a, m] > self.gate:
                break
            if intents[a].robot not in matched and m not in matched.values():
                matched[intents[a].robot] = int(m)
        if not matched:
            return tracks, {}
        path = tracks.constant_velocity_path(PATH_STEPS)
        assumed = None if tracks.assumed is None else tracks.constant_velocity_path(
            PATH_STEPS, assumed=True)
        velocities, observed = tracks.velocities.copy(), tracks.observed.copy()
        times = now + np.arange(PATH_STEPS) * PATH_DT
        by_robot = {i.robot: i for i in intents}
        yielding = []                    # rows the rule has the objective assume standing
        for robot, m in matched.items():
            points = by_robot[robot].at(times)
            path[m] = points - points[0] + tracks.centers[m]    # from where it is seen
            if assumed is not None:
                assumed[m] = path[m]
            velocities[m] = (points[1] - points[0]) / PATH_DT
            observed[m] = True
            clear = np.inf if goal is None else \
                np.hypot(*(tracks.centers[m] - goal)) - tracks.radii[m] - radius
            if self._yields(robot, clear):
                yielding.append(m)
        if yielding:                    # every peer's own path first, then the rule's rows
            assumed = path.copy() if assumed is None else assumed
            assumed[yielding] = tracks.centers[yielding, None]
        peer = np.zeros(len(tracks), dtype=bool)
        peer[list(matched.values())] = True
        return Tracks.trusted(tracks.centers, tracks.radii, velocities, observed,
                              tracks.position_std, tracks.velocity_std, tracks.still_for,
                              path=path, assumed=assumed, peer=peer), matched
