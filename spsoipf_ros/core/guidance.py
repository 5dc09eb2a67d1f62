"""Global guidance: a shortest path to the goal through the static world, and the point on
it the swarm's attraction pulls to (method.md's hypotheses: a global method for the static
world, the reactive SPSO-IPF for what moves)."""
import math

import numpy as np

from .static_world import StaticWorld, cost_to_go, route

MIN_REPLAN = 0.25
"""Least time [s] between replans for static obstacles that moved (slowly drifting tracks
do so every tick; a replan can cost tens of ms); a new goal or obstacles coming or going
replan at once."""
SIGHT = 8.0
"""How far along the path [m] the target may be chosen in sight of the robot."""


def world_from(still, walls=None):
    """The static world of tracks that stand still (core.types.Tracks) and the walls of a
    map (core.map_field.MapField, or None)."""
    return StaticWorld(still.centers, still.radii,
                       np.zeros((0, 4)) if walls is None else walls.boxes, walls)


def _key(goal, world):
    """What a replan depends on: (goal, how many obstacles and map cells, their places and
    sizes rounded to 5 cm)."""
    return (tuple(np.round(goal, 3)), (len(world.centers), len(world.boxes)),
            np.round(world.centers / 0.05).astype(int).tobytes()
            + np.round(world.radii / 0.05).astype(int).tobytes())


class Guidance:
    """The path (P, 2) [m] from where the robot was when it was planned to the goal, and
    the cost-to-go field it was taken from, kept until the goal or the static world
    changes, the robot strays ``guidance_deviation`` from the path,
    ``guidance_replan_period`` passes, or a replan is asked for."""

    def __init__(self, cfg):
        self.cfg = cfg
        self.reset()

    def reset(self):
        self.path, self.arc, self.key, self.planned_at = None, None, None, -math.inf
        self.world = self.field = self._room = None

    def update(self, now, position, goal, world, force=False):
        """Replan if needed; returns True if it replanned. now [s]; position, goal (2,)."""
        cfg = self.cfg
        key = _key(goal, world)
        other = self.key is None or key[:2] != self.key[:2]      # goal or count changed
        due = force or self.path is None or other \
            or now - self.planned_at >= cfg.guidance_replan_period \
            or self.deviation(position) > cfg.guidance_deviation \
            or key != self.key and now - self.planned_at >= MIN_REPLAN
        if not due:
            return False
        path, res = None, cfg.guidance_resolution
        tight = cfg.robot_radius + cfg.safety_margin            # what the barrier allows
        for inflate, cell in ((max(tight, cfg.robot_radius + cfg.guidance_margin), res),
                              (tight, res), (tight, res / 2)):
            path, _, field = route(world, position, goal, inflate, cell, iterations=30)
            if path is not None:     # with the margin if it can; a finer search for gaps
                break
        if field is not None and inflate != tight:    # the field over all the barrier allows
            field = cost_to_go(world, position, goal, tight, res)
        self.adopt(now, path, world, key, field if path is not None else None)
        return True

    def adopt(self, now, path, world, key=None, field=None):
        """Follow ``path`` (P, 2) [m] (ours, or an external global planner's; None: no path)
        planned at now [s] in ``world``; ``key`` is what it was planned for; ``field`` the
        cost-to-go (core.static_world.CostToGo) it was taken from, if any."""
        path = None if path is None else np.asarray(path, dtype=float)
        self.path, self.key, self.planned_at, self.world = path, key, now, world
        self.field = field
        self.arc = None if path is None else np.concatenate(
            [[0.0], np.cumsum(np.hypot(*np.diff(path, axis=0).T))])
        self._room = None               # clearance of the path points, when first asked

    def room_ahead(self, position, distance):
        """Least clearance [m] of the robot disc along the next ``distance`` [m] of the path
        from the robot's projection on it, beyond the robot's own footprint (which may be
        in a tighter spot than the path needs); inf without a path or static world."""
        if self.path is None or len(self.path) < 2:
            return math.inf
        cfg = self.cfg
        if self._room is None:
            self._room = self.world.clearance(self.path) - cfg.robot_radius
        here = self._project(position)[0]
        beyond = np.hypot(*(self.path - position).T) > cfg.robot_radius + cfg.guidance_margin
        ahead = (self.arc >= here) & (self.arc <= here + distance) & beyond
        return float(self._room[ahead].min(initial=math.inf))

    def _project(self, position):
        """(arc length of the nearest path point [m], distance to it [m])."""
        a, b = self.path[:-1], self.path[1:]
        d = b - a
        length2 = np.maximum((d * d).sum(axis=1), 1e-12)
        t = np.clip(((position - a) * d).sum(axis=1) / length2, 0.0, 1.0)
        near = a + t[:, None] * d
        dist = np.hypot(*(near - position).T)
        i = int(np.argmin(dist))
        return self.arc[i] + t[i] * math.sqrt(length2[i]), float(dist[i])

    def deviation(self, position):
        """Distance [m] from the path (inf without one)."""
        if self.path is None or len(self.path) < 2:
            return math.inf
        return self._project(position)[1]

    def target(self, position, goal, shortcut=True):
        """:meth:`aims` without the point in sight."""
        return self.aims(position, goal, shortcut)[:2]

    def aims(self, position, goal, shortcut=True):
        """(target (2,), path length left beyond it [m], point in sight (2,)).

        target: with ``shortcut``, the farthest point of the path from ``guidance_lookahead``
        ahead of the robot's projection on, up to ``SIGHT``, in sight of the robot (the
        straight segment keeps the guidance margin from the static world, or else the
        safety margin), so in open space the goal itself; else, or with none in sight, the
        point ``guidance_lookahead`` ahead. point in sight: the farthest point ahead in
        sight, nearer ones too (where the path bends just ahead), for the pursuit
        manoeuvres; the target if none. (goal, 0, goal) without a path."""
        if self.path is None or len(self.path) < 2:
            goal = np.asarray(goal, dtype=float)
            return goal, 0.0, goal
        cfg = self.cfg
        length = self.arc[-1]
        here = self._project(position)[0]
        s0 = min(here + cfg.guidance_lookahead, length)
        far = min(max(s0, here + SIGHT), length)       # bounded work on long paths
        s = np.append(np.arange(min(here + cfg.guidance_resolution, far), far,
                                2 * cfg.guidance_resolution), far) if shortcut else [s0]
        pts = np.column_stack([np.interp(s, self.arc, self.path[:, 0]),
                               np.interp(s, self.arc, self.path[:, 1])])
        ahead = np.array([np.interp(s0, self.arc, self.path[:, 0]),
                          np.interp(s0, self.arc, self.path[:, 1])])
        if shortcut:
            start = np.repeat(np.asarray(position, float)[None], len(s), 0)
            for inflate in (cfg.robot_radius + cfg.guidance_margin,
                            cfg.robot_radius + cfg.safety_margin):
                seen = self.world.visible(start, pts, inflate, cfg.guidance_resolution / 2)
                if seen.any():
                    i = int(np.flatnonzero(seen)[-1])
                    if s[i] >= s0:
                        return pts[i], float(length - s[i]), pts[i]
                    return ahead, float(length - s0), pts[i]
        return ahead, float(length - s0), ahead
