"""Shortest paths through the static world: discs and occupied map cells, inflated by the
robot radius. Used for the benchmark's optimal path length and for global guidance.

The free space is rasterised on a fine grid (clearance at every cell centre, vectorised),
searched with Dijkstra from the goal over 16-connected cells (scipy.sparse.csgraph), which
gives the cost-to-go of every cell (:class:`CostToGo`) and, shortened by string pulling
against the exact clearance, a path whose length comes within about one cell of the true
shortest path.
"""
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra
from scipy.spatial import cKDTree

from ..base.geometry import box_clearance
from ..base.kernels import cost_to_go_at, segments_clear

DETOUR = 0.5
"""How far beyond start and goal the search box reaches first, as a fraction of their
distance; if the goal cannot be reached in it, the search covers the whole world."""
PULL_REACH = 400
"""String pulling looks at most this many cells ahead (bounded work on long paths; the
elastic band straightens what is left)."""
MAX_CELLS = 200_000
"""Largest search grid; beyond it the cells grow."""
CHUNK = 20_000
"""Points whose clearance is computed at once (bounded temporaries)."""
NARROW_COST = 2.0
"""Extra cost per metre [-] of a path through cells with less than the preferred
clearance (a costmap's inflation: such cells are used where the detour round them is
longer, so the path and the cost-to-go agree on where the robot should pass)."""
NEAREST = 8
"""Discs looked at first for a point's clearance: those of the nearest centres."""
TRACE_DISCS = 256
"""Most discs the compiled visibility check takes (beyond, the tree-based one serves)."""


@dataclass(frozen=True)
class StaticWorld:
    """Static obstacles. centers: (M, 2) [m]; radii: (M,) [m]; boxes: (B, 4) squares
    x0, y0, x1, y1 [m] of equal size (occupied map cells); walls: optionally the same cells
    as a core.guidance.map_field.MapField, whose distance transform then gives their clearance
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
        for lo in range(0, len(flat), CHUNK):        # bounded (chunk, k) temporaries
            p = flat[lo:lo + CHUNK]
            if len(self.centers):
                out[lo:lo + len(p)] = self._disc_clearance(p)
            if len(self.boxes):
                boxes = self.walls.clearance(p) if self.walls is not None \
                    else self._box_clearance(p)
                out[lo:lo + len(p)] = np.minimum(out[lo:lo + len(p)], boxes)
        return out.reshape(pts.shape[:-1])

    @cached_property
    def _disc_tree(self):
        return cKDTree(self.centers)

    def _disc_clearance(self, p):
        """(P, 2) -> (P,) to the nearest disc surface, from the discs of the NEAREST nearest
        centres; exact, as the points where a farther disc could be nearer (its centre is
        no nearer than the last of those, its radius at most the largest) are checked
        against every disc."""
        k = min(NEAREST, len(self.centers))
        d, idx = self._disc_tree.query(p, k=k)
        d, idx = d.reshape(len(p), k), idx.reshape(len(p), k)
        out = (d - self.radii[idx]).min(axis=1)
        if k < len(self.centers):
            doubt = np.flatnonzero(d[:, -1] - self.radii.max() < out)
            step = max(1, CHUNK * NEAREST // len(self.centers))
            for lo in range(0, len(doubt), step):
                rows = doubt[lo:lo + step]
                out[rows] = (np.hypot(p[rows, None, 0] - self.centers[:, 0],
                                      p[rows, None, 1] - self.centers[:, 1])
                             - self.radii).min(axis=1)
        return out

    @cached_property
    def _box_tree(self):
        return cKDTree(0.5 * (self.boxes[:, :2] + self.boxes[:, 2:]))

    def _box_clearance(self, p):
        k = min(9, len(self.boxes))   # the nearest square is among the nearest few centres
        _, idx = self._box_tree.query(p, k=k)
        return box_clearance(p[:, None, :], self.boxes[idx.reshape(len(p), k)]).min(axis=1)

    def clearance_grid(self, lo, hi, resolution):
        """(H, W) clearance [m] at the centres of the cells of ``resolution`` [m] over the
        box lo (2,) .. hi (2,) [m]; cell (i, j) is centred at lo + (j + 0.5, i + 0.5) res."""
        nx = max(1, int(np.ceil((hi[0] - lo[0]) / resolution)))
        ny = max(1, int(np.ceil((hi[1] - lo[1]) / resolution)))
        xs = lo[0] + (np.arange(nx) + 0.5) * resolution
        ys = lo[1] + (np.arange(ny) + 0.5) * resolution
        gx, gy = np.meshgrid(xs, ys)
        return self.clearance(np.stack([gx, gy], axis=-1))

    def _trace(self, a, b, inflate, step):
        """:meth:`visible` compiled (core.base.kernels.segments_clear), or None where it does
        not apply: walls given as squares only, several wall fields, or more than
        TRACE_DISCS discs within ``inflate`` of the box round the segments (those farther
        cannot block any of them, so they are left out)."""
        if len(self.boxes) and not hasattr(self.walls, 'field'):
            return None
        lo, hi = np.minimum(a.min(axis=0), b.min(axis=0)), np.maximum(a.max(axis=0),
                                                                    b.max(axis=0))
        gap = np.hypot(*np.maximum(np.maximum(lo - self.centers, self.centers - hi), 0.0).T)
        near = np.flatnonzero(gap - self.radii < inflate)
        if len(near) > TRACE_DISCS:
            return None
        walls = self.walls if len(self.boxes) and self.walls.any else None
        grid = np.zeros((0, 0)) if walls is None else walls.field
        x0, y0 = (0.0, 0.0) if walls is None else (float(v) for v in walls.origin)
        return segments_clear(np.ascontiguousarray(a), np.ascontiguousarray(b), inflate,
                              step, np.ascontiguousarray(self.centers[near]),
                              np.ascontiguousarray(self.radii[near]), grid, x0, y0,
                              1.0 if walls is None else walls.resolution)

    def visible(self, a, b, inflate, step):
        """True where the straight segments a (N, 2) -> b (N, 2) keep ``inflate`` [m] of
        clearance, checked at least every ``step`` [m] along them. Sphere tracing: the
        clearance changes by at most the distance moved, so from a point of clearance c the
        next c - inflate of the segment is clear, and the march jumps that far (open space
        takes a few steps, not length / step)."""
        a, b = np.atleast_2d(np.asarray(a, float)), np.atleast_2d(np.asarray(b, float))
        traced = self._trace(a, b, float(inflate), float(step))
        if traced is not None:
            return traced
        length = np.hypot(*(b - a).T)
        at = np.zeros(len(a))                        # distance marched along each [m]
        ok = np.ones(len(a), dtype=bool)
        live = np.arange(len(a))
        while live.size:
            f = np.minimum(at[live] / np.maximum(length[live], 1e-12), 1.0)[:, None]
            c = self.clearance(a[live] + f * (b[live] - a[live]))
            blocked = c < inflate
            ok[live[blocked]] = False
            done = blocked | (at[live] >= length[live])
            at[live] = np.minimum(at[live] + np.maximum(c - inflate, step), length[live])
            live = live[~done]
        return ok


@dataclass(frozen=True)
class CostToGo:
    """Geodesic distance to the goal through the free cells of a grid (a navigation function
    without local minima): distance (H, W) [m] per cell, inf where the robot does not fit;
    cells of ``resolution`` [m] with (0, 0) centred at lo + resolution / 2; ``goal`` (2,)."""

    distance: np.ndarray
    lo: np.ndarray
    resolution: float
    goal: np.ndarray

    def __call__(self, points):
        """(..., 2) [m] -> (...,) [m]: over the 3 x 3 cells around each point, the least of
        the cell's distance plus the straight line to its centre (continuous, exact on free
        cell centres). Points with no free cell around them get the largest distance of the
        grid plus their straight distance to the goal, more than any reachable point."""
        pts = np.asarray(points, dtype=float)
        flat = np.ascontiguousarray(pts.reshape(-1, 2))
        best = cost_to_go_at(flat, np.ascontiguousarray(self.distance), float(self.lo[0]),
                             float(self.lo[1]), float(self.resolution))
        stuck = ~np.isfinite(best)
        if stuck.any():
            top = self.distance[np.isfinite(self.distance)].max(initial=0.0)
            best[stuck] = top + np.hypot(*(flat[stuck] - self.goal).T)
        return best.reshape(pts.shape[:-1])


_MOVES = [((1, 0), []), ((0, 1), []), ((1, 1), [(1, 0), (0, 1)]), ((1, -1), [(1, 0), (0, -1)]),
          ((1, 2), [(0, 1), (1, 1)]), ((2, 1), [(1, 0), (1, 1)]), ((2, -1), [(1, 0), (1, -1)]),
          ((1, -2), [(0, -1), (1, -1)])]
"""Grid moves (di, dj) (16-connected with their reverses: within 3 % of the straight
distance) and the cells each passes beside, which must be free too."""


def _search_box(world, start, goal, margin, resolution, detour, window):
    """(lo (2,), hi (2,), resolution, clipped): start, goal and the obstacles plus
    ``margin`` [m], no farther than ``detour`` times their distance beyond start and goal
    (clipped: whether that cut the box) and no farther than ``window`` [m] from the start
    (which may leave the goal outside), cells grown to keep within ``MAX_CELLS``."""
    box = world.bounds()
    ends_lo, ends_hi = np.minimum(start, goal), np.maximum(start, goal)
    pad = max(margin, detour * float(np.hypot(*(goal - start))))
    full_lo, full_hi = np.minimum(ends_lo, box[:2]) - margin, np.maximum(ends_hi, box[2:]) + margin
    full_lo, full_hi = np.maximum(full_lo, start - window), np.minimum(full_hi, start + window)
    lo, hi = np.maximum(full_lo, ends_lo - pad), np.minimum(full_hi, ends_hi + pad)
    clipped = bool(np.any(lo > full_lo) or np.any(hi < full_hi))
    return lo, hi, max(resolution, float(np.sqrt(np.prod(hi - lo) / MAX_CELLS))), clipped


def _dijkstra_from_goal(world, start, goal, inflate, resolution, margin, window, prefer,
                        detour=DETOUR):
    """Dijkstra from the goal over the free cells of the search box (the whole world
    within ``window`` of the start if the goal cannot be reached within ``detour``):
    (CostToGo, predecessors (H * W,) (H * W where the path leaves the box straight for a
    goal beyond it), the start's cell id, cell centres (H * W, 2))."""
    lo, hi, cell_size, clipped = _search_box(world, start, goal, margin, resolution, detour,
                                             window)
    found = _dijkstra_in(world, start, goal, inflate, lo, hi, cell_size, prefer)
    if clipped and not np.isfinite(found[0].distance.flat[found[2]]):
        lo, hi, cell_size, _ = _search_box(world, start, goal, margin, resolution, np.inf,
                                           window)
        found = _dijkstra_in(world, start, goal, inflate, lo, hi, cell_size, prefer)
    return found


def _dijkstra_in(world, start, goal, inflate, lo, hi, resolution, prefer):
    """:func:`_dijkstra_from_goal` over the box lo (2,) .. hi (2,) [m]. A goal outside the
    box is reached from the free cells of the box's border, straight on from there (the
    world beyond taken as free: the window of a local planner). A step into or out of a
    cell with less clearance than ``prefer`` [m] costs ``1 + NARROW_COST`` times its
    length."""
    clear = world.clearance_grid(lo, hi, resolution)
    free = clear >= inflate
    ny, nx = free.shape
    i, j = np.divmod(np.arange(free.size, dtype=np.int32), nx)
    centres = np.stack([lo[0] + (j + 0.5) * resolution, lo[1] + (i + 0.5) * resolution], 1)
    inside = bool(np.all(goal >= lo) and np.all(goal <= hi))
    for end in (start, goal) if inside else (start,):   # a robot in a tight spot may leave
        own = float(world.clearance(end))               # it as it came
        if own < inflate:
            near = np.hypot(*(centres - end).T) <= inflate - own + 2 * resolution
            free |= (near & (clear.ravel() >= own - 1e-9)).reshape(free.shape)

    def cell(p):
        return (min(ny - 1, max(0, int((p[1] - lo[1]) / resolution))),
                min(nx - 1, max(0, int((p[0] - lo[0]) / resolution))))
    s, g = cell(start), cell(goal)
    free[s] = True                               # the endpoints themselves may sit tight
    ids = np.arange(free.size, dtype=np.int32).reshape(free.shape)
    source = free.size                           # the goal, a node of its own
    if inside:
        free[g] = True
        exits, exit_cost = ids[g][None], np.full(1, 1e-9)
    else:
        border = np.zeros(free.shape, bool)
        border[[0, -1], :] = border[:, [0, -1]] = True
        exits = ids[border & free]
        exit_cost = np.hypot(*(centres[exits] - goal).T)
    moves = len(_MOVES)
    neighbour = np.full((ny, nx, 2 * moves), -1, np.int32)    # cell -> cell per move, or -1
    for m, ((di, dj), beside) in enumerate(_MOVES):
        def block(a, b):                         # cells (i + a, j + b) for every valid (i, j)
            i0, j0 = -min(0, di, a), -min(0, dj, b)
            i1, j1 = ny - max(0, di, a), nx - max(0, dj, b)
            return slice(i0 + a, i1 + a), slice(j0 + b, j1 + b)
        ok = free[block(0, 0)] & free[block(di, dj)]
        for a, b in beside:                      # no cutting corners past an occupied cell
            ok &= free[block(a, b)]
        neighbour[(*block(0, 0), m)] = np.where(ok, ids[block(di, dj)], -1)
        neighbour[(*block(di, dj), moves + m)] = np.where(ok, ids[block(0, 0)], -1)
    neighbour = neighbour.reshape(free.size, 2 * moves)
    edge = neighbour >= 0                        # CSR straight from it: rows in cell order
    per_cell = edge.sum(axis=1)
    count = int(per_cell.sum())
    data = np.empty(count + len(exits))
    data[:count] = np.broadcast_to(np.array([resolution * np.hypot(di, dj)
                                             for (di, dj), _ in _MOVES] * 2), edge.shape)[edge]
    data[count:] = exit_cost
    indices = np.concatenate([neighbour[edge], exits])   # int32, as the cell ids
    del neighbour, edge
    narrow = (clear < prefer).ravel()
    if narrow.any():
        near = narrow[indices[:count]]
        near |= np.repeat(narrow, per_cell)
        data[:count][near] *= 1.0 + NARROW_COST
    indptr = np.zeros(source + 2, np.int64)
    np.cumsum(per_cell, out=indptr[1:-1])
    indptr[-1] = len(indices)
    graph = csr_matrix((data, indices, indptr), shape=(source + 1, source + 1))
    dist, pred = dijkstra(graph, indices=source, return_predecessors=True)
    return CostToGo(dist[:source].reshape(ny, nx), lo, resolution, np.asarray(goal, float)), \
        pred[:source], ids[s], centres


def route(world, start, goal, inflate, resolution=0.05, margin=1.0, iterations=300,
          window=np.inf, prefer=0.0):
    """(path, length, field) for a disc of radius ``inflate`` [m] from start (2,) to goal
    (2,): the :class:`CostToGo` over the search box, and from it the shortest path
    (waypoints (P, 2) from start to goal, string-pulled and tightened, at most
    ``iterations`` times: :func:`_tighten`) and its length [m]; (None, inf, field) if the
    goal cannot be reached; (the straight path, its length, None) without a search when
    start and goal see each other. The search box covers start, goal and the obstacles plus
    ``margin`` [m], but reaches no farther than ``DETOUR`` times the start-goal distance
    beyond the two unless the goal cannot be reached so, and its cells grow where it would
    hold more than ``MAX_CELLS`` (so a far goal or a wide world cost bounded time); nor
    farther than ``window`` [m] from the start: a goal beyond is reached through the
    window's border, the path going on straight from where it leaves the window. Cells
    closer than ``prefer`` [m] to an obstacle cost more (``NARROW_COST``); the path is
    string-pulled keeping ``prefer`` where it can."""
    start, goal = np.asarray(start, dtype=float), np.asarray(goal, dtype=float)
    if world.visible(start, goal, max(inflate, prefer), resolution / 2)[0]:
        return np.array([start, goal]), float(np.hypot(*(goal - start))), None
    field, pred, s, centres = _dijkstra_from_goal(world, start, goal, inflate, resolution,
                                                  margin, window, prefer)
    if not np.isfinite(field.distance.flat[s]):
        return None, np.inf, field
    chain = [s]
    while 0 <= pred[chain[-1]] < len(centres):   # towards the goal, or the window's exit
        chain.append(pred[chain[-1]])
    cells = centres[chain + [chain[-1]]]         # start ... goal, two points at least
    cells[0] = start
    leaves = np.hypot(*(cells[-1] - goal)) > field.resolution   # the window, for the goal
    if not leaves:
        cells[-1] = goal
    path, length = _pull(world, cells, max(inflate, prefer), field.resolution, iterations)
    if leaves:                                   # on straight from where it leaves
        path, length = np.vstack([path, goal]), length + float(np.hypot(*(path[-1] - goal)))
    return path, length, field


def shortest_path(world, start, goal, inflate, resolution=0.05, margin=1.0, iterations=300):
    """:func:`route`'s (path, length)."""
    return route(world, start, goal, inflate, resolution, margin, iterations)[:2]


def _pull(world, path, inflate, resolution, iterations):
    """String pulling: from each waypoint jump to the farthest later one in sight; then
    tighten the string (:func:`_tighten`)."""
    out, i = [path[0]], 0
    while i < len(path) - 1:
        later = path[i + 1:i + 1 + PULL_REACH]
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
