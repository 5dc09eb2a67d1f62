"""What a scenario file may hold that no real place does: walkers that walk into a
static obstacle or a wall of the map.

The world moves obstacles along their paths whatever lies there, so a walker's disc may
run into a pillar's. With ground-truth tracks that changes nothing; a simulated laser sees
the two as one group (one outline, no gap between them), which a person walking past a
pillar never is, so perception there is tried on a view no laser gives.
"""
from dataclasses import dataclass

import numpy as np

from .scenario import ObstacleMotion
from .world import box_clearance

STEP = 0.05
"""Time step [s] the walkers' paths are sampled at (0.025 m at 0.5 m/s)."""
DEPTH = 0.01
"""Overlaps [m] up to this are discs touching (a laser tells two touching discs apart)."""
CHUNK = 1_000_000
"""Point-box pairs measured at once against the map (a long run beside a large map)."""


@dataclass(frozen=True)
class Overlap:
    """Walker ``walker`` (an obstacle id) runs ``depth`` [m] into ``into`` (a static
    obstacle's id, or 'map'), deepest at ``time`` [s]."""

    walker: str
    into: str
    depth: float
    time: float

    def __str__(self):
        what = 'the map' if self.into == 'map' else f'static obstacle {self.into!r}'
        return (f'walker {self.walker!r} runs {self.depth:.2f} m into {what} at '
                f'{self.time:.1f} s')


def walkers_through(scn, step=STEP):
    """The Overlaps of scenario ``scn`` (core.scenario.Scenario) within its time limit:
    one per walker and static obstacle (or the map) its disc runs into by more than
    ``DEPTH``, the deepest."""
    moving = np.array([o.moving for o in scn.obstacles], bool)
    if not moving.any():
        return []
    radius = np.array([o.radius for o in scn.obstacles])
    motion = ObstacleMotion(scn.obstacles)
    times = np.arange(0.0, scn.time_limit + 1e-9, step)
    centres = np.array([motion.at(t) for t in times])                  # (T, M, 2)
    boxes = scn.map.cell_boxes() if scn.map is not None else np.zeros((0, 4))
    static, static_radius = centres[:, ~moving], radius[~moving]          # (T, S, 2), (S,)
    static_ids = [o.id for o, m in zip(scn.obstacles, moving) if not m]
    out = []
    for i in np.flatnonzero(moving):
        gaps = np.hypot(*(centres[:, i, None] - static).transpose(2, 0, 1)) \
            - radius[i] - static_radius                                    # (T, S)
        named = static_ids
        walls = _wall_clearance(centres[:, i], radius[i], boxes)
        if walls is not None:
            gaps = np.column_stack([gaps, walls - radius[i]])
            named = static_ids + ['map']
        for k in np.flatnonzero(gaps.min(axis=0) < -DEPTH):
            t = gaps[:, k].argmin()
            out.append(Overlap(scn.obstacles[i].id, named[k], float(-gaps[t, k]),
                               float(times[t])))
    return out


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
