"""The objective's loops over rollouts and obstacles, compiled (core.base.compiled.jit).

Each is one pass where numpy would take a dozen small array operations of a few
microseconds each; the cost terms (core.method.costs) call them and keep their own names,
weights and switches.
"""
import math

import numpy as np

from .compiled import jit


@jit
def soonest_contact(px, py, t, cx, cy, ux, uy, radii, position_std, velocity_std, gain,
                    extra):
    """(N,) the soonest time s >= 0 [s] after times t (N,) at which an obstacle moving
    from centre (cx, cy) (M,) [m] at constant velocity (ux, uy) (M,) [m/s] comes within
    ``radius + gain * hypot(position_std, t * velocity_std) + extra`` [m] of the point
    (px, py) (N,) [m] standing; inf where none does. Obstacles at rest are skipped."""
    out = np.full(len(px), np.inf)
    for i in range(len(px)):
        for j in range(len(cx)):
            a = ux[j] * ux[j] + uy[j] * uy[j]
            if a == 0.0:
                continue
            dx = cx[j] + t[i] * ux[j] - px[i]
            dy = cy[j] + t[i] * uy[j] - py[i]
            grow = t[i] * velocity_std[j]
            reach = radii[j] + gain * math.sqrt(position_std[j] * position_std[j]
                                                + grow * grow) + extra
            c = dx * dx + dy * dy - reach * reach
            if c <= 0.0:
                out[i] = 0.0
                break
            half_b = dx * ux[j] + dy * uy[j]
            disc = half_b * half_b - a * c
            if half_b < 0.0 and disc >= 0.0:
                out[i] = min(out[i], (-half_b - math.sqrt(disc)) / a)
    return out


@jit
def near_obstacles(x, y, ox, oy, radii, reach):
    """(M,) True for the obstacles whose disc, centre (ox, oy) (K, M) [m] and radius
    radii (K, M) [m] at each of K steps, comes within reach (M,) [m] of the box round
    the N poses (x, y) (N, K) [m] of that step at some step: a lower bound of its
    distance to every pose, so the obstacles left out are farther than reach from all."""
    n, steps = x.shape
    out = np.zeros(ox.shape[1], dtype=np.bool_)
    if n == 0:
        return out
    for k in range(steps):
        x0 = x1 = x[0, k]
        y0 = y1 = y[0, k]
        for i in range(1, n):
            x0, x1 = min(x0, x[i, k]), max(x1, x[i, k])
            y0, y1 = min(y0, y[i, k]), max(y1, y[i, k])
        for j in range(len(out)):
            if not out[j]:
                gx = max(x0 - ox[k, j], ox[k, j] - x1, 0.0)
                gy = max(y0 - oy[k, j], oy[k, j] - y1, 0.0)
                out[j] = math.sqrt(gx * gx + gy * gy) - radii[k, j] <= reach[j]
    return out


@jit
def disc_clearances(x, y, ox, oy, radii):
    """(M, N, K) clearance [m] of the N poses (x, y) (N, K) [m] to M discs of centres
    (ox, oy) (K, M) [m] and radii (K, M) [m] (the robot's radius included) at each step."""
    n, steps = x.shape
    out = np.empty((ox.shape[1], n, steps))
    cx, cy, r = np.ascontiguousarray(ox.T), np.ascontiguousarray(oy.T), \
        np.ascontiguousarray(radii.T)                    # (M, K): steps innermost
    for j in range(ox.shape[1]):
        for i in range(n):
            for k in range(steps):
                dx, dy = x[i, k] - cx[j, k], y[i, k] - cy[j, k]
                out[j, i, k] = math.sqrt(dx * dx + dy * dy) - r[j, k]
    return out


@jit
def repulsion_squares(clearances, speed, base, slope, cap, floor):
    """(N, K) the sum over the M obstacles of eq. 4's squared gap,
    ``max(1 / max(c, floor) - 1 / d0, 0)^2`` (core.method.potentials.influence_gap), with
    clearances c (M, N, K) [m] and d0 = min(base + slope * speed, cap) per obstacle
    (base, slope, cap (M,)) at each rollout step's speed (N, K) [m/s]."""
    m, n, steps = clearances.shape
    out = np.zeros((n, steps))
    for j in range(m):
        for i in range(n):
            for k in range(steps):
                d0 = min(base[j] + slope[j] * speed[i, k], cap[j])
                c = max(clearances[j, i, k], floor)
                if c < d0:                     # within d0: the only ones with a gap
                    gap = 1.0 / c - 1.0 / d0
                    out[i, k] += gap * gap
    return out


@jit
def barrier_cost(clearances, shift, walls, end, margin):
    """(N,) the collision barrier of core.method.costs.barrier: 1 + (K - k) / K for the first
    step k at which the least clearance falls short of ``margin`` [m] (0 if none), plus
    the mean over the K steps of the shortfalls summed over the obstacles and the walls,
    over ``max(margin, 0.01)``; clearances (M, N, K) [m] to the obstacles, each raised by
    shift (M, K) [m]; walls (N, K) [m]; only the steps up to end (N,) count."""
    m, n, steps = clearances.shape
    short = np.zeros((n, steps))
    least = np.full((n, steps), np.inf)
    for j in range(m):                       # obstacle by obstacle: steps innermost
        for i in range(n):
            for k in range(steps):
                c = clearances[j, i, k] + shift[j, k]
                short[i, k] += max(margin - c, 0.0)          # no branch: vectorised
                least[i, k] = min(least[i, k], c)
    out = np.zeros(n)
    for i in range(n):
        first = steps
        total = 0.0
        for k in range(end[i] + 1):
            if walls[i, k] < margin:
                short[i, k] += margin - walls[i, k]
            if min(least[i, k], walls[i, k]) < margin and first == steps:
                first = k
            total += short[i, k]
        if first < steps:
            out[i] = 1.0 + (steps - first) / steps
        out[i] += total / steps / max(margin, 0.01)
    return out


@jit
def sight_rate_excess(end, speed, gx, gy, epsilon, w_max):
    """(N,) ``(max(0, |rate| - w_max) / w_max)^2`` of the goal's line-of-sight rate
    ``speed * (cos(yaw) dy - sin(yaw) dx) / (dx^2 + dy^2 + epsilon)`` [rad/s] (eq. 9-10)
    from the poses end (N, 3) [m, m, rad] driving at speed (N,) [m/s], (dx, dy) their
    offset to the goal (gx, gy) [m]; w_max [rad/s]."""
    out = np.empty(end.shape[0])
    for i in range(end.shape[0]):
        dx, dy = gx - end[i, 0], gy - end[i, 1]
        rate = speed[i] * (math.cos(end[i, 2]) * dy - math.sin(end[i, 2]) * dx) \
            / (dx * dx + dy * dy + epsilon)
        excess = max(0.0, abs(rate) - w_max) / w_max
        out[i] = excess * excess
    return out


@jit
def heading_error_cost(end, tx, ty, tolerance):
    """(N,) ``(1 - cos e) / 2 * d / (d + tolerance)`` for the poses end (N, 3) [m, m, rad],
    e the angle from the heading to the target (tx, ty) [m], d the distance to it [m]."""
    out = np.empty(end.shape[0])
    for i in range(end.shape[0]):
        dx, dy = tx - end[i, 0], ty - end[i, 1]
        dist = math.sqrt(dx * dx + dy * dy)
        err = (math.atan2(dy, dx) - end[i, 2] + math.pi) % (2 * math.pi) - math.pi
        out[i] = 0.5 * (1.0 - math.cos(err)) * dist / (dist + tolerance)
    return out


@jit
def least_clearances(clearances, rows, walls, end):
    """(N, K) per rollout step the least of the clearances (M, N, K) [m] of the obstacles
    ``rows`` (R,) and of the walls (N, K) [m] (a 0 x 0 array: none); inf where there is
    none and after each rollout's end step end (N,)."""
    n, steps = clearances.shape[1], clearances.shape[2]
    out = np.full((n, steps), np.inf)
    for j in rows:
        for i in range(n):
            for k in range(end[i] + 1):
                out[i, k] = min(out[i, k], clearances[j, i, k])
    if walls.shape[0] > 0:
        for i in range(n):
            for k in range(end[i] + 1):
                out[i, k] = min(out[i, k], walls[i, k])
    return out


@jit
def mean_to_end(values, end):
    """(N,) the mean of values (N, K) over each row's steps up to and including end (N,)."""
    out = np.zeros(values.shape[0])
    for i in range(values.shape[0]):
        for k in range(end[i] + 1):
            out[i] += values[i, k]
        out[i] /= end[i] + 1
    return out


@jit
def distances_to(x, y, px, py):
    """(N, K) the distance [m] from each of the points (x, y) (N, K) [m] to (px, py) [m]."""
    out = np.empty(x.shape)
    for i in range(x.shape[0]):
        for k in range(x.shape[1]):
            dx, dy = x[i, k] - px, y[i, k] - py
            out[i, k] = math.sqrt(dx * dx + dy * dy)
    return out


@jit
def first_within(distances, tolerance):
    """(N,) per row of distances (N, K) the first step within ``tolerance``, else K - 1."""
    n, steps = distances.shape
    out = np.full(n, steps - 1)
    for i in range(n):
        for k in range(steps):
            if distances[i, k] <= tolerance:
                out[i] = k
                break
    return out


@jit
def cost_to_go_at(points, distance, lo_x, lo_y, resolution):
    """(P,) for points (P, 2) [m]: over the 3 x 3 cells of the grid ``distance`` (H, W)
    [m] (cells of ``resolution`` [m], cell (0, 0) centred at lo + resolution / 2) around
    each point, clamped to the grid, the least of the cell's distance plus the straight
    line to its centre; inf where all nine are inf."""
    ny, nx = distance.shape
    out = np.full(points.shape[0], np.inf)
    for p in range(points.shape[0]):
        x, y = points[p, 0], points[p, 1]
        i0 = int(math.floor((y - lo_y) / resolution))
        j0 = int(math.floor((x - lo_x) / resolution))
        for di in range(-1, 2):
            i = min(max(i0 + di, 0), ny - 1)
            for dj in range(-1, 2):
                j = min(max(j0 + dj, 0), nx - 1)
                d = distance[i, j]
                if d < out[p]:
                    cx = lo_x + (j + 0.5) * resolution
                    cy = lo_y + (i + 0.5) * resolution
                    out[p] = min(out[p], d + math.hypot(x - cx, y - cy))
    return out


@jit
def bilinear(grid, x0, y0, resolution, x, y):
    """The bilinear interpolant of ``grid`` (R, C), whose cell (i, j) value stands at
    (x0 + (j + 0.5) res, y0 + (i + 0.5) res) [m], at (x, y) [m], clamped to the grid's
    centres."""
    rows, cols = grid.shape
    r = min(max((y - y0) / resolution - 0.5, 0.0), rows - 1.000001)
    c = min(max((x - x0) / resolution - 0.5, 0.0), cols - 1.000001)
    i, j = int(r), int(c)
    fr, fc = r - i, c - j
    return (1 - fr) * ((1 - fc) * grid[i, j] + fc * grid[i, j + 1]) \
        + fr * ((1 - fc) * grid[i + 1, j] + fc * grid[i + 1, j + 1])


@jit
def bilinear_at(points, grid, x0, y0, resolution):
    """(P,) :func:`bilinear` at points (P, 2) [m]."""
    out = np.empty(points.shape[0])
    for p in range(points.shape[0]):
        out[p] = bilinear(grid, x0, y0, resolution, points[p, 0], points[p, 1])
    return out


@jit
def segments_clear(a, b, inflate, step, centers, radii, grid, x0, y0, resolution):
    """(N,) True where the straight segment a -> b (N, 2 each) [m] keeps ``inflate`` [m] of
    clearance from the discs (centers (M, 2), radii (M,) [m]) and from the walls whose
    clearance field is ``grid`` (:func:`bilinear`; a 0 x 0 grid: none), checked at least
    every ``step`` [m]: core.guidance.static_world.StaticWorld.visible's sphere tracing."""
    out = np.ones(a.shape[0], dtype=np.bool_)
    for i in range(a.shape[0]):
        dx, dy = b[i, 0] - a[i, 0], b[i, 1] - a[i, 1]
        length = math.hypot(dx, dy)
        at = 0.0
        while True:
            f = min(at / max(length, 1e-12), 1.0)
            px, py = a[i, 0] + f * dx, a[i, 1] + f * dy
            c = np.inf
            for j in range(radii.shape[0]):
                c = min(c, math.hypot(px - centers[j, 0], py - centers[j, 1]) - radii[j])
            if grid.shape[0] > 0:
                c = min(c, bilinear(grid, x0, y0, resolution, px, py))
            if c < inflate:
                out[i] = False
                break
            if at >= length:
                break
            at = min(at + max(c - inflate, step), length)
    return out


@jit
def spread_factor(points, best):
    """The evolutionary factor of (N, 2) points (N >= 2) for the one at index ``best``:
    (d_best - d_min) / (d_max - d_min) of each point's mean distance d to the N - 1
    others, 0 when they are all equal (core.method.swarm.evolutionary_factor)."""
    n = points.shape[0]
    mean = np.zeros(n)
    for i in range(n):
        for j in range(i + 1, n):
            dx, dy = points[i, 0] - points[j, 0], points[i, 1] - points[j, 1]
            d = math.sqrt(dx * dx + dy * dy)
            mean[i] += d
            mean[j] += d
    mean /= n - 1
    low = mean.min()
    span = mean.max() - low
    return (mean[best] - low) / span if span > 1e-12 else 0.0
