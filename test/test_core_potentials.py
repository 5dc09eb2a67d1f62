"""Forces against finite-difference gradients; GNRON; d0's three cases."""
import numpy as np
import pytest

from spsoipf_ros.core.method.influence import influence_distance
from spsoipf_ros.core.method.potentials import (
    attractive_force,
    attractive_potential,
    repulsive_force,
    repulsive_potential,
)


def numeric_gradient(f, q, h=1e-6):
    grad = np.zeros_like(q)
    for k in range(q.shape[-1]):
        e = np.zeros(q.shape[-1])
        e[k] = h
        grad[..., k] = (f(q + e) - f(q - e)) / (2 * h)
    return grad


def assert_force_is_gradient(force, potential, q):
    expected = -numeric_gradient(potential, q)
    err = np.linalg.norm(force - expected, axis=-1)
    scale = np.maximum(np.linalg.norm(expected, axis=-1), 1e-3)
    assert np.all(err / scale < 1e-5), np.max(err / scale)


GOAL = np.array([1.0, -2.0])


@pytest.mark.parametrize('radius', [0.5, 3.0, 7.0])   # both sides of d_goal = 2
def test_attractive_force_is_negative_gradient(radius):
    rng = np.random.default_rng(1)
    ang = rng.uniform(-np.pi, np.pi, 200)
    q = GOAL + radius * rng.uniform(0.5, 1.5, (200, 1)) * np.stack([np.cos(ang), np.sin(ang)], 1)
    q = q[np.abs(np.linalg.norm(q - GOAL, axis=1) - 2.0) > 1e-3]
    assert_force_is_gradient(attractive_force(q, GOAL, 1.3, 2.0),
                             lambda p: attractive_potential(p, GOAL, 1.3, 2.0), q)


def test_attractive_is_continuous_at_switch():
    eps, d = 0.7, 2.0
    q_in, q_out = GOAL + [d - 1e-9, 0], GOAL + [d + 1e-9, 0]
    assert attractive_potential(q_in, GOAL, eps, d) == pytest.approx(
        attractive_potential(q_out, GOAL, eps, d), abs=1e-8)
    np.testing.assert_allclose(attractive_force(q_in, GOAL, eps, d),
                               attractive_force(q_out, GOAL, eps, d), atol=1e-8)


@pytest.mark.parametrize('power,cap', [(2.0, np.inf), (2.0, 2.0), (1.0, 3.0), (0.0, np.inf)])
def test_repulsive_force_is_negative_gradient(power, cap):
    rng = np.random.default_rng(2)
    centers = np.array([[0.0, 0.0], [3.0, 1.0], [-2.0, 2.5]])
    radii = np.array([0.5, 1.0, 0.2])
    d0 = np.array([1.5, 2.5, 1.0])
    q = rng.uniform(-4, 5, (4000, 2))
    clear = np.linalg.norm(q[:, None] - centers, axis=-1) - radii - 0.2
    rho_g = np.linalg.norm(q - GOAL, axis=1)
    # away from the kinks: the floor, the d0 edge and the goal-factor cap
    ok = (np.all((clear > 0.05) & (np.abs(clear - d0) > 1e-3), axis=1)
          & (np.abs(rho_g - cap) > 1e-3) & (rho_g > 1e-3) & np.any(clear < d0, axis=1))
    q = q[ok][:300]
    assert len(q) > 100
    args = (centers, radii, 0.2, GOAL, 0.8, d0, power, cap)
    force = repulsive_force(q, *args).sum(axis=1)
    assert_force_is_gradient(force, lambda p: repulsive_potential(p, *args).sum(axis=-1), q)


def test_repulsion_vanishes_outside_d0_and_at_goal():
    c, r = np.array([[0.0, 0.0]]), np.array([0.5])
    assert repulsive_potential(np.array([2.0, 0.0]), c, r, 0.2, GOAL, 1.0, 1.0)[0] == 0.0
    at_goal = repulsive_potential(GOAL, c + GOAL + [1.0, 0], r, 0.2, GOAL, 1.0, 1.0)
    assert at_goal[0] == 0.0


def test_overlap_has_finite_potential_and_force():
    c, r = np.array([[0.0, 0.0]]), np.array([1.0])
    q = np.array([[0.3, 0.1], [0.0, 0.0]])
    assert np.all(np.isfinite(repulsive_potential(q, c, r, 0.2, GOAL, 1.0, 1.0)))
    assert np.all(np.isfinite(repulsive_force(q, c, r, 0.2, GOAL, 1.0, 1.0)))


def total_along_line(power, goal, center, radius):
    xs = np.linspace(0.0, goal[0] + 0.25, 2001)
    q = np.stack([xs, np.zeros_like(xs)], axis=1)
    u = attractive_potential(q, goal, 1.0, 2.0) + repulsive_potential(
        q, center[None], np.array([radius]), 0.2, goal, 3.0, 2.0, power).sum(axis=-1)
    return xs, u


def test_gnron_improved_field_has_its_minimum_at_the_goal():
    goal = np.array([5.0, 0.0])
    radius = 1.5
    center = np.array([goal[0] + 0.3 + 0.2 + radius, 0.0])    # surface 0.3 m beyond the goal
    xs, u = total_along_line(2.0, goal, center, radius)
    assert abs(xs[np.argmin(u)] - goal[0]) < 0.01
    xs, u = total_along_line(0.0, goal, center, radius)        # classic: pushed short
    assert goal[0] - xs[np.argmin(u)] > 0.1


def test_influence_distance_three_cases():
    u = np.array([[0.3, 0.4], [0.0, 0.0], [0.0, 0.0]])
    observed = np.array([True, False, False])
    T, d01, vmax, qdot = 1.5, 0.4, 0.8, 0.6
    d0 = influence_distance(qdot, u, observed, T, d01, vmax, max_obstacle_speed=1.2)
    assert d0[0] == pytest.approx(1.5 * (0.6 + 0.5) + 0.4)      # velocity observed
    assert d0[1] == pytest.approx(1.5 * (0.6 + 1.2) + 0.4)      # max obstacle speed known
    d0 = influence_distance(qdot, u, observed, T, d01, vmax)
    assert d0[2] == pytest.approx(1.5 * 2 * 0.8 + 0.4)          # nothing known
    per_particle = influence_distance(np.array([[0.0], [0.8]]), u, observed, T, d01, vmax)
    assert per_particle.shape == (2, 3)
    assert per_particle[1, 0] - per_particle[0, 0] == pytest.approx(1.5 * 0.8)
