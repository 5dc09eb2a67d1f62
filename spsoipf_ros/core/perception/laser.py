"""A planar laser scan: its validation, its points, and its simulation by ray casting.

Angles are in the laser's frame [rad], counter-clockwise from its x axis; ranges [m].
REP 117's readings: a finite range in [range_min, range_max] is a return; +inf means
nothing within range along the beam; anything else (NaN, -inf, out of range) is no
reading at all.
"""
from dataclasses import dataclass
from functools import cached_property

import numpy as np

MAX_BEAMS = 100_000
"""More beams than this in one scan is a corrupt message, not a laser."""


@dataclass(frozen=True)
class LaserPose:
    """Where the laser sits on the robot: x, y [m] and yaw [rad] in the base frame."""

    x: float = 0.0
    y: float = 0.0
    yaw: float = 0.0

    def in_world(self, x, y, yaw):
        """The laser's pose (x, y, yaw) in the world for a robot pose there."""
        c, s = np.cos(yaw), np.sin(yaw)
        return x + c * self.x - s * self.y, y + s * self.x + c * self.y, yaw + self.yaw


@dataclass(frozen=True)
class LaserSpec:
    """A simulated laser: ``beams`` beams spread evenly over ``fov`` [rad] centred on its x
    axis, read ``rate`` times a second [Hz], returns within [range_min, range_max] [m],
    Gaussian range ``noise`` [m], a ``dropout`` fraction of beams returning nothing."""

    rate: float = 10.0
    fov: float = np.radians(270.0)
    beams: int = 720
    range_min: float = 0.1
    range_max: float = 30.0
    noise: float = 0.01
    dropout: float = 0.0

    def __post_init__(self):
        if not (self.rate > 0 and 0 < self.fov <= 2 * np.pi and self.beams >= 2
                and 0 <= self.range_min < self.range_max):
            raise ValueError(f'laser: bad rate, fov, beams or ranges in {self}')

    @property
    def increment(self):
        """Angle between beams [rad] (a full turn has no beam twice)."""
        full = self.fov >= 2 * np.pi - 1e-9
        return self.fov / (self.beams if full else self.beams - 1)

    @cached_property
    def angles(self):
        """(beams,) [rad] in the laser's frame."""
        return -self.fov / 2 + self.increment * np.arange(self.beams)

    def read(self, pose, centers, radii, boxes, rng, stamp):
        """The Scan a laser at world ``pose`` (x, y, yaw) takes of discs and boxes (see
        :func:`simulate`) at ``stamp`` [s]; also the disc each beam hit (N,) (-1: none)."""
        ranges, hit = simulate(pose, self.angles, centers, radii, boxes, self.range_min,
                               self.range_max, rng, self.noise, self.dropout)
        return Scan(ranges, -self.fov / 2, self.increment, self.range_min, self.range_max,
                    stamp), hit


PRESETS = {
    'hokuyo': LaserSpec(),
    'lds01': LaserSpec(rate=5.0, fov=2 * np.pi, beams=360, range_min=0.12, range_max=3.5),
}
"""Lasers to simulate by name: a Hokuyo UTM-30LX-like one (270 deg, 720 beams, 0.1-30 m,
10 Hz; the BARN challenge's Jackal carries one) and a TurtleBot3 LDS-01-like one (360
beams over a full turn, 0.12-3.5 m, 5 Hz)."""


@dataclass(frozen=True)
class Scan:
    """One scan. ranges: (N,) [m]; beam i at angle_min + i * angle_increment [rad];
    range_min, range_max [m]; stamp [s] (the time of its first beam). Its beams' angles
    and kinds (:attr:`returns`, :attr:`clear`) are worked out once, on first use."""

    ranges: np.ndarray
    angle_min: float
    angle_increment: float
    range_min: float
    range_max: float
    stamp: float

    def __post_init__(self):
        r = np.asarray(self.ranges, dtype=float)
        if r.ndim != 1 or not 0 < len(r) <= MAX_BEAMS:
            raise ValueError(f'scan.ranges: expected 1 to {MAX_BEAMS} beams, got shape '
                             f'{r.shape}')
        for name in ('angle_min', 'angle_increment', 'range_min', 'range_max', 'stamp'):
            if not np.isfinite(getattr(self, name)):
                raise ValueError(f'scan.{name} is not finite ({getattr(self, name)})')
        if not self.angle_increment > 0:
            raise ValueError(f'scan.angle_increment must be > 0, got {self.angle_increment}')
        if len(r) * self.angle_increment > 2 * np.pi + 1e-6:
            raise ValueError(f'scan: {len(r)} beams of {self.angle_increment} rad span more '
                             'than a turn')
        if not 0 <= self.range_min < self.range_max:
            raise ValueError(f'scan: range_min {self.range_min} must be >= 0 and below '
                             f'range_max {self.range_max}')
        object.__setattr__(self, 'ranges', r)

    @cached_property
    def angles(self):
        """(N,) beam angles [rad]."""
        return self.angle_min + self.angle_increment * np.arange(len(self.ranges))

    @cached_property
    def returns(self):
        """(N,) bool, the beams that hit something within range."""
        r = self.ranges
        with np.errstate(invalid='ignore'):
            return np.isfinite(r) & (r >= self.range_min) & (r <= self.range_max)

    @cached_property
    def clear(self):
        """(N,) bool, the beams that saw nothing within range (+inf, or beyond
        range_max): free space up to range_max."""
        r = self.ranges
        with np.errstate(invalid='ignore'):
            return (r > self.range_max) & ~np.isnan(r)

    def points(self, pose):
        """Returns in the world for the laser at ``pose`` (x, y, yaw): ((K, 2) [m], (K,)
        beam indices)."""
        idx = np.flatnonzero(self.returns)
        a = self.angles[idx] + pose[2]
        r = self.ranges[idx]
        return np.column_stack([pose[0] + r * np.cos(a), pose[1] + r * np.sin(a)]), idx


def cast(origin, angles, centers, radii, boxes, range_max):
    """Ranges [m] of rays from ``origin`` (2,) at world ``angles`` (N,) [rad] to the nearest
    disc (centers (M, 2), radii (M,)) or axis-aligned box (boxes (B, 4) x0, y0, x1, y1):
    ((N,) ranges, inf where nothing lies within ``range_max``; (N,) index of the disc hit,
    -1 for a box or nothing). An origin inside a disc or box sees it at range 0."""
    d = np.column_stack([np.cos(angles), np.sin(angles)])          # (N, 2)
    best = np.full(len(d), np.inf)
    hit = np.full(len(d), -1)
    if len(centers):
        rel = np.asarray(centers, dtype=float) - origin              # (M, 2)
        along = d @ rel.T                                            # (N, M)
        perp2 = np.einsum('ij,ij->i', rel, rel)[None] - along ** 2
        half = np.sqrt(np.maximum(np.asarray(radii)[None] ** 2 - perp2, 0.0))
        t = np.where(along - half > 0, along - half, np.where(along + half > 0, 0.0, np.inf))
        t = np.where(perp2 <= np.asarray(radii)[None] ** 2, t, np.inf)
        hit = np.argmin(t, axis=1)
        best = t[np.arange(len(d)), hit]
        hit = np.where(np.isfinite(best), hit, -1)
    if len(boxes):
        b = np.asarray(boxes, dtype=float)
        near = np.hypot(np.maximum(np.maximum(b[:, 0] - origin[0], origin[0] - b[:, 2]), 0),
                        np.maximum(np.maximum(b[:, 1] - origin[1], origin[1] - b[:, 3]), 0))
        b = b[near <= range_max]                    # out of reach of every beam
        with np.errstate(divide='ignore', invalid='ignore'):
            inv = 1.0 / d                                            # (N, 2), inf on axes
            tx0, tx1 = ((b[None, :, 0] - origin[0]) * inv[:, :1],
                        (b[None, :, 2] - origin[0]) * inv[:, :1])
            ty0, ty1 = ((b[None, :, 1] - origin[1]) * inv[:, 1:],
                        (b[None, :, 3] - origin[1]) * inv[:, 1:])
            enter = np.maximum(np.fmin(tx0, tx1), np.fmin(ty0, ty1))
            leave = np.minimum(np.fmax(tx0, tx1), np.fmax(ty0, ty1))
        tb = np.where((leave >= np.maximum(enter, 0.0)), np.maximum(enter, 0.0), np.inf)
        tb = tb.min(axis=1, initial=np.inf)
        hit = np.where(tb < best, -1, hit)
        best = np.minimum(best, tb)
    return np.where(best <= range_max, best, np.inf), hit


def simulate(pose, angles, centers, radii, boxes, range_min, range_max, rng=None, noise=0.0,
             dropout=0.0):
    """Ranges a laser at ``pose`` (x, y, yaw) reads at its ``angles`` (N,) [rad]: the
    ray-cast ranges (see :func:`cast`) with Gaussian range ``noise`` [m] and a ``dropout``
    fraction of the beams returning nothing (+inf), drawn from ``rng``
    (numpy.random.Generator). Returns ((N,) ranges, (N,) disc index hit or -1)."""
    r, hit = cast(np.asarray(pose[:2], dtype=float), np.asarray(angles) + pose[2], centers,
                  radii, boxes, range_max)
    if noise:
        r = r + rng.normal(0.0, noise, r.shape)
    if dropout:
        r = np.where(rng.uniform(size=r.shape) < dropout, np.inf, r)
    r = np.where(r < range_min, -np.inf, r)         # too near to read (REP 117)
    return np.where(r > range_max, np.inf, r), np.where(np.isfinite(r), hit, -1)
