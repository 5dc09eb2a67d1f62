"""Obstacle tracks from stamped observations: velocity estimation, expiry and prediction."""
import numpy as np

from .types import Tracks


class TrackTable:
    """Tracks keyed by any hashable id, each a circle seen at stamped positions.

    A track's velocity is observed once it has been seen twice: the least-squares slope of
    its positions over the last ``window`` [s] (the finite difference of the last two when
    the window holds no more), low-pass filtered with ``smoothing`` in (0, 1] (1 = no
    filter); its position is that line at the newest stamp, so position noise is
    averaged out of both.
    Tracks not refreshed within ``timeout`` [s] expire. A track whose estimated speed stays
    below ``still_speed`` [m/s] is standing still since the first such observation.
    """

    def __init__(self, timeout=1.0, smoothing=0.5, still_speed=0.05, window=0.5):
        if not timeout > 0:
            raise ValueError(f'track timeout: must be > 0, got {timeout}')
        if not 0 < smoothing <= 1:
            raise ValueError(f'track smoothing: must be in (0, 1], got {smoothing}')
        self.timeout = float(timeout)
        self.smoothing = float(smoothing)
        self.still_speed = float(still_speed)
        self.window = float(window)
        # key -> [position (2,), radius, stamp, velocity (2,) or None, still since [s] or
        #         None, history [(stamp, position)] within the window]
        self._tracks = {}

    def __len__(self):
        return len(self._tracks)

    def clear(self):
        self._tracks.clear()

    def remove(self, key):
        self._tracks.pop(key, None)

    def update(self, key, position, radius, stamp):
        """Record track ``key`` at ``position`` (2,) [m] with ``radius`` [m] at ``stamp`` [s].

        An observation older than the one held (time went backwards, e.g. a simulator
        reset) restarts the track's velocity estimate.
        """
        position = np.asarray(position, dtype=float)
        old = self._tracks.get(key)
        velocity = None
        history = [(float(stamp), position)]
        if old is not None:
            dt = stamp - old[2]
            if dt < 0:                        # time went back: start the track afresh
                old = None
            elif dt == 0:
                velocity, history = old[3], old[5]
            else:
                history = [h for h in old[5] if h[0] >= stamp - self.window] + history
                if len(history) < 2:
                    history = [old[5][-1]] + history
                t = np.array([h[0] for h in history]) - stamp
                p = np.array([h[1] for h in history])
                tc = t - t.mean()
                raw = (tc[:, None] * (p - p.mean(axis=0))).sum(axis=0) / (tc * tc).sum()
                position = p.mean(axis=0) - raw * t.mean()          # the fit at this stamp
                velocity = raw if old[3] is None else \
                    self.smoothing * raw + (1.0 - self.smoothing) * old[3]
        still = velocity is not None and float(np.hypot(*velocity)) < self.still_speed
        since = (old[4] if old is not None and old[4] is not None and old[4] <= stamp
                 else float(stamp)) if still else None
        self._tracks[key] = [position, float(radius), float(stamp), velocity, since, history]

    def expire(self, now):
        """Drop tracks last seen more than ``timeout`` before ``now`` [s] (or in its future
        by more than that, which a clock reset leaves behind)."""
        stale = [k for k, t in self._tracks.items() if abs(now - t[2]) > self.timeout]
        for k in stale:
            del self._tracks[k]
        return len(stale)

    def tracks(self, now, still_for=None):
        """Tracks predicted to time ``now`` [s] at their estimated velocity; with
        ``still_for`` [s], only those standing still for at least that long."""
        rows = list(self._tracks.values())
        if still_for is not None:
            rows = [r for r in rows if r[4] is not None and now - r[4] >= still_for]
        if not rows:
            return Tracks()
        pos = np.array([r[0] for r in rows])
        stamps = np.array([r[2] for r in rows])
        observed = np.array([r[3] is not None for r in rows])
        vel = np.array([r[3] if r[3] is not None else (0.0, 0.0) for r in rows])
        ahead = np.clip(now - stamps, 0.0, self.timeout)[:, None]
        return Tracks(pos + ahead * vel, np.array([r[1] for r in rows]), vel, observed)
