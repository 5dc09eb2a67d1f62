"""What a scenario file may hold that no real place does: walkers that walk into a
static obstacle, a wall of the map or each other.

The world moves obstacles along their paths whatever lies there, so a walker's disc may
run into a pillar's, or two walkers' discs through each other (scripted walkers do not
give way). With ground-truth tracks that changes nothing; a simulated laser sees the two
as one group (one outline, no gap between them), which a person walking past a pillar
never is, nor two people passing, so perception there is tried on a view no laser gives.
"""
from dataclasses import dataclass

import numpy as np

from ..base.geometry import box_clearance
from .scenario import ObstacleMotion

STEP = 0.05
"""Time step [s] the walkers' paths are sampled at (0.025 m at 0.5 m/s)."""
DEPTH = 0.01
"""Overlaps [m] up to this are discs touching (a laser tells two touching discs apart)."""
CHUNK = 1_000_000
"""Point-box pairs measured at once against the map (a long run beside a large map)."""


@dataclass(frozen=True)
class Overlap:
    """Walker ``walker`` (an obstacle id) runs ``depth`` [m] into ``into`` (an obstacle's
    id, or 'map'), deepest at ``time`` [s]; ``kind``: what ``into`` is, 'static obstacle',
    'walker' or 'map'."""

    walker: str
    into: str
    depth: float
    time: float
    kind: str = 'static obstacle'

    def __str__(self):
        what = 'the map' if self.kind == 'map' else f'{self.kind} {self.into!r}'
        return (f'walker {self.walker!r} runs {self.depth:.2f} m into {what} at '
                f'{self.time:.1f} s')


def walkers_through(scn, step=STEP):
    """The Overlaps of scenario ``scn`` (core.sim.scenario.Scenario) within its time limit:
    one per walker and static obstacle (or the map, or a walker listed after it) its disc
    runs into by more than ``DEPTH``, the deepest, in the order of their times."""
    moving = np.array([o.moving for o in scn.obstacles], bool)
    if not moving.any():
        return []
    radius = np.array([o.radius for o in scn.obstacles])
    motion = ObstacleMotion(scn.obstacles)
    times = np.arange(0.0, scn.time_limit + 1e-9, step)
    centres = np.array([motion.at(t) for t in times])                  # (T, M, 2)
    boxes = scn.map.cell_boxes() if scn.map is not None else np.zeros((0, 4))
    static, static_radius = centres[:, ~moving], radius[~moving]          # (T, S, 2), (S,)
    static_ids = [(o.id, 'static obstacle') for o, m in zip(scn.obstacles, moving) if not m]
    walkers = np.flatnonzero(moving)
    out = []
    for n, i in enumerate(walkers):
        later = walkers[n + 1:]
        others = np.concatenate([static, centres[:, later]], axis=1)       # (T, S + W, 2)
        gaps = np.hypot(*(centres[:, i, None] - others).transpose(2, 0, 1)) \
            - radius[i] - np.concatenate([static_radius, radius[later]])   # (T, S + W)
        named = static_ids + [(scn.obstacles[j].id, 'walker') for j in later]
        walls = _wall_clearance(centres[:, i], radius[i], boxes)
        if walls is not None:
            gaps = np.column_stack([gaps, walls - radius[i]])
            named = named + [('map', 'map')]
        for k in np.flatnonzero(gaps.min(axis=0) < -DEPTH):
            t = gaps[:, k].argmin()
            out.append(Overlap(scn.obstacles[i].id, named[k][0], float(-gaps[t, k]),
                               float(times[t]), named[k][1]))
    return sorted(out, key=lambda o: o.time)


def _wall_clearance(path, radius, boxes, chunk=CHUNK):
    """(T,) distance [m] from each point of ``path`` (T, 2) to the nearest of the map's
    ``boxes`` (N, 4) that lie within ``radius`` [m] of the path's bounding box (None if
    none do: the path never comes near the map), ``chunk`` point-box pairs at a time."""
    low, high = path.min(axis=0) - radius, path.max(axis=0) + radius
    near = boxes[(boxes[:, 2] >= low[0]) & (boxes[:, 0] <= high[0])
                 & (boxes[:, 3] >= low[1]) & (boxes[:, 1] <= high[1])]
    if not len(near):
        return None
    per = max(1, chunk // len(near))
    return np.concatenate([box_clearance(path[k:k + per, None], near[None]).min(axis=1)
                           for k in range(0, len(path), per)])
