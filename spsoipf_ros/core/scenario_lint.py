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
    out = []
    for i in np.flatnonzero(moving):
        gaps = np.hypot(*(centres[:, i, None] - centres[:, ~moving]).transpose(2, 0, 1)) \
            - radius[i] - radius[~moving]                                  # (T, S)
        named = [o.id for o, m in zip(scn.obstacles, moving) if not m]
        if len(boxes):
            walls = box_clearance(centres[:, i, None, :], boxes[None]).min(axis=1)
            gaps = np.column_stack([gaps, walls - radius[i]])
            named.append('map')
        for k in np.flatnonzero(gaps.min(axis=0) < -DEPTH):
            t = gaps[:, k].argmin()
            out.append(Overlap(scn.obstacles[i].id, named[k], float(-gaps[t, k]),
                               float(times[t])))
    return out
