"""Obstacle tracks from stamped observations: velocity estimation, expiry and prediction,
held in arrays and updated a batch of observations at a time."""
import numpy as np

from .types import Tracks

MIN_STEP = 1e-6
"""Observations closer in time than this [s] count as the same stamp."""
UNSEEN_ACCEL = 1.0
"""Acceleration [m/s^2] an obstacle may have had since it was last seen (a walking person's
turn or start): the spread of its predicted position grows with it."""
HISTORY = 16
"""Observations kept per track [-]; a window holding more than this uses the newest ones."""
TURN_SIGMAS = 4.0
"""A new observation farther from the track's prediction than this many standard
deviations of it (and than TURN_FLOOR) is a manoeuvre: a walker turning back, stopping or
starting. The fit then forgets what came before the previous observation."""
TURN_FLOOR = 0.05
"""Least innovation [m] that counts as a manoeuvre (so a track exact so far is not reset
by rounding)."""
_COLUMNS = {                      # per track: (shape of its entry, dtype, value of a new one)
    '_pos': ((2,), float, 0.0),             # fitted position at the newest stamp [m]
    '_radius': ((), float, 0.0),            # [m]
    '_stamp': ((), float, -np.inf),         # newest stamp [s]
    '_vel': ((2,), float, 0.0),             # [m/s], valid where observed
    '_observed': ((), bool, False),
    '_since': ((), float, np.nan),          # standing still since [s]; NaN if moving
    '_scatter': ((), float, 0.0),           # variance about the fitted line [m^2]
    '_pos_std': ((), float, 0.0),           # [m]
    '_vel_std': ((), float, 0.0),           # [m/s]
    '_hist_t': ((HISTORY,), float, np.nan),  # stamps [s], a ring; NaN = empty
    '_hist_x': ((HISTORY,), float, 0.0),    # positions seen [m]
    '_hist_y': ((HISTORY,), float, 0.0),
    '_next': ((), int, 0),                  # the ring's column written next
}


class TrackTable:
    """Tracks keyed by any hashable id, each a circle seen at stamped positions.

    A track's velocity is observed once it has been seen twice: the least-squares slope of
    its positions over the last ``window`` [s] (the finite difference of the last two when
    the window holds no more), low-pass filtered with ``smoothing`` in (0, 1] (1 = no
    filter); its position is that line at the newest stamp, so position noise is
    averaged out of both.
    Tracks not refreshed within ``timeout`` [s] expire. A track whose estimated speed stays
    below ``still_speed`` [m/s] is standing still since the first such observation.
    The scatter of the observations about the fitted line (its variance low-pass filtered
    as the velocity) gives the standard deviations of the fitted position and slope, by
    least squares' formulas (a track's own noise, or how far it is from moving straight).
    An observation farther from the prediction than TURN_SIGMAS standard deviations of it
    is a manoeuvre: the fit restarts from the observation before it, unfiltered, its
    scatter at least the miss.
    """

    def __init__(self, timeout=1.0, smoothing=0.2, still_speed=0.05, window=1.0):
        if not timeout > 0:
            raise ValueError(f'track timeout: must be > 0, got {timeout}')
        if not 0 < smoothing <= 1:
            raise ValueError(f'track smoothing: must be in (0, 1], got {smoothing}')
        self.timeout = float(timeout)
        self.smoothing = float(smoothing)
        self.still_speed = float(still_speed)
        self.window = float(window)
        self.clear()

    def __len__(self):
        return len(self._keys)

    def clear(self):
        self._keys = []              # row -> key
        self._row = {}               # key -> row
        for name, (shape, dtype, _) in _COLUMNS.items():
            setattr(self, name, np.zeros((0, *shape), dtype))

    def _keep(self, keep):
        """Keep only the rows where the (rows,) bool ``keep`` holds."""
        self._keys = [k for k, kept in zip(self._keys, keep) if kept]
        self._row = {k: i for i, k in enumerate(self._keys)}
        for name in _COLUMNS:
            setattr(self, name, getattr(self, name)[keep])

    def remove(self, keys):
        """Drop the tracks ``keys`` (a list; unknown ones are ignored)."""
        rows = [self._row[k] for k in keys if k in self._row]
        if rows:
            keep = np.ones(len(self), bool)
            keep[rows] = False
            self._keep(keep)

    def _rows(self, keys):
        """Row of each key, new rows (empty, unobserved) for unknown ones: (K,) int."""
        new = [k for k in dict.fromkeys(keys) if k not in self._row]
        if new:
            n = len(self)
            for name, (shape, dtype, value) in _COLUMNS.items():
                setattr(self, name, np.concatenate(
                    [getattr(self, name), np.full((len(new), *shape), value, dtype)]))
            self._keys += new
            self._row.update((k, n + i) for i, k in enumerate(new))
        row = self._row
        return np.fromiter((row[k] for k in keys), dtype=int, count=len(keys))

    def update(self, key, position, radius, stamp):
        """Record one track; see ``update_many``."""
        self.update_many([key], np.reshape(position, (1, 2)), [radius], [stamp])

    def update_many(self, keys, positions, radii, stamps):
        """Record tracks ``keys`` (K hashables) at ``positions`` (K, 2) [m] with ``radii``
        (K,) [m] at ``stamps`` (K,) [s]. A key given twice counts once, its last entry.

        An observation older than the one held (time went backwards, e.g. a simulator
        reset) restarts the track's estimate; one at the held stamp (within ``MIN_STEP``)
        replaces the position and keeps the velocity.
        """
        if not len(keys):
            return
        positions = np.asarray(positions, dtype=float).reshape(-1, 2)
        radii = np.asarray(radii, dtype=float).reshape(-1)
        stamps = np.asarray(stamps, dtype=float).reshape(-1)
        rows = self._rows(keys)
        rows, last = np.unique(rows[::-1], return_index=True)    # each key's last entry
        last = len(keys) - 1 - last
        p, r, t = positions[last], radii[last], stamps[last]

        dt = t - self._stamp[rows]
        back = dt <= -MIN_STEP                        # time went back: start afresh
        self._hist_t[rows[back]] = np.nan
        self._observed[rows[back]] = False
        self._since[rows[back]] = np.nan
        self._scatter[rows[back]] = 0.0
        same = np.abs(dt) < MIN_STEP
        self._pos[rows[same]] = p[same]
        self._radius[rows] = r

        new = ~same
        rows, p, t = rows[new], p[new], t[new]
        tracked = self._observed[rows]
        ahead = np.where(tracked, t - self._stamp[rows], 0.0)[:, None]
        miss = np.hypot(*(p - self._pos[rows] - ahead * self._vel[rows]).T)
        spread = np.sqrt(self._scatter[rows] + self._pos_std[rows] ** 2
                         + (ahead[:, 0] * self._vel_std[rows]) ** 2)
        turned = tracked & (miss > np.maximum(TURN_SIGMAS * spread, TURN_FLOOR))
        if turned.any():                 # keep only the last observation before this one
            ring = self._hist_t[rows[turned]]
            last_col = (self._next[rows[turned]] - 1) % HISTORY
            kept = ring[np.arange(len(ring)), last_col]
            ring[:] = np.nan
            ring[np.arange(len(ring)), last_col] = kept
            self._hist_t[rows[turned]] = ring
            self._observed[rows[turned]] = False          # the new slope unfiltered
        col = self._next[rows]
        self._hist_t[rows, col], self._stamp[rows] = t, t
        self._hist_x[rows, col], self._hist_y[rows, col] = p[:, 0], p[:, 1]
        self._next[rows] = (col + 1) % HISTORY
        prev = (col - 1) % HISTORY
        seen_before = np.isfinite(self._hist_t[rows, prev])
        rel = self._hist_t[rows] - t[:, None]                     # (K, H) [s], <= 0
        use = rel >= -self.window                                 # NaN compares False
        use[np.arange(len(rows)), prev] |= seen_before            # at least the last two
        n = use.sum(axis=1)
        x, y = self._hist_x[rows], self._hist_y[rows]
        t_mean = np.where(use, rel, 0.0).sum(axis=1) / n
        x_mean, y_mean = (np.where(use, v, 0.0).sum(axis=1) / n for v in (x, y))
        tc = np.where(use, rel - t_mean[:, None], 0.0)
        var = np.einsum('ij,ij->i', tc, tc)
        var[var == 0] = 1.0
        slope = np.column_stack([np.einsum('ij,ij->i', tc, x), np.einsum('ij,ij->i', tc, y)]) \
            / var[:, None]                                        # (K, 2) [m/s]
        fit = np.column_stack([x_mean, y_mean]) - slope * t_mean[:, None]
        fit = np.where(seen_before[:, None], fit, p)
        rx = np.where(use, x - fit[:, :1] - slope[:, :1] * rel, 0.0)
        ry = np.where(use, y - fit[:, 1:] - slope[:, 1:] * rel, 0.0)
        scatter = (np.einsum('ij,ij->i', rx, rx) + np.einsum('ij,ij->i', ry, ry)) \
            / (2.0 * np.maximum(n - 2, 1))                        # (K,) per axis [m^2]
        known = n >= 3
        old = self._scatter[rows]
        scatter = np.where(known, np.where(old > 0, self.smoothing * scatter
                                           + (1.0 - self.smoothing) * old, scatter), old)
        scatter = np.where(turned, np.maximum(scatter, miss ** 2 / 2), scatter)
        self._scatter[rows] = scatter
        self._pos_std[rows] = np.sqrt(scatter * (1.0 / n + t_mean ** 2 / var))
        self._vel_std[rows] = np.sqrt(scatter / var)

        was = self._observed[rows]
        vel = np.where(was[:, None], self.smoothing * slope
                       + (1.0 - self.smoothing) * self._vel[rows], slope)
        self._vel[rows] = np.where(seen_before[:, None], vel, 0.0)
        self._observed[rows] = seen_before
        self._pos[rows] = fit
        still = seen_before & (np.hypot(*self._vel[rows].T) < self.still_speed)
        since = self._since[rows]
        self._since[rows] = np.where(still, np.where(since <= t, since, t), np.nan)

    def expire(self, now):
        """Drop tracks last seen more than ``timeout`` before ``now`` [s] (or in its future
        by more than that, which a clock reset leaves behind); returns how many."""
        stale = np.abs(now - self._stamp) > self.timeout
        if stale.any():
            self._keep(~stale)
        return int(stale.sum())

    def standing(self, now, still_for):
        """(M,) True for the tracks standing still at ``now`` [s] for ``still_for`` [s] or
        more, in the order of :meth:`tracks`."""
        return now - self._since >= still_for

    def tracks(self, now, still_for=None):
        """Tracks predicted to time ``now`` [s] at their estimated velocity; with
        ``still_for`` [s], only those standing still for at least that long. The spread of
        a track not seen since its last stamp grows with that age a: its position std
        becomes hypot(position_std, a velocity_std, a^2 UNSEEN_ACCEL / 2) (a walker missing
        from a few messages is not as certain as one seen now)."""
        rows = slice(None) if still_for is None else self.standing(now, still_for)
        ahead = np.clip(now - self._stamp[rows], 0.0, self.timeout)
        std = np.sqrt(self._pos_std[rows] ** 2 + (ahead * self._vel_std[rows]) ** 2
                      + (0.5 * UNSEEN_ACCEL * ahead ** 2) ** 2)
        return Tracks.trusted(self._pos[rows] + ahead[:, None] * self._vel[rows],
                              self._radius[rows], self._vel[rows], self._observed[rows], std,
                              self._vel_std[rows],
                              np.nan_to_num(np.maximum(now - self._since[rows], 0.0)))
