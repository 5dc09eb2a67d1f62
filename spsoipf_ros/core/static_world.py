"""Shortest paths through the static world: discs and occupied map cells, inflated by the
robot radius. Used for the benchmark's optimal path length and for global guidance.

The free space is rasterised on a fine grid (clearance at every cell centre, vectorised),
searched with Dijkstra over 8-connected cells (scipy.sparse.csgraph), and the cell path is
shortened by string pulling against the exact clearance, so its length comes within about
one cell of the true shortest path.
"""
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra
from scipy.spatial import cKDTree

from .world import box_clearance

_NEIGHBOURS = [(1, 0), (0, 1), (1, 1), (1, -1)]   # the other four are their reverses
DETOUR = 0.5
"""How far beyond start and goal the search box reaches, as a fraction of their distance."""
MAX_CELLS = 200_000
"""Largest search grid; beyond it the cells grow."""


@dataclass(frozen=True)
class StaticWorld:
    """Static obstacles. centers: (M, 2) [m]; radii: (M,) [m]; boxes: (B, 4) squares
    x0, y0, x1, y1 [m] of equal size (occupied map cells); walls: optionally the same cells
    as a core.map_field.MapField, whose distance transform then gives their clearance
    (within half a cell, in O(1) per point: for planning on line) instead of the exact
    distance to the squares."""

    centers: np.ndarray
    radii: np.ndarray
    boxes: np.ndarray
    walls: object = None

    @classmethod
    def from_scenario(cls, scn):
        """The obstacles of a scenario that never move, and its map cells."""
        still = [o for o in scn.obstacles if not o.moving]
        boxes = np.array(scn.map.cell_boxes(), dtype=float).reshape(-1, 4) \
            if scn.map is not None else np.zeros((0, 4))
        return cls(np.array([o.center for o in still], dtype=float).reshape(-1, 2),
                   np.array([o.radius for o in still], dtype=float), boxes)

    def bounds(self):
        """(4,) x0, y0, x1, y1 around every obstacle [m] (empty world: a unit box at 0)."""
        lo = [self.centers - self.radii[:, None], self.boxes[:, :2]]
        hi = [self.centers + self.radii[:, None], self.boxes[:, 2:]]
        lo, hi = np.vstack(lo), np.vstack(hi)
        if not len(lo):
            return np.array([0.0, 0.0, 1.0, 1.0])
        return np.concatenate([lo.min(axis=0), hi.max(axis=0)])

    def clearance(self, points):
        """(..., 2) points -> (...,) distance to the nearest obstacle surface [m] (negative
        inside a disc, 0 inside a box; inf with no obstacles)."""
        pts = np.asarray(points, dtype=float)
        flat = pts.reshape(-1, 2)
        out = np.full(len(flat), np.inf)
        for lo in range(0, len(flat), 20000):                # bounded (chunk, M) temporaries
            p = flat[lo:lo + 20000]
            if len(self.centers):
                d = np.hypot(p[:, None, 0] - self.centers[:, 0],
                             p[:, None, 1] - self.centers[:, 1])
                out[lo:lo + len(p)] = (d - self.radii).min(axis=1)
            if len(self.boxes):
                boxes = self.walls.clearance(p) if self.walls is not None \
                    else self._box_clearance(p)
                out[lo:lo + len(p)] = np.minimum(out[lo:lo + len(p)], boxes)
        return out.reshape(pts.shape[:-1])

    @cached_property
    def _box_tree(self):
        return cKDTree(0.5 * (self.boxes[:, :2] + self.boxes[:, 2:]))

    def _box_clearance(self, p):
        k = min(9, len(self.boxes))   # the nearest square is among the nearest few centres
        _, idx = self._box_tree.query(p, k=k)
        return box_clearance(p[:, None, :], self.boxes[idx.reshape(len(p), k)]).min(axis=1)

    def free_grid(self, lo, hi, resolution, inflate):
        """Boolean grid (H, W) of cells whose centre keeps ``inflate`` [m] of clearance, over
        the box lo (2,) .. hi (2,) [m]; cell (i, j) is centred at lo + (j + 0.5, i + 0.5) res."""
        nx = max(1, int(np.ceil((hi[0] - lo[0]) / resolution)))
        ny = max(1, int(np.ceil((hi[1] - lo[1]) / resolution)))
        xs = lo[0] + (np.arange(nx) + 0.5) * resolution
        ys = lo[1] + (np.arange(ny) + 0.5) * resolution
        gx, gy = np.meshgrid(xs, ys)
        return self.clearance(np.stack([gx, gy], axis=-1)) >= inflate

    def visible(self, a, b, inflate, step):
        """True where the straight segments a (N, 2) -> b (N, 2) keep ``inflate`` [m] of
        clearance, checked every ``step`` [m] along them."""
        a, b = np.atleast_2d(a), np.atleast_2d(b)
        n = max(2, int(np.ceil(np.max(np.hypot(*(b - a).T), initial=0.0) / step)) + 1)
        t = np.linspace(0.0, 1.0, n)[None, :, None]
        pts = a[:, None, :] + t * (b - a)[:, None, :]
        return (self.clearance(pts) >= inflate).all(axis=1)


def shortest_path(world, start, goal, inflate, resolution=0.05, margin=1.0, iterations=300):
    """Shortest collision-free path for a disc of radius ``inflate`` from start (2,) to goal
    (2,) [m]: (waypoints (P, 2) from start to goal, length [m]); (None, inf) if there is
    none. The search box covers start, goal and the obstacles plus ``margin`` [m], but
    reaches no farther than ``DETOUR`` times the start-goal distance beyond the two, and
    its cells grow where it would hold more than ``MAX_CELLS`` (so a far goal or a wide
    world cost bounded time);
    ``iterations`` bounds the final tightening (:func:`_tighten`)."""
    start, goal = np.asarray(start, dtype=float), np.asarray(goal, dtype=float)
    if world.visible(start, goal, inflate, resolution / 2)[0]:
        return np.array([start, goal]), float(np.hypot(*(goal - start)))
    box = world.bounds()
    ends_lo, ends_hi = np.minimum(start, goal), np.maximum(start, goal)
    pad = max(margin, DETOUR * float(np.hypot(*(goal - start))))
    lo = np.maximum(np.minimum(ends_lo, box[:2]) - margin, ends_lo - pad)
    hi = np.minimum(np.maximum(ends_hi, box[2:]) + margin, ends_hi + pad)
    resolution = max(resolution, float(np.sqrt(np.prod(hi - lo) / MAX_CELLS)))
    free = world.free_grid(lo, hi, resolution, inflate)
    ny, nx = free.shape
    cell = lambda p: (min(ny - 1, max(0, int((p[1] - lo[1]) / resolution))),   # noqa: E731
                      min(nx - 1, max(0, int((p[0] - lo[0]) / resolution))))
    s, g = cell(start), cell(goal)
    free[s] = free[g] = True                     # the endpoints themselves may sit tight
    ids = np.arange(free.size).reshape(free.shape)
    rows, cols, costs = [], [], []
    for di, dj in _NEIGHBOURS:
        a = free[max(0, -di):ny - max(0, di), max(0, -dj):nx - max(0, dj)]
        b = free[max(0, di):ny + min(0, di) or None, max(0, dj):nx + min(0, dj) or None]
        ok = a & b
        if di and dj:                            # no cutting corners past an occupied cell
            ok &= free[max(0, di):ny + min(0, di) or None, max(0, -dj):nx - max(0, dj)]
            ok &= free[max(0, -di):ny - max(0, di), max(0, dj):nx + min(0, dj) or None]
        ia = ids[max(0, -di):ny - max(0, di), max(0, -dj):nx - max(0, dj)][ok]
        ib = ids[max(0, di):ny + min(0, di) or None, max(0, dj):nx + min(0, dj) or None][ok]
        rows += [ia, ib]
        cols += [ib, ia]
        costs += [np.full(2 * ia.size, resolution * np.hypot(di, dj))]
    graph = coo_matrix((np.concatenate(costs), (np.concatenate(rows), np.concatenate(cols))),
                       shape=(free.size, free.size)).tocsr()
    dist, pred = dijkstra(graph, indices=ids[s], return_predecessors=True)
    if not np.isfinite(dist[ids[g]]):
        return None, np.inf
    chain = [ids[g]]
    while chain[-1] != ids[s]:
        chain.append(pred[chain[-1]])
    i, j = np.divmod(np.array(chain[::-1]), nx)
    cells = np.stack([lo[0] + (j + 0.5) * resolution, lo[1] + (i + 0.5) * resolution], axis=1)
    cells[0], cells[-1] = start, goal
    return _pull(world, cells, inflate, resolution, iterations)


def _pull(world, path, inflate, resolution, iterations):
    """String pulling: from each waypoint jump to the farthest later one in sight; then
    tighten the string (:func:`_tighten`)."""
    out, i = [path[0]], 0
    while i < len(path) - 1:
        later = path[i + 1:]
        seen = world.visible(np.repeat(path[i][None], len(later), axis=0), later, inflate,
                             resolution / 2)
        seen[0] = True                           # the next cell is always reachable
        i += 1 + int(np.flatnonzero(seen)[-1])
        out.append(path[i])
    return _tighten(world, np.array(out), inflate, resolution, iterations)


def _tighten(world, corners, inflate, resolution, iterations):
    """Elastic band: resample the polyline every ~2 cells and move each inner point towards
    the midpoint of its neighbours as far as it keeps ``inflate`` of clearance (the largest
    of steps 1, 1/2, 1/4, 1/8), so polygon corners round off along the obstacles' surfaces.
    Returns (points (P, 2), length [m])."""
    seg = np.diff(corners, axis=0)
    counts = np.maximum(1, np.ceil(np.hypot(*seg.T) / (2 * resolution)).astype(int))
    pts = np.vstack([corners[:-1].repeat(counts, axis=0)
                     + seg.repeat(counts, axis=0)
                     * np.concatenate([np.arange(c) / c for c in counts])[:, None],
                     corners[-1:]])
    for _ in range(iterations):
        moved = np.zeros(len(pts) - 2, dtype=bool)
        pull = 0.5 * (pts[:-2] + pts[2:]) - pts[1:-1]
        for frac in (1.0, 0.5, 0.25, 0.125):
            trial = pts[1:-1] + frac * pull
            ok = ~moved & (world.clearance(trial) >= inflate)
            pts[1:-1][ok] = trial[ok]
            moved |= ok
        if np.abs(pull).max(initial=0.0) < 1e-4:
            break
    return pts, float(np.hypot(*np.diff(pts, axis=0).T).sum())
