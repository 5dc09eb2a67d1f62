"""Shortest paths through the static world: the benchmark's optimal length."""
import math

import numpy as np
import pytest

from spsoipf_ros.core.guidance.static_world import StaticWorld, route, shortest_path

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


def test_a_goal_beyond_the_window_is_aimed_at_through_its_edge_with_a_bounded_grid():
    rng = np.random.default_rng(3)
    centers = rng.uniform(-60, 60, (300, 2))
    centers[0] = (3.0, 0.0)                               # blocks the straight line
    world = StaticWorld(centers, rng.uniform(0.1, 0.4, 300), NO_BOXES)
    goal = np.array([1000.0, 0.0])
    path, length, field = route(world, [0, 0], goal, 0.3, resolution=0.1, window=10.0)
    assert field.distance.size <= 200 * 200 + 400          # the window, not 1 km of cells
    assert path[-1] == pytest.approx(goal)
    exit_point = path[-2]
    assert exit_point[0] == pytest.approx(10.0, abs=0.15)  # left the window towards the goal
    assert (world.clearance(path[:-1]) >= 0.3 - 1e-9).all()
    assert length == pytest.approx(np.hypot(*np.diff(path, axis=0).T).sum())
    assert length < 1000.0 * 1.01
    # within the window the field is the path length on to the goal, the far part straight
    assert float(field(np.zeros(2))) == pytest.approx(length, rel=0.03)


def test_a_window_holding_start_and_goal_changes_nothing():
    world = StaticWorld(np.array([[2.0, 0.1]]), np.array([0.5]), NO_BOXES)
    wide = route(world, [0, 0], [4, 0], 0.25, resolution=0.1)
    near = route(world, [0, 0], [4, 0], 0.25, resolution=0.1, window=10.0)
    assert near[1] == pytest.approx(wide[1]) and near[0] == pytest.approx(wide[0])


def test_clearance_from_the_nearest_discs_is_exact():
    rng = np.random.default_rng(5)
    centers = np.vstack([rng.uniform(-3, 3, (60, 2)), rng.normal(0, 0.2, (40, 2))])
    radii = np.concatenate([rng.uniform(0.05, 0.1, 60), rng.uniform(0.5, 2.0, 40)])
    world = StaticWorld(centers, radii, NO_BOXES)
    pts = rng.uniform(-5, 5, (3000, 2))
    brute = (np.hypot(pts[:, None, 0] - centers[:, 0], pts[:, None, 1] - centers[:, 1])
             - radii).min(axis=1)
    assert world.clearance(pts) == pytest.approx(brute, abs=1e-12)


def test_the_path_keeps_the_preferred_clearance_unless_the_detour_is_long():
    # a gap at y = 0 with 0.3 m of clearance at its middle in a wall of discs
    def world(half):
        ys = np.concatenate([-np.arange(0.35, half, 0.1), np.arange(0.35, half, 0.1)])
        return StaticWorld(np.column_stack([np.zeros(len(ys)), ys]), np.full(len(ys), 0.05),
                           NO_BOXES)
    short = route(world(0.6), [-3, 0], [3, 0], 0.25, resolution=0.05, prefer=0.4)[0]
    assert np.abs(short[:, 1]).max() > 1.0                 # round an end: keeps 0.4 m
    assert (world(0.6).clearance(short) >= 0.4 - 1e-9).all()
    long = route(world(6.0), [-3, 0], [3, 0], 0.25, resolution=0.05, prefer=0.4)[0]
    assert np.abs(long[:, 1]).max() < 0.1                  # through the gap, 0.25 m kept
    assert (world(6.0).clearance(long) >= 0.25 - 1e-9).all()
