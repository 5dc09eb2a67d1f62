"""The swarm (method.md sections 5-6, eq. 11-14): inertia, the velocity and personal-best
updates, several iterations in a tick, the warm start, and the broad phase that chooses
which tracks the swarm is scored against."""
import numpy as np
import pytest

from spsoipf_ros.core.base.types import RobotState, Tracks
from spsoipf_ros.core.method.config import PlannerConfig
from spsoipf_ros.core.method.costs import Problem, evaluate
from spsoipf_ros.core.method.planner import plan, select_tracks
from spsoipf_ros.core.method.swarm import Swarm, adaptive_inertia, init_swarm, move, remember

CFG = PlannerConfig(braking_check=False)


def field(n=6, seed=0, spread=6.0):
    rng = np.random.default_rng(seed)
    return Tracks(rng.uniform(1, spread, (n, 2)), rng.uniform(0.2, 0.6, n),
                  rng.uniform(-0.5, 0.5, (n, 2)))


def test_apso_inertia_runs_from_0_4_to_0_9_and_rises_with_the_factor():
    f = np.linspace(0.0, 1.0, 101)
    w = adaptive_inertia(f)
    assert w[0] == pytest.approx(0.4) and w[-1] == pytest.approx(0.9, abs=1e-3)
    assert np.all(np.diff(w) > 0)


def test_velocity_update_pulls_each_particle_towards_its_best_and_the_global_best():
    rng = np.random.default_rng(3)
    s = init_swarm(rng, 50, 0.2)
    s.best_positions = rng.uniform(0, 1, (50, 2))
    start, best = s.positions.copy(), s.best_positions.copy()
    g = np.array([0.5, 0.5])
    # no inertia, no personal pull: the velocity is r2 * c2 * (g - x), r2 in [0, 1] one
    # per particle for both components, within the speed limit
    move(s, g, 0.0, 0.0, 2.0, 10.0, rng)
    ratio = s.velocities / (2.0 * (g - start))
    assert np.allclose(ratio[:, 0], ratio[:, 1]) and np.all((0 <= ratio) & (ratio <= 1))
    np.testing.assert_allclose(s.positions, np.clip(start + s.velocities, 0, 1))
    # the personal pull alone, the same
    s2 = Swarm(start.copy(), np.zeros((50, 2)), best.copy(), np.zeros(50))
    move(s2, g, 0.0, 2.0, 0.0, 10.0, rng)
    ratio = s2.velocities / (2.0 * (best - start))
    assert np.allclose(ratio[:, 0], ratio[:, 1]) and np.all((0 <= ratio) & (ratio <= 1))
    # inertia alone keeps the velocity, scaled; the speed limit clips it per component
    s3 = Swarm(start.copy(), np.full((50, 2), 0.3), best.copy(), np.zeros(50))
    move(s3, g, 0.5, 0.0, 0.0, 0.1, rng)
    np.testing.assert_allclose(s3.velocities, 0.1)
    move(s3, g, 0.5, 0.0, 0.0, 1.0, rng)
    np.testing.assert_allclose(s3.velocities, 0.05)


def test_personal_bests_move_only_where_the_new_position_scores_lower():
    s = Swarm(np.array([[0.1, 0.1], [0.2, 0.2], [0.3, 0.3]]), np.zeros((3, 2)),
              np.array([[0.9, 0.9], [0.8, 0.8], [0.7, 0.7]]), np.array([1.0, 1.0, 1.0]))
    remember(s, np.array([0.5, 1.0, 2.0]))
    np.testing.assert_allclose(s.best_positions, [[0.1, 0.1], [0.8, 0.8], [0.7, 0.7]])
    np.testing.assert_allclose(s.best_costs, [0.5, 1.0, 1.0])


@pytest.mark.parametrize('seed', range(4))
def test_more_iterations_in_a_tick_never_score_worse(seed):
    # every iteration re-scores the personal bests beside the new positions, so the best
    # of the last evaluation is at least as good as the best of the first
    state, goal = RobotState(0.0, 0.0, 0.3, 0.4, 0.1), [7.0, 3.0]
    costs = []
    for iterations in (1, 2, 4):
        cfg = CFG.with_values(iterations=iterations, particles=12, cost_terms=[
            'attraction', 'repulsion', 'barrier', 'smoothness'], manoeuvres=False)
        step = plan(state, goal, field(seed=seed), cfg, np.random.default_rng(seed))
        costs.append(step.cost)
        assert ('inertia' in step.info) == (iterations > 1)
    assert costs[0] >= costs[1] >= costs[2]


def test_a_warm_start_rescores_the_personal_bests_against_this_ticks_objective():
    state, goal = RobotState(0.0, 0.0, 0.0), [6.0, 0.0]
    first = plan(state, goal, Tracks(), CFG, np.random.default_rng(0))
    stale = first.swarm.copy()
    stale.best_costs[:] = -np.inf             # scores of another tick: unbeatable if kept
    step = plan(state, goal, field(), CFG, np.random.default_rng(1), stale)
    swarm = step.swarm
    assert np.all(np.isfinite(swarm.best_costs))
    # each personal best now holds its score in this tick's objective (or a better
    # position's): re-scored, not carried over
    p = Problem(cfg=CFG, pose=np.zeros(3), command=np.zeros(2), goal=np.array(goal),
                target=np.array(goal), tracks=select_tracks(field(), np.zeros(2), CFG)[0],
                times=0.1 * np.arange(1, 21), preferred_speed=step.info['preferred_speed'])
    low, high = CFG.limits.low, CFG.limits.high
    again = evaluate(p, low + swarm.best_positions * (high - low))[0]
    np.testing.assert_allclose(swarm.best_costs, again, rtol=1e-9)
    assert not np.array_equal(swarm.positions, stale.positions)      # it moved


def test_the_planner_draws_only_from_the_generator_it_is_given():
    state, goal = RobotState(0.0, 0.0, 0.3, 0.4, 0.1), [7.0, 3.0]
    runs = []
    for global_seed in (1, 2):
        np.random.seed(global_seed)
        before = np.random.get_state()[1].copy()
        runs.append(plan(state, goal, field(), CFG, np.random.default_rng(7)).command)
        assert np.array_equal(np.random.get_state()[1], before)    # the global one untouched
    np.testing.assert_array_equal(runs[0], runs[1])


def test_the_broad_phase_drops_only_tracks_that_cannot_matter():
    rng = np.random.default_rng(5)
    tracks = Tracks(rng.uniform(-40, 40, (200, 2)), rng.uniform(0.2, 0.8, 200),
                    rng.uniform(-1, 1, (200, 2)), observed=rng.uniform(size=200) < 0.8)
    kept, relevant = select_tracks(tracks, np.zeros(2), CFG)
    assert 0 < len(kept) == relevant < len(tracks)
    targets = rng.uniform([0.0, -0.52], [0.8, 0.52], (40, 2))

    def total(t):
        return evaluate(Problem(cfg=CFG, pose=np.zeros(3), command=np.array([0.4, 0.0]),
                                goal=np.array([9.0, 2.0]), target=np.array([9.0, 2.0]),
                                tracks=t, times=0.1 * np.arange(1, 21),
                                preferred_speed=0.8), targets)[0]
    np.testing.assert_allclose(total(kept), total(tracks), rtol=1e-12)
    capped, count = select_tracks(tracks, np.zeros(2), CFG.with_values(max_obstacles=3))
    assert len(capped) == 3 and count == relevant
    def gap(t):                                # edge to edge, their discs grown
        return np.hypot(*t.centers.T) - t.inflated_radii(CFG.horizon,
                                                         CFG.track_uncertainty_gain)
    assert np.sort(gap(capped)) == pytest.approx(np.sort(gap(kept))[:3])   # the nearest
