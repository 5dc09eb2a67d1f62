"""A rolling occupancy grid round the robot, in the odometry frame, from laser returns.

Two layers of log-odds per cell: structure (the returns that are no circle) and objects
(the returns of circles whose track does not move: a pillar, a box, a standing person are
held as cells too, exactly as they are shaped, not only as a disc; a track that moves
stops marking them and its cells clear as a wall's would). Only structure tells the
segmentation what a wall is, so a standing person never turns into one. Per layer: a
return adds ``hit``, a beam passing through a cell adds ``miss``
(negative), both clamped to [``low``, ``high``]; a cell is occupied at ``occupied`` or
more (one hit by default, so a wall seen once is a wall at once; two passes clear it), and
certainly occupied at ``certain`` or more (seen in two scans at least). The
grid is ``size`` [m] square in cells of ``resolution`` [m]; when the robot comes within a
quarter of the size of its edge, it is re-centred on the robot by whole cells, and what
leaves it is forgotten (the world beyond counts as free, as a map's unknown cells do).
Free space is found cell by cell, all at once: a cell is passed by the beam nearest its
bearing when its centre lies more than a cell in front of that beam's return (any
distance for a beam that saw nothing), which costs the same whatever the beams' ranges.
The clearance field is at the grid's own resolution (within half a cell, as the returns
themselves are).
"""
import math
from dataclasses import dataclass

import numpy as np

from ..base.compiled import jit
from ..guidance.map_field import MapField

FIELD_PAD = 1.0
"""Free border [m] round the grid in its clearance field (beyond the grid nothing is
known; the field only needs to grow correctly just outside it)."""


ATAN = (0.9999993329, -0.3332985605, 0.1994653599, -0.1390853351, 0.0964200441,
        -0.0559098861, 0.0218612288, -0.0040540580)
"""Coefficients of atan z on [0, 1] as an odd polynomial, z times the series in z^2
(Abramowitz & Stegun, Handbook of Mathematical Functions, 4.4.49: error within 2e-8)."""


@jit
def bearing(y, x):
    """atan2(y, x) [rad] to within 1e-7 (ATAN; five times faster than libm's here)."""
    ax, ay = abs(x), abs(y)
    big = max(ax, ay)
    if big == 0.0:
        return 0.0
    z = min(ax, ay) / big
    z2 = z * z
    a0, a1, a2, a3, a4, a5, a6, a7 = ATAN
    p = z * (a0 + z2 * (a1 + z2 * (a2 + z2 * (a3 + z2 * (a4 + z2 * (a5 + z2 * (
        a6 + z2 * a7)))))))
    if ay > ax:
        p = 0.5 * math.pi - p
    if x < 0.0:
        p = math.pi - p
    return -p if y < 0.0 else p


@jit
def nearest_beam(x, y, angle_min, angle_increment, n_beams):
    """Index of the beam nearest the bearing of (x, y) [m] from the laser (beam i at
    angle_min + i * angle_increment [rad]; the first beam's half spacing before
    angle_min is its own too), -1 where no beam is within half a spacing (the blind side
    of a laser that does not see all round)."""
    turn = 2.0 * math.pi
    a = bearing(y, x) - angle_min
    while a < 0.0:
        a += turn
    while a >= turn:
        a -= turn
    beam = int(a / angle_increment + 0.5)
    if beam < n_beams:
        return beam
    return 0 if turn - a <= 0.5 * angle_increment else -1


@jit
def pass_beams(layers, hit, x0, y0, resolution, angle_min, angle_increment, reach2, miss,
               low):
    """Add ``miss`` (clamped at ``low``) to every layer of ``layers`` (L, R, C) float32
    log-odds, in place, at the cells a scan's beams passed and ``hit`` (R, C) bool does not
    hold: a cell is passed by the beam nearest its bearing (:func:`nearest_beam`) when its
    centre's squared distance from the laser is below that beam's ``reach2`` (N,) [m^2]
    (negative: never). The centre of cell (0, 0) lies at (x0, y0) [m] from the laser,
    cells ``resolution`` [m] apart (row = y).

    Along a row the bearing turns one way, so each cell's beam is found from the last
    one's by stepping over the beams' borders (border j, between beams j - 1 and j, at
    angle_min + (j - 0.5) angle_increment: which side of it a cell lies on is the sign of
    a cross product), not by an arctangent per cell, and so is a blind side narrower than
    half a turn; where the row passes so near the laser that one cell's step turns the
    bearing by nearly half a turn, or the last cell was blind on a wider blind side, the
    arctangent is taken."""
    n_beams = reach2.shape[0]
    farthest = reach2.max()
    border = angle_min + (np.arange(n_beams + 1) - 0.5) * angle_increment
    bx, by = np.cos(border), np.sin(border)
    near = resolution * math.tan(min(angle_increment, 1.0))
    narrow_blind = n_beams * angle_increment > math.pi    # the blind side, under a half turn
    for r in range(hit.shape[0]):
        y = y0 + r * resolution
        walk = abs(y) > near
        beam = -2                              # -2: not known, -1: blind
        for c in range(hit.shape[1]):
            x = x0 + c * resolution
            d2 = x * x + y * y
            if hit[r, c] or not d2 < farthest:
                continue
            if beam == -1 and walk and narrow_blind and by[0] * x - bx[0] * y > 0.0 \
                    and bx[n_beams] * y - by[n_beams] * x > 0.0:
                continue               # still blind: past the last border, before the first
            if beam < 0 or not walk:
                beam = nearest_beam(x, y, angle_min, angle_increment, n_beams)
            else:
                while beam >= 0 and bx[beam] * y - by[beam] * x < 0.0:
                    beam -= 1                  # clockwise of the beam's lower border
                while 0 <= beam < n_beams and bx[beam + 1] * y - by[beam + 1] * x >= 0.0:
                    beam += 1                  # on or past its upper border
                if not 0 <= beam < n_beams:
                    beam = nearest_beam(x, y, angle_min, angle_increment, n_beams)
            if beam < 0 or not d2 < reach2[beam]:
                continue
            for k in range(layers.shape[0]):
                v = layers[k, r, c] + miss
                layers[k, r, c] = v if v > low else low


@dataclass(frozen=True)
class LocalMapConfig:
    size: float = 12.0
    resolution: float = 0.05
    hit: float = 0.85
    miss: float = -0.4
    low: float = -2.0
    high: float = 3.5
    occupied: float = 0.85
    certain: float = 1.7


class LocalMap:
    def __init__(self, cfg=LocalMapConfig()):
        if not (cfg.resolution > 0 and cfg.size >= 4 * cfg.resolution):
            raise ValueError(f'local map: size {cfg.size} m and resolution '
                             f'{cfg.resolution} m must be > 0, the size 4 cells at least')
        self.cfg = cfg
        self.cells = int(round(cfg.size / cfg.resolution))
        self.origin = None               # (2,) lower-left corner [m]
        self.layers = np.zeros((2, self.cells, self.cells), np.float32)
        # log-odds of structure and of circles not moving, row 0 = lowest y
        self.now = np.zeros(self.layers.shape[1:], bool)   # moving circles' cells, this scan
        self.version = 0                 # bumped whenever the occupied set may change
        self._field = None               # (version, MapField or None)
        self._occupied = None            # occupancy() after the last scan

    @property
    def logodds(self):
        """(R, C) float32 log-odds of structure."""
        return self.layers[0]

    @property
    def objects(self):
        """(R, C) float32 log-odds of circles that do not move."""
        return self.layers[1]

    def clear(self):
        self.origin = None
        self.layers[:] = 0.0
        self.now[:] = False
        self.version += 1

    def follow(self, position):
        """Keep ``position`` (2,) [m] (the robot) away from the grid's edges."""
        res, n = self.cfg.resolution, self.cells
        centre = np.floor(np.asarray(position, dtype=float) / res) * res - n // 2 * res
        if self.origin is None:
            self.origin = centre
            return
        offset = np.asarray(position) - self.origin
        if np.all((offset > n * res / 4) & (offset < 3 * n * res / 4)):
            return
        shift = np.round((centre - self.origin) / res).astype(int)         # (cols, rows)
        dc, dr = shift
        src_r = slice(max(dr, 0), n + min(dr, 0))
        dst_r = slice(max(-dr, 0), n + min(-dr, 0))
        src_c = slice(max(dc, 0), n + min(dc, 0))
        dst_c = slice(max(-dc, 0), n + min(-dc, 0))
        for name in ('layers', 'now'):
            grid = np.zeros_like(getattr(self, name))
            grid[..., dst_r, dst_c] = getattr(self, name)[..., src_r, src_c]
            setattr(self, name, grid)
        self.origin = self.origin + shift * res
        self.version += 1

    def cell_of(self, points):
        """(..., 2) points -> ((...,) row, (...,) col, (...,) bool inside the grid)."""
        p = (np.asarray(points, dtype=float) - self.origin) / self.cfg.resolution
        col, row = np.floor(p[..., 0]).astype(int), np.floor(p[..., 1]).astype(int)
        inside = (row >= 0) & (row < self.cells) & (col >= 0) & (col < self.cells)
        return row, col, inside

    def certain(self):
        """(R, C) bool: cells certainly occupied by structure (not by circles), or next to
        one (a wall's returns scatter over the cells beside its own by range noise)."""
        c = self.logodds >= self.cfg.certain
        out = c.copy()
        out[1:] |= c[:-1]
        out[:-1] |= c[1:]
        wide = out.copy()
        wide[:, 1:] |= out[:, :-1]
        wide[:, :-1] |= out[:, 1:]
        return wide

    def lookup(self, grid, points):
        """(K, 2) points -> (K,) the bool ``grid`` (R, C) at their cells (False outside)."""
        if self.origin is None:
            return np.zeros(len(points), bool)
        row, col, inside = self.cell_of(points)
        out = np.zeros(len(points), bool)
        out[inside] = grid[row[inside], col[inside]]
        return out

    def integrate(self, origin, angle_min, angle_increment, ranges, marks, objects=None,
                  now=None):
        """One scan seen from the laser at ``origin`` (2,) [m]: N beams at world angles
        ``angle_min + i * angle_increment`` [rad] reaching ``ranges`` (N,) [m] (inf: saw
        nothing; 0: no reading), their end points marked occupied where ``marks`` (N,)
        bool (structure) or ``objects`` (N,) bool (circles that do not move: the second
        layer), or ``now`` (N,) bool (moving circles: held for this scan only). The cell
        marked is the one half a cell beyond the end point along its beam: the end point's
        own cell would put every surface a mean half cell (up to a whole one) nearer than
        it is, and narrow every gap by as much; half a cell on, it is as likely to be
        behind as in front, by half a cell at most. A cell is passed when its centre lies
        in front of its nearest beam's return by more than a cell."""
        cfg, n = self.cfg, self.cells
        self.follow(origin)
        ranges = np.asarray(ranges, dtype=float)
        reach = ranges - cfg.resolution
        reach2 = np.where(reach > 0, reach * reach, -1.0)           # squared, inf stays
        hits, hit = [], np.zeros((n, n), bool)
        none = np.zeros(len(ranges), bool)
        ends = np.flatnonzero(np.isfinite(ranges))           # the returns' beams
        a = angle_min + angle_increment * ends
        beyond = ranges[ends] + 0.5 * cfg.resolution
        row, col, inside = self.cell_of(np.column_stack(
            [origin[0] + beyond * np.cos(a), origin[1] + beyond * np.sin(a)]))
        cell = row * n + col
        for which in (marks, none if objects is None else objects, none if now is None
                      else now):
            hits.append(cell[inside & np.asarray(which)[ends]])    # a cell may repeat
            hit.reshape(-1)[hits[-1]] = True
        corner = self.origin + 0.5 * cfg.resolution - np.asarray(origin, dtype=float)
        pass_beams(self.layers, hit, float(corner[0]), float(corner[1]), float(cfg.resolution),
                   float(angle_min), float(angle_increment), reach2, np.float32(cfg.miss),
                   np.float32(cfg.low))
        self.now = np.zeros_like(self.now)
        self.now.reshape(-1)[hits[2]] = True
        for grid, cells in zip((self.logodds.reshape(-1), self.objects.reshape(-1)), hits):
            # one hit per cell and scan: a repeated cell writes the same sum twice
            grid[cells] = np.minimum(grid[cells] + np.float32(cfg.hit), np.float32(cfg.high))
        occupied = self.occupancy()
        if self._occupied is None or not np.array_equal(occupied, self._occupied):
            self.version += 1
        self._occupied = occupied

    def occupancy(self):
        """(R, C) occupied cells of any layer, row 0 at the bottom."""
        return (self.logodds >= self.cfg.occupied) | (self.objects >= self.cfg.occupied) \
            | self.now

    def field(self):
        """The occupied cells as a core.guidance.map_field.MapField (None while empty), rebuilt
        only when they changed."""
        if self._field is None or self._field[0] != self.version:
            occ = self.occupancy()
            self._field = (self.version, MapField(occ, self.cfg.resolution, self.origin,
                                                  fine=self.cfg.resolution, pad=FIELD_PAD)
                           if self.origin is not None and occ.any() else None)
        return self._field[1]
