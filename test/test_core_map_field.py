"""Clearance to static map cells from the distance transform, and its gradient."""
import numpy as np
import pytest
from scipy.ndimage import distance_transform_edt

from spsoipf_ros.core.guidance.map_field import FINE, MapField, squared_distances
from spsoipf_ros.core.guidance.static_world import StaticWorld


def field(seed=0, res=0.15):
    occ = np.random.default_rng(seed).uniform(size=(20, 30)) < 0.1
    return MapField(occ, res, (1.0, -2.0)), occ


def test_clearance_matches_the_exact_distance_to_the_cell_squares():
    f, _ = field()
    exact = StaticWorld(np.zeros((0, 2)), np.zeros(0), f.boxes)
    pts = np.random.default_rng(1).uniform([0.0, -3.0], [6.5, 2.0], (2000, 2))
    truth = exact.clearance(pts)
    err = f.clearance(pts) - truth
    free = truth > 0.0
    assert np.abs(err[free]).max() <= 0.5 * FINE < 0.5 * 0.15    # within half a sub-cell
    assert np.median(np.abs(err[free])) < 0.2 * FINE
    assert np.all(f.clearance(pts[truth > 0.5]) > 0.3)


def test_gradient_is_the_slope_of_the_clearance():
    f, _ = field(2)
    pts = np.random.default_rng(3).uniform([1.5, -1.5], [5.0, 0.5], (300, 2))
    h = 1e-5
    fd = np.stack([(f.clearance(pts + [h, 0]) - f.clearance(pts - [h, 0])) / (2 * h),
                   (f.clearance(pts + [0, h]) - f.clearance(pts - [0, h])) / (2 * h)], -1)
    np.testing.assert_allclose(f.gradient(pts), fd, atol=1e-4)


def test_empty_map_is_infinitely_far_and_bad_maps_are_refused():
    f = MapField(np.zeros((3, 3), dtype=bool), 0.1, (0, 0))
    assert np.isinf(f.clearance(np.zeros((4, 2)))).all()
    with pytest.raises(ValueError, match='resolution'):
        MapField(np.ones((2, 2), dtype=bool), 0.0, (0, 0))
    with pytest.raises(ValueError, match='origin'):
        MapField(np.ones((2, 2), dtype=bool), 0.1, (np.nan, 0))


@pytest.mark.parametrize('seed', range(3))
def test_the_compiled_distance_transform_is_exact(seed):
    rng = np.random.default_rng(seed)
    for _ in range(40):
        occ = rng.uniform(size=rng.integers(1, 60, 2)) < rng.uniform(0.002, 0.5)
        if occ.any():                                   # scipy's, exact too, to the bit
            assert np.array_equal(np.sqrt(squared_distances(occ)),
                                  distance_transform_edt(~occ))
    assert np.all(squared_distances(np.zeros((3, 4), bool)) == np.inf)
    occ = rng.uniform(size=(9, 13)) < 0.2                 # without numba: the same
    plain = getattr(squared_distances, 'py_func', squared_distances)
    assert np.array_equal(plain(occ), squared_distances(occ))
