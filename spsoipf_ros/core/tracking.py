"""Obstacle tracks from stamped observations: velocity estimation, expiry and prediction."""
import numpy as np

from .types import Tracks


class TrackTable:
    """Tracks keyed by any hashable id, each a circle seen at stamped positions.

    A track's velocity is observed once it has been seen twice: the finite difference of
    its last two positions, low-pass filtered with ``smoothing`` in (0, 1] (1 = no filter).
    Tracks not refreshed within ``timeout`` [s] expire. A track whose estimated speed stays
    below ``still_speed`` [m/s] is standing still since the first such observation.
    """

    def __init__(self, timeout=1.0, smoothing=0.5, still_speed=0.05):
        if not timeout > 0:
            raise ValueError(f'track timeout: must be > 0, got {timeout}')
        if not 0 < smoothing <= 1:
            raise ValueError(f'track smoothing: must be in (0, 1], got {smoothing}')
        self.timeout = float(timeout)
        self.smoothing = float(smoothing)
        self.still_speed = float(still_speed)
        # key -> [position (2,), radius, stamp, velocity (2,) or None, still since [s] or None]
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
        if old is not None:
            dt = stamp - old[2]
            if dt <= 0:
                velocity = old[3] if dt == 0 else None
            else:
                raw = (position - old[0]) / dt
                velocity = raw if old[3] is None else \
                    self.smoothing * raw + (1.0 - self.smoothing) * old[3]
        still = velocity is not None and float(np.hypot(*velocity)) < self.still_speed
        since = (old[4] if old is not None and old[4] is not None and old[4] <= stamp
                 else float(stamp)) if still else None
        self._tracks[key] = [position, float(radius), float(stamp), velocity, since]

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
