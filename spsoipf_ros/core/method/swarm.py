"""Particle swarm in a normalised command space (docs/method.md, paper eqs. 11-14).

Particles live in the unit square; :func:`to_commands` maps them to (v, w) within the
bounds, so one clamp and one velocity limit serve both dimensions, and distances between
particles (the evolutionary factor) weigh v and w alike.
"""
from dataclasses import dataclass

import numpy as np

from ..base.compiled import jit
from ..base.kernels import spread_factor


@dataclass
class Swarm:
    """Swarm state, P particles in [0, 1]^2.

    positions, velocities, best_positions: (P, 2); best_costs: (P,) personal best scores
    (stale across ticks: re-scored before use).
    """

    positions: np.ndarray
    velocities: np.ndarray
    best_positions: np.ndarray
    best_costs: np.ndarray

    def __len__(self):
        return self.positions.shape[0]

    @property
    def spread(self):
        """Largest extent of the positions along either axis of the unit square."""
        return float(np.ptp(self.positions, axis=0).max()) if len(self) else 0.0

    def copy(self):
        return Swarm(self.positions.copy(), self.velocities.copy(),
                     self.best_positions.copy(), self.best_costs.copy())


def init_swarm(rng, n, speed_fraction):
    """Uniform positions in the unit square, uniform velocities within +-speed_fraction."""
    pos = rng.uniform(0.0, 1.0, (n, 2))
    vel = rng.uniform(-speed_fraction, speed_fraction, (n, 2))
    return Swarm(pos, vel, pos.copy(), np.full(n, np.inf))


def to_commands(unit, low, high):
    """(..., 2) unit-square points -> (v, w) commands in [low, high]."""
    return low + unit * (high - low)


def evolutionary_factor(positions, best_index):
    """APSO evolutionary factor f_e in [0, 1] (Zhan et al. 2009).

    d_i is particle i's mean distance to the others; f_e = (d_g - d_min) / (d_max - d_min)
    with d_g that of the globally best particle; 0 when all d_i are equal.
    """
    if positions.shape[0] < 2:
        return 0.0
    return float(spread_factor(np.ascontiguousarray(positions, dtype=float), int(best_index)))


def adaptive_inertia(f_e):
    """APSO inertia w = 1 / (1 + 1.5 exp(-2.6 f_e)), in [0.4, 0.9] for f_e in [0, 1]."""
    return 1.0 / (1.0 + 1.5 * np.exp(-2.6 * f_e))


def move(swarm, global_best, inertia, c1, c2, speed_fraction, rng):
    """One velocity and position update (eq. 11-12) in place, velocities and positions
    clamped. global_best: (2,) unit-square point."""
    n = len(swarm)
    r1 = rng.uniform(0.0, 1.0, n)
    r2 = rng.uniform(0.0, 1.0, n)
    swarm.velocities, swarm.positions = _move(
        swarm.velocities, swarm.positions, swarm.best_positions,
        np.asarray(global_best, dtype=float), r1, r2, float(inertia), float(c1), float(c2),
        float(speed_fraction))


@jit
def _move(vel, pos, best, global_best, r1, r2, inertia, c1, c2, speed_fraction):
    """:func:`move`'s update of (P, 2) velocities and positions with (P,) draws r1, r2."""
    new_vel, new_pos = np.empty_like(vel), np.empty_like(pos)
    for i in range(vel.shape[0]):
        for d in range(2):
            v = (inertia * vel[i, d] + c1 * r1[i] * (best[i, d] - pos[i, d])
                 + c2 * r2[i] * (global_best[d] - pos[i, d]))
            v = min(max(v, -speed_fraction), speed_fraction)
            new_vel[i, d] = v
            new_pos[i, d] = min(max(pos[i, d] + v, 0.0), 1.0)
    return new_vel, new_pos


def remember(swarm, costs):
    """Update personal bests (eq. 13) with the costs (P,) of the current positions."""
    better = costs < swarm.best_costs
    swarm.best_positions[better] = swarm.positions[better]
    swarm.best_costs[better] = costs[better]
