"""Shortest paths through the static world: the benchmark's optimal length."""
import math

import numpy as np
import pytest

from spsoipf_ros.core.static_world import StaticWorld, route, shortest_path

NO_BOXES = np.zeros((0, 4))


def test_path_around_one_disc_has_the_tangent_arc_length():
    world = StaticWorld(np.array([[0.0, 0.0]]), np.array([1.0]), NO_BOXES)
    pts, length = shortest_path(world, [-3.0, 0.0], [3.0, 0.0], 0.2)
    d, r = 3.0, 1.2
    exact = 2 * math.sqrt(d * d - r * r) + r * (math.pi - 2 * math.acos(r / d))
    assert length == pytest.approx(exact, rel=5e-3)
    assert world.clearance(pts).min() >= 0.2 - 1e-9


def test_free_line_is_straight_and_blocked_world_has_no_path():
    world = StaticWorld(np.array([[0.0, 5.0]]), np.array([1.0]), NO_BOXES)
    assert shortest_path(world, [0, 0], [4, 0], 0.2)[1] == pytest.approx(4.0)
    ring = np.array([[2 * math.cos(a), 2 * math.sin(a)] for a in np.linspace(0, 2 * math.pi, 40)])
    boxed = StaticWorld(ring, np.full(40, 0.3), NO_BOXES)
    assert shortest_path(boxed, [0, 0], [5, 0], 0.2) == (None, math.inf)


def test_map_cells_are_obstacles_and_gaps_narrower_than_the_robot_are_closed():
    res = 0.15
    wall = np.array([[0.0, y, res, y + res] for y in np.arange(-3, 3, res)
                     if not 0.0 <= y < 0.6])          # a 0.6 m door in a wall at x = 0
    world = StaticWorld(np.zeros((0, 2)), np.zeros(0), wall)
    pts, length = shortest_path(world, [-2, 0.3], [2, 0.3], 0.2)
    assert length == pytest.approx(4.0, abs=0.05)                 # straight through the door
    assert world.clearance(pts).min() >= 0.2 - 1e-9
    _, around = shortest_path(world, [-2, 0.3], [2, 0.3], 0.35)  # 0.7 m robot: no door
    assert around > 6.0


def test_cost_to_go_is_the_path_length_round_a_wall_and_has_no_false_minimum():
    res = 0.15
    wall = np.array([[0.0, y, res, y + res] for y in np.arange(-2, 2, res)])
    world = StaticWorld(np.zeros((0, 2)), np.zeros(0), wall)
    path, length, field = route(world, [-1.5, 0.0], [1.5, 0.0], 0.25, resolution=0.1)
    assert float(field(np.array([-1.5, 0.0]))) == pytest.approx(length, rel=0.03)
    assert float(field(np.array([1.5, 0.0]))) == pytest.approx(0.0, abs=0.1)
    # along the path the cost-to-go only falls: no local minimum to be trapped in
    along = field(path)
    assert np.all(np.diff(along) < 0.05) and along[0] > 3.0 + 2.0     # round the wall's end
    inside = field(np.array([[0.07, 0.0]]))                          # in the wall: finite,
    assert np.isfinite(inside).all() and inside[0] > along.max()    # worse than anywhere


def test_search_grows_to_the_whole_world_for_a_dead_end_and_leaves_a_tight_spot():
    res = 0.15                          # a corridor closed at x = 4 towards the goal at x = 6
    cells = [[x, y, x + res, y + res] for x in np.arange(-1.2, 4.2, res) for y in (-0.9, 0.75)]
    cells += [[4.05, y, 4.2, y + res] for y in np.arange(-0.9, 0.9, res)]
    world = StaticWorld(np.zeros((0, 2)), np.zeros(0), np.array(cells))
    path, length, _ = route(world, [2.5, 0.0], [6.0, 0.0], 0.3, resolution=0.1)
    assert path is not None and path[:, 0].min() < -1.2 and length > 10.0
    near_wall = [3.9, 0.0]              # 0.15 m from the closed end: inside the 0.3 m margin
    assert route(world, near_wall, [6.0, 0.0], 0.3, resolution=0.1)[0] is not None
