"""The constant-velocity Kalman filter's steps over arrays of tracks, compiled
(core.base.compiled.jit): the tracker (core.perception.kalman_tracker) calls them once per scan
for every track and measurement at once, where numpy's per-call overhead on (T, 4, 4) arrays of a
few dozen tracks cost more than the arithmetic.

State per track: (x, y, vx, vy) [m, m/s] with its 4 x 4 covariance; a measurement is a
centre (x, y) [m] with a variance per axis [m^2].
"""
import math

import numpy as np

from ..base.compiled import jit


@jit
def predict(x, P, dt, accel_noise):
    """States (T, 4) and covariances (T, 4, 4) moved on by ``dt`` (T,) [s] (>= 0) under
    constant velocity, driven by white acceleration of spectral density ``accel_noise``
    [m^2/s^3]: x + dt v, F P F^T + Q with F = [[I, dt I], [0, I]]. New arrays."""
    x, P = x.copy(), P.copy()
    for i in range(len(dt)):
        h = dt[i]
        if h == 0.0:
            continue
        x[i, 0] += h * x[i, 2]
        x[i, 1] += h * x[i, 3]
        vv = P[i, 2:, 2:].copy()
        for a in range(2):
            for b in range(2):
                P[i, a, b] += h * (P[i, a, b + 2] + P[i, a + 2, b]) + h * h * vv[a, b]
                P[i, a, b + 2] += h * vv[a, b]
                P[i, a + 2, b] += h * vv[a, b]
        q3, q2, q1 = accel_noise * h ** 3 / 3, accel_noise * h ** 2 / 2, accel_noise * h
        for a in range(2):
            P[i, a, a] += q3
            P[i, a, a + 2] += q2
            P[i, a + 2, a] += q2
            P[i, a + 2, a + 2] += q1
    return x, P


@jit
def innovations(x, P, centers, noise):
    """Innovations of C measurements ``centers`` (C, 2) [m] of variance ``noise`` (C,)
    [m^2] per axis against T tracks (states ``x`` (T, 4), covariances ``P`` (T, 4, 4)):
    (d (T, C, 2) [m], their distances (T, C) [m], squared Mahalanobis distances (T, C))."""
    n_t, n_c = len(x), len(centers)
    d = np.empty((n_t, n_c, 2))
    dist = np.empty((n_t, n_c))
    m2 = np.empty((n_t, n_c))
    for i in range(n_t):
        for j in range(n_c):
            dx, dy = centers[j, 0] - x[i, 0], centers[j, 1] - x[i, 1]
            a, b, c = P[i, 0, 0] + noise[j], P[i, 0, 1], P[i, 1, 1] + noise[j]
            d[i, j, 0], d[i, j, 1] = dx, dy
            dist[i, j] = math.hypot(dx, dy)
            m2[i, j] = (c * dx * dx - 2 * b * dx * dy + a * dy * dy) / (a * c - b * b)
    return d, dist, m2


def mahalanobis(P, noise, d):
    """Squared Mahalanobis distances (T, C) of the innovations ``d`` (T, C, 2) [m] of C
    measurements of variance ``noise`` (C,) [m^2] per axis against T tracks of covariance
    ``P`` (T, 4, 4), in numpy: what :func:`innovations` gives, again for other noises or
    covariances (rare: a merged pair, a manoeuvre), so never compiled mid-run."""
    a, b, c = P[:, None, 0, 0] + noise[None], P[:, None, 0, 1], P[:, None, 1, 1] + noise[None]
    dx, dy = d[..., 0], d[..., 1]
    return (c * dx * dx - 2 * b * dx * dy + a * dy * dy) / (a * c - b * b)


@jit
def correct(x, P, rows, cols, d, noise):
    """Update tracks ``rows`` (A,) in place (``x`` (T, 4), ``P`` (T, 4, 4)) with their
    measurements ``cols`` (A,) (innovations ``d`` (T, C, 2) [m], variances ``noise`` (C,)
    [m^2] per axis): x += K d, P = (I - K H) P, K = P H^T S^-1, S = H P H^T + noise I,
    H = [I 0]. Returns the log-determinants (A,) of the pairs' S."""
    logdet = np.empty(len(rows))
    K = np.empty((4, 2))
    for k in range(len(rows)):
        i, j = rows[k], cols[k]
        a, b, c = P[i, 0, 0] + noise[j], P[i, 0, 1], P[i, 1, 1] + noise[j]
        det = a * c - P[i, 1, 0] * b
        logdet[k] = np.log(det)
        e = a * c - b * b                              # S^-1 = [[c, -b], [-b, a]] / e
        s00, s01, s11 = c / e, -b / e, a / e
        for r in range(4):
            K[r, 0] = P[i, r, 0] * s00 + P[i, r, 1] * s01
            K[r, 1] = P[i, r, 0] * s01 + P[i, r, 1] * s11
        dx, dy = d[i, j, 0], d[i, j, 1]
        top = P[i, :2, :].copy()                       # H P, the rows K H takes off
        for r in range(4):
            x[i, r] += K[r, 0] * dx + K[r, 1] * dy
            for s in range(4):
                P[i, r, s] -= K[r, 0] * top[0, s] + K[r, 1] * top[1, s]
    return logdet
