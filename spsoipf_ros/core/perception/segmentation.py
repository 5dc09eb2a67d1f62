"""A scan's returns cut into groups, and the small compact groups measured as circles.

- Groups: consecutive returns stay together while their gap is within Borges & Aldon's
  (2004) adaptive breakpoint, ``r sin(dphi) / sin(lambda - dphi) + 3 sigma``, decided on
  each return's median range over ``smooth_arc`` (:func:`median_ranges`); a group in
  which two objects touch in the view is cut where its ranges peak (:func:`_split`).
- Faces: a group on every beam between its ends, ``flat_chord`` [m] or more long and
  within ``flat_rms`` [m] of a line, is structure, not a circle (:func:`_flat`).
- Circles: any other group no wider than ``max_diameter`` [m]: Kasa's algebraic fit for
  every group at once (:func:`fit_circles`), refined by Gauss-Newton steps of the
  geometric fit, kept where plausible for a solid seen from the laser
  (:func:`visible_chord`, :func:`_clipped`), else the circle spanning the group.

Why each rule is as it is: docs/perception.md, "What happens to a scan", steps 2 and 3.
"""
import math
from dataclasses import dataclass

import numpy as np

from ..base.compiled import jit


@dataclass(frozen=True)
class SegmentationConfig:
    """grazing_angle: lambda [rad]; range_noise: sigma [m]; max_diameter: widest group
    measured as a circle [m]; min_points: fewest returns of a circle; min_radius,
    max_radius: bounds of a circle's radius [m]; merge_distance: neighbouring groups each
    no wider than ``merge_width`` [m] (legs) closer than this [m] whose union is still no
    wider than ``max_diameter`` are one measurement (0 = never); flat_chord [m], flat_rms
    [m]: a face; smooth_arc [m]: the arc of the ranges' median the groups are cut on (see
    the module's docstring)."""

    grazing_angle: float = np.radians(10.0)
    range_noise: float = 0.03
    max_diameter: float = 1.2
    min_points: int = 3
    min_radius: float = 0.05
    max_radius: float = 0.6
    merge_distance: float = 0.3
    merge_width: float = 0.25
    flat_chord: float = 0.4
    flat_rms: float = 0.015
    smooth_arc: float = 0.05


def breakpoints(points, angles, ranges, cfg):
    """Start index of each group in ``points`` (K, 2) [m] (returns in beam order, beam
    ``angles`` (K,) [rad] and ``ranges`` (K,) [m]): (G,) int, the first 0."""
    return group_starts(points, angles, ranges, cfg.grazing_angle, 3.0 * cfg.range_noise)


@jit
def group_starts(points, angles, ranges, grazing_angle, allowance):
    """Start index of each group (:func:`breakpoints`; ``allowance`` [m] for the range
    noise): (G,) int, the first 0 (none for no points)."""
    out = np.empty(len(points), np.int64)
    n = 0
    for k in range(len(points)):
        if k == 0:
            out[0] = 0
            n = 1
            continue
        dphi = angles[k] - angles[k - 1]
        gap = math.hypot(points[k, 0] - points[k - 1, 0], points[k, 1] - points[k - 1, 1])
        reach = min(ranges[k - 1], ranges[k]) * math.sin(dphi) / math.sin(
            grazing_angle - dphi) + allowance
        if gap > reach or dphi >= grazing_angle / 2:
            out[n] = k
            n += 1
    return out[:n]


SMOOTH_MOST = 3
"""Most beams either side of a return in its range's median (:func:`median_ranges`)."""


@jit
def median_ranges(ranges, beams, increment, arc, most):
    """(K,) each of the ``ranges`` (K,) [m] of returns on ``beams`` (K,) (increasing, beams
    ``increment`` [rad] apart) replaced by the median of the returns within ``arc`` [m]
    of it along the beams (at most ``most`` beams either side; none beyond 2 r increment
    >= arc): the levels the groups are cut at."""
    n = len(ranges)
    out = np.empty(n)
    buf = np.empty(2 * most + 1)
    for i in range(n):
        h = min(most, int(arc / (2.0 * max(ranges[i], 1e-9) * increment)))
        m = 0
        for j in range(max(0, i - h), min(n, i + h + 1)):
            if abs(beams[j] - beams[i]) <= h:
                r = ranges[j]
                k = m
                while k > 0 and buf[k - 1] > r:          # insertion sort: a few values
                    buf[k] = buf[k - 1]
                    k -= 1
                buf[k] = r
                m += 1
        out[i] = 0.5 * (buf[(m - 1) // 2] + buf[m // 2])
    return out


@dataclass(frozen=True)
class Circles:
    """Circle measurements of one scan: centers (C, 2) [m], radii (C,) [m], for each
    return of the scan the circle it belongs to, -1 for none: member (K,) int, which
    returns are structure (groups wider than a circle, or on known walls): wide (K,) bool,
    and which circles are partly hidden by something nearer (or by a beam with no
    reading) next to them, or cut by the edge of the field of view: occluded (C,) bool.
    Returns of neither kind are small things too small or scattered to fit (a walker's
    edge, a far pillar)."""

    centers: np.ndarray
    radii: np.ndarray
    member: np.ndarray
    wide: np.ndarray
    occluded: np.ndarray


def circles(points, beams, scan, origin, cfg, static=None):
    """Circle measurements among the returns of ``scan`` (core.perception.laser.Scan): ``points``
    (K, 2) [m] seen from ``origin`` (2,), on ``beams`` (K,) (increasing); ``static``: (K,)
    bool, returns known to lie on static structure (their groups are never circles)."""
    k = len(points)
    ranges = scan.ranges[beams]
    level = median_ranges(ranges, beams, scan.angle_increment, cfg.smooth_arc, SMOOTH_MOST)
    cut = origin + (points - origin) * (level / np.maximum(ranges, 1e-9))[:, None]
    starts = breakpoints(cut, scan.angles[beams], level, cfg)
    starts, ends = _split(level, starts, np.append(starts[1:], k) - 1, cfg)
    count = ends - starts + 1
    chord = np.hypot(*(points[ends] - points[starts]).T) if k else np.zeros(0)
    compact = (chord <= cfg.max_diameter) & (count >= 2) & ~_flat(points, beams, starts,
                                                                  ends, chord, cfg)
    if static is not None and k:
        compact &= np.add.reduceat(static.astype(int), starts) * 2 < count
    wide = np.repeat(~compact, count) if k else np.zeros(0, bool)
    starts, ends, chord = _merge(points, starts[compact], ends[compact], cfg)
    count = ends - starts + 1
    keep = count >= cfg.min_points
    starts, ends, chord, count = starts[keep], ends[keep], chord[keep], count[keep]
    member = np.full(k, -1)
    if not len(starts):
        return Circles(np.zeros((0, 2)), np.zeros(0), member, wide, np.zeros(0, bool))
    group = np.repeat(np.arange(len(starts)), count)
    first = np.cumsum(count) - count                     # each group's first row in p
    idx = np.arange(len(group)) + np.repeat(starts - first, count)    # their returns
    member[idx] = group
    p = points[idx]
    mean = np.add.reduceat(p, first) / count[:, None]
    center, radius = fit_circles(p - mean[group], first, count, 4)
    center += mean
    away = mean - origin
    near = np.hypot(*away.T)
    away /= np.maximum(near, 1e-9)[:, None]
    behind = np.einsum('ij,ij->i', center - mean, away) > 0
    occluded = _occluded(scan, beams[starts], beams[ends], ranges[idx], first)
    distance = np.hypot(*(center - origin).T)
    seen = visible_chord(radius, distance, cfg.grazing_angle)
    whole = seen <= chord + 2 * near * scan.angle_increment + 2 * cfg.range_noise
    fits = np.isfinite(radius) & (radius >= 0.45 * chord) \
        & (radius <= cfg.max_radius + 2 * cfg.range_noise) & behind & (count >= 5) \
        & (whole | occluded)
    center, radius = _clipped(center, radius, origin, distance, cfg.max_radius)
    span = np.clip(chord / 2, cfg.min_radius, cfg.max_radius)
    radius = np.where(fits, radius, span)
    center = np.where(fits[:, None], center, mean + 0.5 * span[:, None] * away)
    return Circles(center, np.maximum(radius, cfg.min_radius), member, wide, occluded)


def visible_chord(radius, distance, grazing):
    """(G,) chord [m] of the arc of discs of ``radius`` (G,) [m], centres ``distance``
    (G,) [m] from the laser, that the laser's beams meet at ``grazing`` [rad] or more (the
    groups break where they meet it at less): between the points at central angle
    +-beta from the laser's direction, cos beta = (r cos^2 lambda + sin lambda
    sqrt(D^2 - r^2 cos^2 lambda)) / D (at lambda = 0, the tangents: cos beta = r / D).
    Taken up to the tangents, a 0.6 m pillar half a metre from the laser was wider than
    its group by 0.1 m, its fit refused and its centre jumped."""
    c2, s = np.cos(grazing) ** 2, np.sin(grazing)
    with np.errstate(invalid='ignore', divide='ignore'):
        u = (radius * c2 + s * np.sqrt(np.maximum(distance ** 2 - radius ** 2 * c2, 0.0))) \
            / distance
        return 2 * radius * np.sqrt(np.maximum(1 - u ** 2, 0.0))


def _clipped(center, radius, origin, distance, most):
    """Fitted circles (``center`` (G, 2), ``radius`` (G,) [m], centres ``distance`` (G,)
    [m] from the laser at ``origin`` (2,)) no larger than ``most`` [m]: a larger one shrunk
    to it about its point nearest the laser, its centre moved that much towards the
    laser. -> (centers, radii). A disc as large as
    the largest circle fits half its scans above it by noise: refused there, its centre
    jumped 0.2-0.3 m between the fit and the spanning circle, scan after scan, and its
    track never stood still."""
    over = np.fmax(radius - most, 0.0)                        # NaN radius: none
    toward = (center - origin) / np.maximum(distance, 1e-9)[:, None]
    return center - over[:, None] * toward, radius - over


def _flat(points, beams, starts, ends, chord, cfg):
    """(G,) bool: groups (``starts``, ``ends`` into ``points`` (K, 2) [m] on ``beams``
    (K,), their end-to-end ``chord`` (G,) [m]) that are faces of something flat: returns
    on every beam between their ends, ``flat_chord`` [m] or more end to end, within
    ``flat_rms`` [m] (root mean square) of a straight line. A circle fitted to a block's
    face bulges into the free space before it; no walker is so wide and so straight."""
    if not len(starts):
        return np.zeros(0, bool)
    count = ends - starts + 1
    group = np.repeat(np.arange(len(starts)), count)
    mean = np.add.reduceat(points, starts) / count[:, None]
    rel = points - mean[group]
    xx, xy, yy = (np.add.reduceat(a * b, starts) for a, b in
                  ((rel[:, 0], rel[:, 0]), (rel[:, 0], rel[:, 1]), (rel[:, 1], rel[:, 1])))
    half = (xx + yy) / 2
    least = half - np.sqrt(np.maximum(half ** 2 - (xx * yy - xy ** 2), 0.0))  # eigenvalue
    rms = np.sqrt(np.maximum(least, 0.0) / count)
    return (beams[ends] - beams[starts] + 1 == count) & (chord >= cfg.flat_chord) \
        & (rms <= cfg.flat_rms)


def _occluded(scan, first, last, ranges, starts):
    """(G,) bool: groups (first and last beam, their returns' ``ranges`` (R,) [m], group
    by group, each from its row in ``starts`` (G,)) whose neighbouring beam on either side
    reads nearer than the group (something in front hides part of it, so its circle is a
    part's), or that reach the scan's first or last beam (the field of view may cut
    them)."""
    n = len(scan.ranges)
    near = np.minimum.reduceat(ranges, starts) - 0.1 if len(starts) else np.zeros(0)
    out = (first == 0) | (last == n - 1)
    for side in (np.maximum(first - 1, 0), np.minimum(last + 1, n - 1)):
        r = scan.ranges[side]
        with np.errstate(invalid='ignore'):
            out |= (r < near) | ~(scan.returns[side] | scan.clear[side])
    return out


def _split(ranges, starts, ends, cfg):
    """Cut groups where two convex objects touch in the view: at an interior return that
    lies farther than the nearest return on each side of it by more than three range
    noises (seen from the laser, a single convex object's ranges fall from its edges to
    its middle with no such peak). Repeated until no group has one: (starts, ends)."""
    return split_at_peaks(ranges, starts, ends, 2 * cfg.min_points,
                          3.0 * cfg.range_noise + 0.02)


@jit
def split_at_peaks(ranges, starts, ends, shortest, prominence):
    """The groups (``starts``, ``ends`` (G,), indices into ``ranges`` (K,) [m], in order)
    cut at the return of each group of ``shortest`` returns or more that stands out most
    above the nearest return on each side of it, where by more than ``prominence`` [m],
    and their pieces likewise: (starts, ends), in order."""
    out_s, out_e = np.empty(len(ranges), np.int64), np.empty(len(ranges), np.int64)
    stack_s, stack_e = np.empty(len(ranges), np.int64), np.empty(len(ranges), np.int64)
    left = np.empty(len(ranges))
    n = 0
    for g in range(len(starts)):
        top = 0
        stack_s[0], stack_e[0] = starts[g], ends[g]
        while top >= 0:
            s, e = stack_s[top], stack_e[top]             # the leftmost piece left
            top -= 1
            cut = -1
            if e - s + 1 >= shortest:
                low = ranges[s]
                for k in range(s, e + 1):                 # nearest return up to k
                    low = min(low, ranges[k])
                    left[k] = low
                right, best = ranges[e], -np.inf
                for k in range(e - 1, s, -1):             # k interior, right: beyond k
                    right = min(right, ranges[k + 1])
                    peak = ranges[k] - max(left[k - 1], right)
                    if peak >= best:                      # the first of equal peaks
                        best, cut = peak, k
                if not best > prominence:
                    cut = -1
            if cut < 0:
                out_s[n], out_e[n] = s, e
                n += 1
            else:                                         # the left piece on top
                stack_s[top + 1], stack_e[top + 1] = cut, e
                stack_s[top + 2], stack_e[top + 2] = s, cut - 1
                top += 2
    return out_s[:n], out_e[:n]


def _merge(points, starts, ends, cfg):
    """Join neighbouring compact groups (in beam order) no wider than ``merge_width`` and
    closer than ``merge_distance`` whose union stays within ``max_diameter``: (starts,
    ends, chords)."""
    s, e = merge_groups(points, starts, ends, cfg.merge_distance, cfg.merge_width,
                        cfg.max_diameter)
    chord = np.hypot(*(points[e] - points[s]).T) if len(s) else np.zeros(0)
    return s, e, chord


@jit
def merge_groups(points, starts, ends, merge_distance, merge_width, max_diameter):
    """The groups (``starts``, ``ends`` (G,), indices into ``points`` (K, 2) [m], in
    order) with each run of neighbours no wider than ``merge_width`` [m] joined while the
    next lies within ``merge_distance`` [m] of the last and the union within
    ``max_diameter`` [m] (merge_distance 0: never): (starts, ends)."""
    out_s, out_e = np.empty(len(starts), np.int64), np.empty(len(starts), np.int64)
    n = 0
    last_small = False
    for g in range(len(starts)):
        s, e = starts[g], ends[g]
        small = math.hypot(points[e, 0] - points[s, 0], points[e, 1] - points[s, 1]) \
            <= merge_width
        if n and merge_distance > 0 and small and last_small \
                and math.hypot(points[s, 0] - points[out_e[n - 1], 0],
                               points[s, 1] - points[out_e[n - 1], 1]) <= merge_distance \
                and math.hypot(points[e, 0] - points[out_s[n - 1], 0],
                               points[e, 1] - points[out_s[n - 1], 1]) <= max_diameter:
            out_e[n - 1] = e
        else:
            out_s[n], out_e[n] = s, e
            n += 1
        last_small = small
    return out_s[:n], out_e[:n]


@jit
def _solve3(a, b):
    """Solve the 3 x 3 system ``a`` x = ``b`` in place by Gaussian elimination with partial
    pivoting (as LAPACK's does): (x (3,), determinant)."""
    det = 1.0
    for k in range(3):
        pivot = k
        for i in range(k + 1, 3):
            if abs(a[i, k]) > abs(a[pivot, k]):
                pivot = i
        if pivot != k:
            det = -det
            for j in range(3):
                a[k, j], a[pivot, j] = a[pivot, j], a[k, j]
            b[k], b[pivot] = b[pivot], b[k]
        det *= a[k, k]
        if a[k, k] == 0.0:
            return b, 0.0
        for i in range(k + 1, 3):
            f = a[i, k] / a[k, k]
            for j in range(k, 3):
                a[i, j] -= f * a[k, j]
            b[i] -= f * b[k]
    for k in range(2, -1, -1):
        for j in range(k + 1, 3):
            b[k] -= a[k, j] * b[j]
        b[k] /= a[k, k]
    return b, det


@jit
def _normal(a, b, s, n):
    """Fill the normal equations ``a`` (3, 3), ``b`` (3,) of a circle fit from the sums
    ``s`` (8,) (xx, xy, yy, x, y and the three right-hand sides) over n points."""
    a[0, 0], a[0, 1], a[0, 2] = s[0], s[1], s[3]
    a[1, 0], a[1, 1], a[1, 2] = s[1], s[2], s[4]
    a[2, 0], a[2, 1], a[2, 2] = s[3], s[4], n
    b[0], b[1], b[2] = s[5], s[6], s[7]


@jit
def fit_circles(p, starts, count, iterations):
    """Circles through the groups of centred points ``p`` (K, 2) [m] (group g: the
    ``count[g]`` rows from ``starts[g]``): Kasa's algebraic fit, which minimises
    sum (x^2 + y^2 + D x + E y + F)^2 (a linear least-squares problem, closed form), then
    ``iterations`` Gauss-Newton steps on the geometric fit, the sum of squared distances
    of the points to the circle, which Kasa's only approximates (biased towards small
    circles on short noisy arcs). A group whose normal equations are singular keeps what
    it has (NaN radius if Kasa's fails). -> (centers (G, 2), radii (G,)) [m]."""
    g_count = starts.shape[0]
    center = np.zeros((g_count, 2))
    radius = np.full(g_count, np.nan)
    a, b, s = np.empty((3, 3)), np.empty(3), np.empty(8)
    for g in range(g_count):
        n = float(count[g])
        s[:] = 0.0
        for k in range(starts[g], starts[g] + count[g]):
            x, y = p[k, 0], p[k, 1]
            z = x * x + y * y
            s[0] += x * x
            s[1] += x * y
            s[2] += y * y
            s[3] += x
            s[4] += y
            s[5] -= z * x
            s[6] -= z * y
            s[7] -= z
        _normal(a, b, s, n)
        sol, det = _solve3(a, b)
        if not abs(det) > 1e-12:
            continue
        cx, cy = -sol[0] / 2, -sol[1] / 2
        r = np.sqrt(sol[0] * sol[0] / 4 + sol[1] * sol[1] / 4 - sol[2])
        for _ in range(iterations):
            if not np.isfinite(r):
                break
            s[:] = 0.0
            for k in range(starts[g], starts[g] + count[g]):
                rx, ry = p[k, 0] - cx, p[k, 1] - cy
                d = max(np.sqrt(rx * rx + ry * ry), 1e-9)
                u, v = rx / d, ry / d
                e = d - r
                s[0] += u * u
                s[1] += u * v
                s[2] += v * v
                s[3] += u
                s[4] += v
                s[5] += u * e
                s[6] += v * e
                s[7] += e                        # J^T J and -J^T e, J = de/d(c, r)
            _normal(a, b, s, n)
            step, det = _solve3(a, b)
            if not abs(det) > 1e-12:
                break
            cx, cy, r = cx + step[0], cy + step[1], r + step[2]
        center[g, 0], center[g, 1], radius[g] = cx, cy, r
    return center, radius
