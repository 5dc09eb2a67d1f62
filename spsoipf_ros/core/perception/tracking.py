"""Obstacle tracks from stamped observations: velocity estimation, expiry and prediction,
held in arrays and updated a batch of observations at a time."""
import numpy as np

from ..base.compiled import jit
from ..base.types import NO_TRACKS, Tracks

MIN_STEP = 1e-6
"""Observations closer in time than this [s] count as the same stamp."""
UNSEEN_ACCEL = 1.0
"""Acceleration [m/s^2] an obstacle may have had since it was last seen (a walking person's
turn or start): the spread of its predicted position grows with it."""
HISTORY = 16
"""Observations kept per track [-]; a window holding more than this uses the newest ones."""
TURN_SIGMAS = 4.0
"""Two observations in a row farther from the track's prediction than this many standard
deviations of it (and than TURN_FLOOR) are a manoeuvre: a walker turning back, stopping or
starting. The fit then forgets what came before the first of them. One alone is not:
Gaussian noise alone misses by k deviations in exp(-k^2 / 2) of the observations, 1 in
3000 at 4, and a fit restarted from two noisy points is off by metres per second."""
TURN_ONCE = 6.0
"""One observation farther than this many standard deviations (and than TURN_FLOOR) is a
manoeuvre by itself (noise alone, 1 in 66 million observations): an exact track's first
miss past TURN_FLOOR, a walker seen with noise turning back at speed."""
TURN_FLOOR = 0.05
"""Least innovation [m] that counts as a manoeuvre (so a track exact so far is not reset
by rounding)."""
SETTLE_SIGMAS = 3.0
"""A settled track strays once its fitted position is this many of its standard deviations
beyond the settle radius from where it settled, or its fitted speed this many beyond
``still_speed`` (noise alone does not unsettle it; a motion the fit measures does)."""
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
    '_missed': ((), bool, False),           # the newest one missed by TURN_SIGMAS
    '_anchor': ((2,), float, 0.0),          # mean of the observations while settled [m]
    '_anchor_n': ((), int, 0),              # observations in that mean; 0 = none yet
    '_anchored': ((), float, np.nan),       # kept within settle_radius since [s]
}


@jit
def fit_tracks(rows, p, t, pos, stamp, vel, observed, since, scatter, pos_std, vel_std,
               hist_t, hist_x, hist_y, next_col, missed, anchor, anchor_n, anchored,
               window, smoothing, still_speed, settle_radius, settle_time):
    """Record the observations ``p`` (K, 2) [m] at ``t`` (K,) [s] of the table's ``rows``
    (K,) (distinct, each newer than the row's stamp) and fit each row again, in place on
    the table's columns (see TrackTable and _COLUMNS): a manoeuvre's reset, the ring's
    new entry, the least-squares line over the last ``window`` [s] (at least the last two
    observations), its scatter low-pass filtered with ``smoothing``, the standard
    deviations of position and slope, the filtered velocity and whether it stands still
    (below ``still_speed`` [m/s]) or has settled (see TrackTable)."""
    size = hist_t.shape[1]
    use = np.empty(size, np.bool_)
    for k in range(len(rows)):
        r, px, py, tk = rows[k], p[k, 0], p[k, 1], t[k]
        ahead = tk - stamp[r] if observed[r] else 0.0
        mx, my = px - pos[r, 0] - ahead * vel[r, 0], py - pos[r, 1] - ahead * vel[r, 1]
        miss = np.sqrt(mx * mx + my * my)
        spread = np.sqrt(scatter[r] + pos_std[r] ** 2 + (ahead * vel_std[r]) ** 2)
        miss_now = observed[r] and miss > max(TURN_SIGMAS * spread, TURN_FLOOR)
        turned = miss_now and (missed[r] or miss > max(TURN_ONCE * spread, TURN_FLOOR))
        missed[r] = miss_now and not turned
        if turned:                      # keep only the last observation before this one
            last = (next_col[r] - 1) % size
            for j in range(size):
                if j != last:
                    hist_t[r, j] = np.nan
            observed[r] = False         # the new slope unfiltered
        col = next_col[r]
        hist_t[r, col], stamp[r] = tk, tk
        hist_x[r, col], hist_y[r, col] = px, py
        next_col[r] = (col + 1) % size
        prev = (col - 1) % size
        seen_before = np.isfinite(hist_t[r, prev])
        n, t_sum, x_sum, y_sum = 0, 0.0, 0.0, 0.0
        for j in range(size):
            rel = hist_t[r, j] - tk
            use[j] = rel >= -window or (j == prev and seen_before)
            if use[j]:
                n += 1
                t_sum += rel
                x_sum += hist_x[r, j]
                y_sum += hist_y[r, j]
        t_mean, x_mean, y_mean = t_sum / n, x_sum / n, y_sum / n
        var, sx, sy = 0.0, 0.0, 0.0
        for j in range(size):
            if use[j]:
                tc = hist_t[r, j] - tk - t_mean
                var += tc * tc
                sx += tc * hist_x[r, j]
                sy += tc * hist_y[r, j]
        if var == 0.0:
            var = 1.0
        slope_x, slope_y = sx / var, sy / var                     # [m/s]
        fit_x, fit_y = x_mean - slope_x * t_mean, y_mean - slope_y * t_mean
        if not seen_before:
            fit_x, fit_y = px, py
        res = 0.0
        for j in range(size):
            if use[j]:
                rel = hist_t[r, j] - tk
                rx = hist_x[r, j] - fit_x - slope_x * rel
                ry = hist_y[r, j] - fit_y - slope_y * rel
                res += rx * rx + ry * ry
        fresh = res / (2.0 * max(n - 2, 1))                      # per axis [m^2]
        old = scatter[r]
        sc = old
        if n >= 3:
            sc = smoothing * fresh + (1.0 - smoothing) * old if old > 0 else fresh
        if turned:
            sc = max(sc, miss * miss / 2)
        scatter[r] = sc
        pos_std[r] = np.sqrt(sc * (1.0 / n + t_mean * t_mean / var))
        vel_std[r] = np.sqrt(sc / var)
        if observed[r]:
            slope_x = smoothing * slope_x + (1.0 - smoothing) * vel[r, 0]
            slope_y = smoothing * slope_y + (1.0 - smoothing) * vel[r, 1]
        vel[r, 0], vel[r, 1] = (slope_x, slope_y) if seen_before else (0.0, 0.0)
        observed[r] = seen_before
        pos[r, 0], pos[r, 1] = fit_x, fit_y
        speed = np.sqrt(vel[r, 0] ** 2 + vel[r, 1] ** 2)
        strayed = np.sqrt((fit_x - anchor[r, 0]) ** 2 + (fit_y - anchor[r, 1]) ** 2) \
            > settle_radius + SETTLE_SIGMAS * pos_std[r] \
            or speed > still_speed + SETTLE_SIGMAS * vel_std[r]
        if anchor_n[r] == 0 or strayed:
            anchor[r, 0], anchor[r, 1], anchor_n[r], anchored[r] = fit_x, fit_y, 1, tk
        else:
            anchor_n[r] += 1
            anchor[r, 0] += (px - anchor[r, 0]) / anchor_n[r]
            anchor[r, 1] += (py - anchor[r, 1]) / anchor_n[r]
        if tk - anchored[r] >= settle_time or (seen_before and speed < still_speed):
            if not since[r] <= tk:
                since[r] = tk
        else:
            since[r] = np.nan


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
    Two observations in a row farther from the prediction than TURN_SIGMAS standard
    deviations of it, or one farther than TURN_ONCE, are a manoeuvre: the fit restarts
    from the newest two observations, unfiltered, its scatter at least the miss.
    A track whose fitted position has kept within ``settle_radius`` [m] (plus
    SETTLE_SIGMAS of its standard deviation) of where it settled for ``settle_time`` [s],
    its fitted speed no more than SETTLE_SIGMAS of its spread above ``still_speed`` (motion
    the fit cannot tell from noise), stands still too, until it strays from there: at the mean
    of the observations since it settled, its velocity zero and without a spread. A pillar
    seen with 0.1 m of noise is fitted at about 0.1 m/s in random directions, never still
    by its speed, and its disc, grown by that spread over the horizon, held the robot
    before it for the rest of a run.
    """

    def __init__(self, timeout=1.0, smoothing=0.2, still_speed=0.05, window=1.0,
                 settle_radius=0.2, settle_time=3.0):
        if not timeout > 0:
            raise ValueError(f'track timeout: must be > 0, got {timeout}')
        if not 0 < smoothing <= 1:
            raise ValueError(f'track smoothing: must be in (0, 1], got {smoothing}')
        self.timeout = float(timeout)
        self.smoothing = float(smoothing)
        self.still_speed = float(still_speed)
        self.window = float(window)
        if not settle_radius >= 0:
            raise ValueError(f'track settle_radius: must be >= 0, got {settle_radius}')
        if not settle_time > 0:
            raise ValueError(f'track settle_time: must be > 0, got {settle_time}')
        self.settle_radius, self.settle_time = float(settle_radius), float(settle_time)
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
        self._anchor_n[rows[back]] = 0
        self._missed[rows[back]] = False
        same = np.abs(dt) < MIN_STEP
        self._pos[rows[same]] = p[same]
        self._radius[rows] = r

        new = ~same
        fit_tracks(rows[new], p[new], t[new], self._pos, self._stamp, self._vel,
                   self._observed, self._since, self._scatter, self._pos_std, self._vel_std,
                   self._hist_t, self._hist_x, self._hist_y, self._next, self._missed,
                   self._anchor, self._anchor_n, self._anchored, self.window,
                   self.smoothing, self.still_speed, self.settle_radius, self.settle_time)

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
        if not len(self):                        # a robot with a laser alone has none
            return NO_TRACKS
        rows = slice(None) if still_for is None else self.standing(now, still_for)
        ahead = np.clip(now - self._stamp[rows], 0.0, self.timeout)
        pos, vel = self._pos[rows], self._vel[rows]
        pos_std, vel_std = self._pos_std[rows], self._vel_std[rows]
        settled = self._stamp[rows] - self._anchored[rows] >= self.settle_time
        if settled.any():                        # a crowd of walkers has none
            vel = np.where(settled[:, None], 0.0, vel)
            vel_std = np.where(settled, 0.0, vel_std)
            pos_std = np.where(settled, np.sqrt(self._scatter[rows] / np.maximum(
                self._anchor_n[rows], 1)), pos_std)
            pos = np.where(settled[:, None], self._anchor[rows], pos)
        std = np.sqrt(pos_std ** 2 + (ahead * vel_std) ** 2
                      + (0.5 * UNSEEN_ACCEL * ahead ** 2) ** 2)
        return Tracks.trusted(pos + ahead[:, None] * vel, self._radius[rows], vel,
                              self._observed[rows], std, vel_std,
                              np.fmax(now - self._since[rows], 0.0))   # NaN: moving, 0
