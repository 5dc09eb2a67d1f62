"""The compiled loops of core.base.kernels against array formulas written out here, and the
plain-Python fallback (no numba) against the compiled code."""
import math

import numpy as np
import pytest

from spsoipf_ros.core.base import kernels
from spsoipf_ros.core.guidance.map_field import MapField
from spsoipf_ros.core.guidance.static_world import CostToGo, StaticWorld


def scene(seed, n=12, k=8, m=5):
    rng = np.random.default_rng(seed)
    x, y = rng.uniform(-2, 2, (2, n, k))
    ox, oy = rng.uniform(-2, 2, (2, k, m))
    radii = rng.uniform(0.1, 0.6, (k, m))
    return rng, x, y, ox, oy, radii


@pytest.mark.parametrize('seed', range(4))
def test_disc_clearances_and_the_barrier_equal_their_array_formulas(seed):
    rng, x, y, ox, oy, radii = scene(seed)
    c = kernels.disc_clearances(x, y, ox, oy, radii)
    expect = np.hypot(x[None] - ox.T[:, None], y[None] - oy.T[:, None]) - radii.T[:, None]
    np.testing.assert_allclose(c, expect, atol=1e-12)
    shift = rng.uniform(0, 0.2, (5, 8))
    walls = rng.uniform(-0.1, 1.0, (12, 8))
    end = rng.integers(0, 8, 12)
    margin = 0.3
    got = kernels.barrier_cost(c, shift, walls, end, margin)
    raised = c + shift[:, None, :]
    active = np.arange(8) <= end[:, None]
    short = np.maximum(margin - raised, 0).sum(axis=0) + np.maximum(margin - walls, 0)
    hit = (np.minimum(raised.min(axis=0), walls) < margin) & active
    first = np.where(hit.any(axis=1), hit.argmax(axis=1), 8)
    expect = np.where(first < 8, 1 + (8 - first) / 8, 0) \
        + np.where(active, short, 0).mean(axis=1) / margin
    assert hit.any() and not hit.all()                     # both branches exercised
    np.testing.assert_allclose(got, expect, atol=1e-12)


def test_repulsion_squares_are_the_squared_influence_gap_below_d0_only():
    c = np.array([[[0.05, 0.5, 2.0]]])                     # (1, 1, 3) [m]
    speed = np.array([[0.0, 0.5, 0.5]])
    got = kernels.repulsion_squares(c, speed, np.array([1.0]), np.array([1.0]),
                                    np.array([np.inf]), 0.1)
    # d0 = 1 + speed: 1.0, 1.5, 1.5; the first clearance is floored at 0.1
    np.testing.assert_allclose(got, [[(1 / 0.1 - 1) ** 2, (1 / 0.5 - 1 / 1.5) ** 2, 0.0]])
    capped = kernels.repulsion_squares(c, speed, np.array([1.0]), np.array([1.0]),
                                       np.array([0.4]), 0.1)
    np.testing.assert_allclose(capped, [[(1 / 0.1 - 1 / 0.4) ** 2, 0.0, 0.0]])


@pytest.mark.parametrize('best', [0, 4, 8])
def test_the_spread_factor_places_the_best_s_mean_distance_between_the_least_and_most(best):
    p = np.random.default_rng(3).uniform(0, 1, (9, 2))
    mean = np.hypot(*(p[:, None] - p[None]).transpose(2, 0, 1)).sum(axis=1) / 8
    expect = (mean[best] - mean.min()) / (mean.max() - mean.min())
    assert kernels.spread_factor(p, best) == pytest.approx(expect, abs=1e-12)
    assert kernels.spread_factor(np.zeros((4, 2)), 1) == 0.0           # all alike


@pytest.mark.parametrize('seed', range(4))
def test_near_obstacles_keeps_every_obstacle_within_reach_of_a_pose(seed):
    _, x, y, ox, oy, radii = scene(seed, m=30)
    ox, oy = 3 * ox, 3 * oy
    reach = np.full(30, 0.5)
    near = kernels.near_obstacles(x, y, ox, oy, radii, reach)
    gap = (np.hypot(x[None] - ox.T[:, None], y[None] - oy.T[:, None])
           - radii.T[:, None]).min(axis=(1, 2))                                # (M,)
    assert np.all(near[gap <= 0.5])                        # a lower bound: none missed
    assert not near.all()                                  # and it does prune


def test_soonest_contact_solves_the_quadratic():
    # a walker 3 m ahead at 1 m/s towards a point, discs summing to 1 m: contact at 2 s
    s = kernels.soonest_contact(np.array([0.0, 0.0, 10.0]), np.zeros(3),
                                np.array([0.0, 0.5, 0.0]), np.array([3.0]), np.zeros(1),
                                np.array([-1.0]), np.zeros(1), np.array([0.5]),
                                np.zeros(1), np.zeros(1), 1.0, 0.5)
    np.testing.assert_allclose(s, [2.0, 1.5, np.inf])     # from t = 0.5 s: 1.5 s later
    standing = kernels.soonest_contact(np.zeros(1), np.zeros(1), np.zeros(1), np.zeros(1),
                                       np.zeros(1), np.zeros(1), np.zeros(1), np.ones(1),
                                       np.zeros(1), np.zeros(1), 1.0, 0.5)
    assert standing[0] == np.inf                           # obstacles at rest are skipped


def test_cost_to_go_is_the_least_over_the_nine_cells_around():
    rng = np.random.default_rng(3)
    distance = rng.uniform(0, 5, (6, 7))
    distance[2, 3] = np.inf
    field = CostToGo(distance, np.array([-1.0, 2.0]), 0.5, np.zeros(2))
    points = rng.uniform([-1.5, 1.5], [3.0, 5.5], (50, 2))
    got = field(points)
    for p, value in zip(points, got):
        i0, j0 = (int(math.floor(v)) for v in (p[::-1] - [2.0, -1.0]) / 0.5)
        best = min(distance[i, j] + math.hypot(*(p - [-1 + (j + 0.5) * 0.5,
                                                      2 + (i + 0.5) * 0.5]))
                   for i in np.clip(i0 + np.arange(-1, 2), 0, 5)
                   for j in np.clip(j0 + np.arange(-1, 2), 0, 6))
        assert value == pytest.approx(best, abs=1e-12)


def test_mean_to_end_and_first_within():
    v = np.arange(12.0).reshape(3, 4)
    np.testing.assert_allclose(kernels.mean_to_end(v, np.array([0, 3, 1])), [0, 5.5, 8.5])
    d = np.array([[3.0, 2.0, 0.1, 0.0], [3.0, 2.0, 1.0, 0.5]])
    np.testing.assert_array_equal(kernels.first_within(d, 0.2), [2, 3])


@pytest.mark.parametrize('seed', range(2))
def test_the_plain_python_fallback_gives_what_the_compiled_code_gives(seed):
    """Without numba, core.base.compiled.jit leaves the functions as they are written."""
    rng, x, y, ox, oy, radii = scene(seed)
    c = kernels.disc_clearances(x, y, ox, oy, radii)
    for name, args in [('disc_clearances', (x, y, ox, oy, radii)),
                       ('barrier_cost', (c, np.zeros((5, 8)), np.full((12, 8), np.inf),
                                         np.full(12, 7), 0.2)),
                       ('repulsion_squares', (c, np.abs(x), np.ones(5), np.ones(5),
                                              np.full(5, np.inf), 0.05)),
                       ('near_obstacles', (x, y, ox, oy, radii, np.full(5, 0.3))),
                       ('spread_factor', (np.column_stack([x[:, 0], y[:, 0]]), 2))]:
        compiled = getattr(kernels, name)
        if not hasattr(compiled, 'py_func'):
            pytest.skip('numba is not installed: nothing compiled')
        np.testing.assert_allclose(compiled.py_func(*args), compiled(*args), atol=1e-12)


def test_the_map_clearance_is_the_bilinear_interpolant_of_its_field():
    rng = np.random.default_rng(5)
    occupied = rng.uniform(size=(12, 9)) < 0.2
    field = MapField(occupied, 0.2, (1.0, -2.0))
    points = rng.uniform([-1.0, -4.0], [4.0, 1.0], (200, 2))    # inside, and out of, the map
    row, col = field._cells(points)
    r0, c0 = row.astype(int), col.astype(int)
    fr, fc = row - r0, col - c0
    f = field.field
    expect = (1 - fr) * ((1 - fc) * f[r0, c0] + fc * f[r0, c0 + 1]) \
        + fr * ((1 - fc) * f[r0 + 1, c0] + fc * f[r0 + 1, c0 + 1])
    np.testing.assert_allclose(field.clearance(points), expect, atol=1e-12)
    assert field.clearance(points.reshape(10, 20, 2)).shape == (10, 20)


@pytest.mark.parametrize('seed', range(3))
def test_the_compiled_visibility_check_agrees_with_the_tree_based_one(seed, monkeypatch):
    rng = np.random.default_rng(seed)
    occupied = np.zeros((40, 40), dtype=bool)
    occupied[rng.integers(0, 40, 30), rng.integers(0, 40, 30)] = True
    walls = MapField(occupied, 0.25, (-5.0, -5.0))
    world = StaticWorld(rng.uniform(-5, 5, (25, 2)), rng.uniform(0.1, 0.5, 25), walls.boxes,
                        walls)
    a, b = rng.uniform(-5, 5, (2, 200, 2))
    near = a[:20] + rng.uniform(-0.8, 0.8, (20, 2))     # a small box: far discs left out
    compiled = [world.visible(a, b, 0.3, 0.05), world.visible(a[:20], near, 0.3, 0.05)]
    monkeypatch.setattr(StaticWorld, '_trace', lambda *args: None)
    tree = [world.visible(a, b, 0.3, 0.05), world.visible(a[:20], near, 0.3, 0.05)]
    assert 0 < compiled[0].sum() < len(compiled[0])         # both answers occur
    for got, expect in zip(compiled, tree):
        np.testing.assert_array_equal(got, expect)
