"""Global guidance: a shortest path to the goal through the static world, and the point on
it the swarm's attraction pulls to (method.md's hypotheses: a global method for the static
world, the reactive SPSO-IPF for what moves)."""
import math

import numpy as np
from scipy.spatial import cKDTree

from .static_world import StaticWorld, route

MIN_REPLAN = 0.25
"""Least time [s] between replans but for a new goal, obstacles coming or going, or a
replan asked for."""
SECONDS_PER_CELL = 2e-6
"""What a search costs per cell on these machines [s] (a 20 m window full of still
obstacles, ~250 000 cells, ~0.5 s): the search time the budget counts for a search run
inline, whose wall time would make the closed loop irreproducible."""
DRIFT = 0.1
"""How far [m] a still obstacle may have moved (or grown) since the last replan before it
replans: the barrier sees every track where it is, the path need not follow each step of
a slow drift."""
BRUTE_FORCE = 64
"""Up to this many discs :func:`drift` compares every pair instead of building a tree."""
SIGHT = 8.0
"""How far along the path [m] the target may be chosen in sight of the robot."""
WALL_STEP = 0.05
"""Spacing [m] of the points along a path planned with no walls at which :func:`drift`
looks for walls that came (its corners alone leave a wall across a long straight leg
unseen: a first search run before the map came gave a straight path through it)."""


def same_goal(a, b):
    """True when the goals a and b (2,) [m] are one: within a millimetre (and 1e-5 of b's
    coordinates), as ``numpy.allclose(a, b, atol=1e-3)`` decides, in a hundredth of its
    time."""
    return abs(a[0] - b[0]) <= 1e-3 + 1e-5 * abs(b[0]) \
        and abs(a[1] - b[1]) <= 1e-3 + 1e-5 * abs(b[1])


def world_from(still, walls=None):
    """The static world of tracks that stand still (core.base.types.Tracks) and the walls of a
    map (core.guidance.map_field.MapField, or None)."""
    return StaticWorld(still.centers, still.radii,
                       np.zeros((0, 4)) if walls is None else walls.boxes, walls)


def drift(before, after, path=None, tight=0.0):
    """How far [m] the static world ``after`` lies from ``before`` (StaticWorlds): the
    largest distance of a disc of ``after`` from the nearest disc of ``before`` plus the
    change of radius; inf if the discs are more or fewer. Walls that changed (a rolling
    local map changes with every scan) count as inf only where they now come within
    ``tight`` [m] of ``path`` (P, 2) (the path is blocked; None: any change)."""
    if len(before.centers) != len(after.centers):
        return math.inf
    if before.boxes.shape != after.boxes.shape or not np.array_equal(before.boxes,
                                                                      after.boxes):
        walls = StaticWorld(np.zeros((0, 2)), np.zeros(0), after.boxes, after.walls)
        if path is None:
            return math.inf
        # a path planned with no walls may cross them anywhere along its legs; one planned
        # among walls kept clear of them, and is looked at where it turns
        points = points_along(path, tight) if before.walls is None else path[1:]
        if walls.clearance(points).min(initial=np.inf) < tight:
            return math.inf
    if not len(after.centers):
        return 0.0
    if len(after.centers) <= BRUTE_FORCE:              # a tree costs more to build
        gap = after.centers[:, None, :] - before.centers[None]
        d2 = np.einsum('ijk,ijk->ij', gap, gap)
        i = np.argmin(d2, axis=1)
        d = np.sqrt(d2[np.arange(len(i)), i])
    else:
        d, i = cKDTree(before.centers).query(after.centers)
    return float(np.max(d + np.abs(after.radii - before.radii[i])))


def arc_lengths(path):
    """(P,) length [m] of ``path`` (P, 2) from its start to each of its points."""
    return np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(path, axis=0).T))])


def point_at(path, arc, s):
    """The point of ``path`` (P, 2) [m] at arc length s [m] along it (``arc`` (P,): its
    :func:`arc_lengths`), linear between its points: (2,) for a number, (..., 2) for an
    array."""
    return np.stack([np.interp(s, arc, path[:, 0]), np.interp(s, arc, path[:, 1])], axis=-1)


def points_along(path, skip=0.0, step=WALL_STEP):
    """(Q, 2) points [m] along ``path`` (P, 2) at most ``step`` [m] apart, its corners among
    them, from ``skip`` [m] of its length on (where the robot was, which may lie close to
    a wall)."""
    arc = arc_lengths(path)
    s = np.union1d(arc, np.arange(0.0, arc[-1], step))
    s = s[s > skip] if arc[-1] > skip else arc[-1:]
    return point_at(path, arc, s)


def search(cfg, position, goal, world):
    """The guidance search: a shortest path for the robot disc (keeping the safety margin,
    preferring the guidance margin) from position (2,) to goal (2,) [m] through the static
    ``world``, at ``guidance_resolution`` and, if the cells close the way, at half of it.
    Returns (path (P, 2) or None, its cost-to-go field or None, cells searched). A pure
    function of its arguments (it runs inline or in a worker process)."""
    path, res, searched, field = None, cfg.guidance_resolution, 0, None
    tight = cfg.robot_radius + cfg.safety_margin            # what the barrier allows
    for cell in (res, res / 2):          # a finer search for gaps the cells close
        path, _, field = route(world, position, goal, tight, cell, iterations=30,
                               window=cfg.guidance_window,
                               prefer=cfg.robot_radius + cfg.guidance_margin)
        searched += 0 if field is None else field.distance.size
        if path is not None:
            break
    return path, field if path is not None else None, searched


class Guidance:
    """The path (P, 2) [m] from where the robot was when it was planned to the goal, and
    the cost-to-go field it was taken from. A new goal, or a replan asked for, replans at
    once; else no sooner than the search budget allows (``guidance_budget``: after a
    search of T seconds, T (1 - share) / share): at once when obstacles came or went,
    and, after ``MIN_REPLAN``, when ``guidance_replan_period`` has passed, there is no
    path, still obstacles moved by ``DRIFT``, or the robot strayed ``guidance_deviation``
    from the path."""

    def __init__(self, cfg):
        self.cfg = cfg
        self.reset()

    def reset(self):
        self.path, self.arc, self.goal, self.planned_at = None, None, None, -math.inf
        self.world = self.field = self._room = self._projected = None
        self.cost = 0.0                 # seconds the last search took (or was counted)

    def due(self, now, position, goal, world, force=False):
        """True when a replan is due at now [s] for the robot at position (2,) heading to
        goal (2,) in the static ``world`` (see the class); force: asked for."""
        cfg = self.cfg
        if force or self.goal is None or not same_goal(goal, self.goal):
            return True
        since = now - self.planned_at
        if since < self.cost * (1.0 - cfg.guidance_budget) / cfg.guidance_budget:
            return False
        moved = drift(self.world, world, self.path, cfg.robot_radius + cfg.safety_margin)
        return math.isinf(moved) or not (since < MIN_REPLAN or (
            since < cfg.guidance_replan_period and self.path is not None
            and moved <= DRIFT and self.deviation(position) <= cfg.guidance_deviation))

    def update(self, now, position, goal, world, force=False):
        """Replan inline if due; returns True if it replanned. now [s]; position, goal (2,)."""
        goal = np.asarray(goal, dtype=float)
        if not self.due(now, position, goal, world, force):
            return False
        path, field, searched = search(self.cfg, position, goal, world)
        self.adopt(now, path, world, goal, field, searched * SECONDS_PER_CELL)
        return True

    def adopt(self, now, path, world, goal=None, field=None, cost=0.0):
        """Follow ``path`` (P, 2) [m] (ours, or an external global planner's; None: no path)
        planned at now [s] in ``world``; ``goal`` (2,) is the goal it was planned for (None:
        not ours); ``field`` the cost-to-go (core.guidance.static_world.CostToGo) it was taken
        from, if any; cost: what its search took [s], for the budget."""
        path = None if path is None else np.asarray(path, dtype=float)
        self.path, self.goal, self.planned_at, self.world = path, goal, now, world
        self.field, self.cost = field, cost
        self.arc = None if path is None else arc_lengths(path)
        self._room = None               # clearance of the path points, when first asked
        self._projected = None          # (position, _project's answer) for this path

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

    def ahead(self, position, distance):
        """The path (P, 2) [m] from the robot's projection on it to ``distance`` [m] further
        (None without a path)."""
        if self.path is None or len(self.path) < 2:
            return None
        here = self._project(position)[0]
        s = np.concatenate([[here], self.arc[(self.arc > here) & (self.arc < here + distance)],
                            [min(here + distance, self.arc[-1])]])
        return point_at(self.path, self.arc, s)

    def _project(self, position):
        """(arc length of the nearest path point [m], distance to it [m]); the last answer
        again for the same position (a tick asks three or four times)."""
        key = (float(position[0]), float(position[1]))
        if self._projected is not None and self._projected[0] == key:
            return self._projected[1]
        self._projected = (key, self._projection(position))
        return self._projected[1]

    def _projection(self, position):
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
        pts, ahead = point_at(self.path, self.arc, s), point_at(self.path, self.arc, s0)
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
