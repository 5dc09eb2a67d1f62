"""Clearance to the occupied cells of a static map, from a Euclidean distance transform, for
the per-tick costs (potential, barrier) and the gradient steering: O(1) per point.

The transform is exact, separable and compiled (:func:`squared_distances`: Felzenszwalb &
Huttenlocher, *Distance Transforms of Sampled Functions*, Theory of Computing 8, 2012,
the lower envelope of parabolas, one pass per column, then per row): the same distances
as scipy.ndimage's, to the bit, in half its time on the laser grid, which is rebuilt
whenever a scan changes it."""
import math
from functools import cached_property

import numpy as np

from ..base.compiled import jit
from ..base.geometry import cell_boxes
from ..base.kernels import bilinear_at

PAD = 2.5
"""Free border [m] added round the map, so clearance grows correctly just outside it (beyond
that it is clamped, far past any influence distance)."""
FINE = 0.05
"""The distance transform runs on cells at most this big [m] (a coarser map's cells are
split), so the clearance is within a few cm, well inside the barrier's margin."""
MAX_FINE_CELLS = 4_000_000
"""Cells of the split grid at most; a bigger map is split less."""


@jit
def _lower_envelope(f, out, v, z):
    """out (n,) = min over p of (q - p)^2 + f[p] for each q, f (n,) squared distances
    (inf: none), by the lower envelope of the parabolas rooted at the finite f; v (n,)
    int and z (n + 1,) are scratch."""
    n, k = len(f), -1
    for q in range(n):
        if f[q] == math.inf:
            continue
        s = -math.inf
        while k >= 0:
            p = v[k]
            s = ((f[q] + q * q) - (f[p] + p * p)) / (2.0 * (q - p))
            if s > z[k]:
                break
            k -= 1
        k += 1
        v[k] = q
        z[k] = s if k > 0 else -math.inf
        z[k + 1] = math.inf
    if k < 0:
        out[:] = math.inf
        return
    j = 0
    for q in range(n):
        while z[j + 1] < q:
            j += 1
        p = v[j]
        out[q] = (q - p) * (q - p) + f[p]


@jit
def squared_distances(occupied):
    """(R, C) float: the squared distance [cells] from each cell's centre to the nearest
    occupied cell's centre of ``occupied`` (R, C) bool (0 on them; inf everywhere if none)."""
    rows, cols = occupied.shape
    n = max(rows, cols)
    v, z = np.empty(n, np.int64), np.empty(n + 1)
    by_column = np.where(occupied.T, 0.0, math.inf)                   # (C, R), contiguous
    half = np.empty((cols, rows))
    for c in range(cols):
        _lower_envelope(by_column[c], half[c], v, z)
    half = np.ascontiguousarray(half.T)                               # (R, C)
    out = np.empty((rows, cols))
    for r in range(rows):
        _lower_envelope(half[r], out[r], v, z)
    return out


class MapField:
    """occupied: (R, C) bool, row 0 at the bottom (lowest y); resolution [m] of its cells;
    origin (2,) world position of the grid's lower-left corner [m].

    The map's cells are split into sub-cells of at most ``fine`` [m] and padded with
    ``pad`` [m] of free cells; the clearance at a
    sub-cell centre is its distance to the nearest occupied sub-cell centre minus half a
    sub-cell (the distance to that square, within about a third of a sub-cell on the
    diagonal), interpolated bilinearly between sub-cell centres; negative inside occupied
    cells.
    """

    def __init__(self, occupied, resolution, origin, fine=FINE, pad=PAD):
        occupied = np.asarray(occupied, dtype=bool)
        if occupied.ndim != 2 or not occupied.size:
            raise ValueError(f'map: expected a non-empty 2-D grid, got shape {occupied.shape}')
        if not (np.isfinite(resolution) and resolution > 0):
            raise ValueError(f'map.resolution: must be finite and > 0, got {resolution}')
        origin = np.asarray(origin, dtype=float)
        if origin.shape != (2,) or not np.all(np.isfinite(origin)):
            raise ValueError(f'map.origin: expected 2 finite numbers, got {origin}')
        split = max(1, int(np.ceil(resolution / fine - 1e-9)))
        split = max(1, min(split, int(np.sqrt(MAX_FINE_CELLS / occupied.size))))
        self.map_resolution = float(resolution)
        self.resolution = float(resolution) / split           # of the field's sub-cells
        pad = int(np.ceil(pad / self.resolution))
        grid = np.pad(np.kron(occupied, np.ones((split, split), dtype=bool)), pad)
        self.map_origin = origin                              # lower-left of the map
        self.origin = origin - pad * self.resolution          # lower-left of the padded grid
        self.occupied = occupied
        self.any = bool(occupied.any())
        dist = np.sqrt(squared_distances(grid))              # inf everywhere with no cell
        self.field = dist * self.resolution - 0.5 * self.resolution     # (R', C') [m]

    @classmethod
    def from_grid_map(cls, grid_map):
        """From a scenario's core.sim.scenario.GridMap (None gives None)."""
        return None if grid_map is None else cls(grid_map.occupied, grid_map.resolution,
                                                 grid_map.origin)

    @cached_property
    def boxes(self):
        """(B, 4) occupied squares x0, y0, x1, y1 [m] (for the guidance's static world)."""
        return cell_boxes(self.occupied, self.map_resolution, self.map_origin)

    def _cells(self, points):
        """Fractional (row, col) of points (..., 2) in cell-centre coordinates, clamped."""
        p = np.asarray(points, dtype=float)
        col = (p[..., 0] - self.origin[0]) / self.resolution - 0.5
        row = (p[..., 1] - self.origin[1]) / self.resolution - 0.5
        rows, cols = self.field.shape
        return np.clip(row, 0, rows - 1.000001), np.clip(col, 0, cols - 1.000001)

    def clearance(self, points):
        """(..., 2) points -> (...,) distance to the nearest occupied cell [m]."""
        if not self.any:
            return np.full(np.shape(points)[:-1], np.inf)
        p = np.asarray(points, dtype=float)
        flat = np.ascontiguousarray(p.reshape(-1, 2))
        return bilinear_at(flat, self.field, float(self.origin[0]), float(self.origin[1]),
                           self.resolution).reshape(p.shape[:-1])

    def gradient(self, points):
        """(..., 2) points -> (..., 2) gradient of :meth:`clearance` (of the bilinear
        interpolant, exact inside a cell) [m/m]."""
        if not self.any:
            return np.zeros(np.shape(points))
        row, col = self._cells(points)
        r0, c0 = row.astype(int), col.astype(int)
        fr, fc = row - r0, col - c0
        f = self.field
        dx = (1 - fr) * (f[r0, c0 + 1] - f[r0, c0]) + fr * (f[r0 + 1, c0 + 1] - f[r0 + 1, c0])
        dy = (1 - fc) * (f[r0 + 1, c0] - f[r0, c0]) + fc * (f[r0 + 1, c0 + 1] - f[r0, c0 + 1])
        return np.stack([dx, dy], axis=-1) / self.resolution


class WallUnion:
    """Several walls (MapFields) as one: the clearance is the least of theirs, its gradient
    that of the nearest, the occupied squares all of theirs (of different sizes)."""

    def __init__(self, fields):
        self.fields = list(fields)
        self.any = any(f.any for f in self.fields)

    @cached_property
    def boxes(self):
        return np.vstack([f.boxes for f in self.fields])

    def clearance(self, points):
        return np.min([f.clearance(points) for f in self.fields], axis=0)

    def gradient(self, points):
        c = np.array([f.clearance(points) for f in self.fields])           # (F, ...)
        g = np.array([f.gradient(points) for f in self.fields])            # (F, ..., 2)
        return np.take_along_axis(g, np.argmin(c, axis=0)[None, ..., None], axis=0)[0]


def combine(*fields):
    """The walls of every field given that is not None, as one (None if none)."""
    fields = [f for f in fields if f is not None]
    return None if not fields else fields[0] if len(fields) == 1 else WallUnion(fields)
