"""Plain data types of the core and their validation.

Every array is float64. Positions and radii are in metres, velocities in m/s,
angles in radians, angular rates in rad/s, times in seconds.
"""
import math
from dataclasses import dataclass, field

import numpy as np


def finite_array(name, value, shape=None):
    """Return ``value`` as a float64 array, or raise ``ValueError`` naming ``name``.

    shape: expected shape, ``None`` entries match any length.
    """
    if shape == () and type(value) in (float, int):     # a plain number: checked cheaply
        if not math.isfinite(value):
            raise ValueError(f'{name}: contains NaN or inf')
        return np.asarray(float(value))
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f'{name}: not numeric ({exc})') from None
    if shape is not None:
        if arr.ndim != len(shape) or any(
                s is not None and s != a for s, a in zip(shape, arr.shape)):
            raise ValueError(f'{name}: expected shape {shape}, got {arr.shape}')
    if not np.isfinite(arr).all():
        raise ValueError(f'{name}: contains NaN or inf')
    return arr


@dataclass(frozen=True)
class RobotState:
    """Robot pose and the command in force.

    x, y [m], yaw [rad] in the odometry frame; v [m/s], w [rad/s] the measured
    (or last commanded) velocity.
    """

    x: float
    y: float
    yaw: float
    v: float = 0.0
    w: float = 0.0

    def __post_init__(self):
        for name in ('x', 'y', 'yaw', 'v', 'w'):
            val = finite_array(f'state.{name}', getattr(self, name), ())
            object.__setattr__(self, name, float(val))

    @property
    def position(self):
        """(2,) [m]."""
        return np.array([self.x, self.y])


@dataclass(frozen=True)
class Tracks:
    """Circular obstacle tracks, M of them.

    centers: (M, 2) [m]; radii: (M,) [m], >= 0; velocities: (M, 2) [m/s];
    observed: (M,) bool, True where the velocity is known (measured or estimated),
    False where it is a placeholder (zeros) and d0 falls back to eq. 8's other cases;
    position_std: (M,) [m] and velocity_std: (M,) [m/s], the standard deviations of the
    estimated centre and velocity (per axis; zeros: exact); still_for: (M,) [s], how long
    each has stood still (zeros: moving, or not known to stand); path: None (every track
    moves at constant velocity) or (M, P, 2) [m], each track's predicted centre at the
    times ``k * PATH_DT`` [s] from now, k = 0 .. P-1, and on along its last step (peers
    that said where they go, core.pilot.intents; the others' rows at constant velocity);
    assumed: None, or (M, P, 2) on the same times, what the objective is to plan with
    where a rule of the fleet differs from the best guess (``path``): a peer that gives
    way is assumed to stand; the braking check always takes the best guess; peer: None, or
    (M,) bool, True for the robots of a fleet matched to an intent (the braking check also
    takes them standing where they are: a robot may stop at any time, whatever it said).
    """

    centers: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    radii: np.ndarray = field(default_factory=lambda: np.zeros(0))
    velocities: np.ndarray = None
    observed: np.ndarray = None
    position_std: np.ndarray = None
    velocity_std: np.ndarray = None
    still_for: np.ndarray = None
    path: np.ndarray = None
    assumed: np.ndarray = None
    peer: np.ndarray = None

    def __post_init__(self):
        c = finite_array('tracks.centers', self.centers)
        c = c.reshape(-1, 2) if c.size == 0 else c
        if c.ndim != 2 or c.shape[1] != 2:
            raise ValueError(f'tracks.centers: expected shape (M, 2), got {c.shape}')
        m = c.shape[0]
        r = finite_array('tracks.radii', self.radii, (m,))
        if np.any(r < 0):
            raise ValueError('tracks.radii: negative radius')
        u = np.zeros((m, 2)) if self.velocities is None else finite_array(
            'tracks.velocities', self.velocities, (m, 2))
        if self.observed is None:
            obs = np.full(m, self.velocities is not None)
        else:
            obs = np.asarray(self.observed, dtype=bool)
            if obs.shape != (m,):
                raise ValueError(f'tracks.observed: expected shape ({m},), got {obs.shape}')
        object.__setattr__(self, 'centers', c)
        object.__setattr__(self, 'radii', r)
        object.__setattr__(self, 'velocities', u)
        object.__setattr__(self, 'observed', obs)
        for name in ('position_std', 'velocity_std', 'still_for'):
            std = np.zeros(m) if getattr(self, name) is None else finite_array(
                f'tracks.{name}', getattr(self, name), (m,))
            if np.any(std < 0):
                raise ValueError(f'tracks.{name}: negative')
            object.__setattr__(self, name, std)
        if self.path is not None:
            object.__setattr__(self, 'path', finite_array('tracks.path', self.path,
                                                          (m, None, 2)))
            if self.path.shape[1] < 2:
                raise ValueError('tracks.path: expected at least 2 points a track')
        if self.assumed is not None:
            if self.path is None:
                raise ValueError('tracks.assumed: only with a path')
            object.__setattr__(self, 'assumed', finite_array('tracks.assumed', self.assumed,
                                                             self.path.shape))
        if self.peer is not None:
            peer = np.asarray(self.peer, dtype=bool)
            if peer.shape != (m,):
                raise ValueError(f'tracks.peer: expected shape ({m},), got {peer.shape}')
            object.__setattr__(self, 'peer', peer)

    @classmethod
    def trusted(cls, centers, radii, velocities, observed, position_std, velocity_std,
                still_for, path=None, assumed=None, peer=None):
        """Tracks of arrays the core made itself (shapes and values already right: subsets,
        concatenations, the trackers' own tables), without the validation a tick would
        otherwise pay for each of them."""
        t = object.__new__(cls)
        for name, value in zip(_FIELDS + _EXTRA, (
                centers, radii, velocities, observed, position_std, velocity_std, still_for,
                path, assumed, peer)):
            object.__setattr__(t, name, value)
        return t

    def __len__(self):
        return self.centers.shape[0]

    def subset(self, index):
        """Tracks at ``index`` (an integer index array or a boolean mask)."""
        return Tracks.trusted(*(getattr(self, name)[index] for name in _FIELDS),
                              *(None if getattr(self, name) is None
                                else getattr(self, name)[index] for name in _EXTRA))

    def standing(self, index):
        """The tracks at ``index`` standing where they are now (no path, no velocity)."""
        m = len(self.centers[index])
        return Tracks.trusted(self.centers[index], self.radii[index], np.zeros((m, 2)),
                              np.ones(m, dtype=bool), self.position_std[index],
                              self.velocity_std[index], np.zeros(m))

    def constant_velocity_path(self, steps, assumed=False):
        """(M, steps, 2) the centres at ``k * PATH_DT`` [s], k < steps, as
        :meth:`predicted` gives them (at constant velocity without a ``path``)."""
        return self.predicted(np.arange(steps) * PATH_DT, assumed).transpose(1, 0, 2)

    def inflated_radii(self, t, gain):
        """Radii grown by ``gain`` standard deviations of the predicted centre at times t
        (K,) [s]: (K, M) [m], radius + gain * hypot(position_std, t * velocity_std)."""
        t = np.asarray(t, dtype=float)[..., None]
        return self.radii + gain * np.hypot(self.position_std, t * self.velocity_std)

    def predicted(self, t, assumed=False):
        """Predicted centres at times t from now: (...,) [s] -> (..., M, 2) [m], linear
        between the points of ``path`` (of ``assumed`` instead, with ``assumed`` and one
        there), else at constant velocity."""
        t = np.asarray(t, dtype=float)
        path = self.assumed if assumed and self.assumed is not None else self.path
        if path is None:
            return self.centers + t[..., None, None] * self.velocities
        s = t / PATH_DT
        k = np.clip(np.floor(s).astype(int), 0, path.shape[1] - 2)
        f = (s - k)[..., None, None]
        a = np.moveaxis(path[:, k], 0, -2)                          # (..., M, 2)
        b = np.moveaxis(path[:, k + 1], 0, -2)
        return a + f * (b - a)


PATH_DT = 0.1
"""Spacing [s] of the points of Tracks.path."""
NO_TRACKS = Tracks()
"""No obstacle (what an empty tracker gives; shared, never to be written to)."""

_FIELDS = ('centers', 'radii', 'velocities', 'observed', 'position_std', 'velocity_std',
           'still_for')
_EXTRA = ('path', 'assumed', 'peer')


def concat_tracks(parts):
    """Several Tracks as one, in order."""
    parts = list(parts)
    parts = [t for t in parts if len(t)] or parts[:1]
    if len(parts) == 1:
        return parts[0]
    steps = max((t.path.shape[1] for t in parts if t.path is not None), default=0)
    paths = [t.constant_velocity_path(steps) if t.path is None else t.path for t in parts] \
        if steps else None
    assumed = None if all(t.assumed is None for t in parts) else np.concatenate(
        [p if t.assumed is None else t.assumed for t, p in zip(parts, paths)])
    peer = None if all(t.peer is None for t in parts) else np.concatenate(
        [np.zeros(len(t), dtype=bool) if t.peer is None else t.peer for t in parts])
    return Tracks.trusted(*(np.concatenate([getattr(t, name) for t in parts])
                            for name in _FIELDS),
                          path=None if paths is None else np.concatenate(paths),
                          assumed=assumed, peer=peer)
