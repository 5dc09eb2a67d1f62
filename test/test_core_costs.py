"""The batched cost terms against the per-point reference functions of core.potentials."""
from dataclasses import replace

import numpy as np
import pytest

from spsoipf_ros.core.base.types import Tracks
from spsoipf_ros.core.method.config import PlannerConfig
from spsoipf_ros.core.method.costs import Problem, evaluate
from spsoipf_ros.core.method.potentials import clearance, repulsive_potential


def problem(seed, n_tracks=40, **cfg):
    rng = np.random.default_rng(seed)
    cfg = PlannerConfig(**cfg)
    tracks = Tracks(rng.uniform(-8, 8, (n_tracks, 2)), rng.uniform(0.1, 0.8, n_tracks),
                    rng.uniform(-0.6, 0.6, (n_tracks, 2)),
                    observed=rng.uniform(size=n_tracks) < 0.7)
    return Problem(cfg=cfg, pose=np.array([0.0, 0.0, rng.uniform(-3, 3)]),
                   command=np.array([0.4, 0.1]), goal=np.array([5.0, 1.0]),
                   target=np.array([5.0, 1.0]), tracks=tracks,
                   times=cfg.rollout_dt * np.arange(1, 21), preferred_speed=0.8), rng


@pytest.mark.parametrize('seed', range(5))
def test_repulsion_and_clearance_equal_the_unpruned_reference(seed):
    """The narrow phase skips obstacles; what it skips must cost exactly nothing."""
    p, rng = problem(seed)
    targets = rng.uniform([0.0, -0.52], [0.8, 0.52], (30, 2))
    _, parts, b = evaluate(p, targets)
    assert 0 < len(b.near) < len(p.tracks)          # the test exercises the pruning
    cfg = p.cfg
    obs = p.obstacle_positions                                          # (K, M, 2)
    base, slope = p.influence
    d0 = base + slope * np.abs(b.commands[..., :1])                     # (N, K, M)
    u = repulsive_potential(b.poses[..., :2], obs[None], p.tracks.radii, cfg.robot_radius,
                            p.goal, cfg.repulsion_gain, d0, cfg.repulsion_goal_power,
                            cfg.repulsion_goal_cap, cfg.min_clearance).sum(axis=-1)
    active = np.arange(b.poses.shape[1]) <= b.end_index[:, None]        # up to the end
    expect = (u * active).sum(axis=1) / active.sum(axis=1)
    np.testing.assert_allclose(parts['repulsion'], cfg.repulsion_weight * expect,
                               rtol=1e-12, atol=1e-15)
    full = clearance(b.poses[..., :2], obs[None], p.tracks.radii, cfg.robot_radius).min(-1)
    within = full <= cfg.safety_margin
    np.testing.assert_allclose(b.min_clearance[within & active], full[within & active])
    assert np.all(np.isinf(b.min_clearance[~active]))


def test_proximity_is_one_at_contact_and_zero_beyond_its_distance():
    p, _ = problem(0, cost_terms=['proximity'], proximity_distance=0.5)
    _, parts, b = evaluate(p, np.array([[0.0, 0.0], [0.8, 0.0], [0.8, 0.5]]))
    c = np.clip(b.min_clearance.min(axis=1), 0.0, 0.5)
    np.testing.assert_allclose(parts['proximity'], (1 - c / 0.5) ** 2)
    far = replace(p, tracks=p.tracks.subset(np.array([], dtype=int)))
    assert np.all(evaluate(far, np.array([[0.5, 0.0]]))[1]['proximity'] == 0.0)


def test_uncertain_tracks_are_grown_by_their_predicted_deviation_step_by_step():
    p, rng = problem(7)
    targets = rng.uniform([0.0, -0.52], [0.8, 0.52], (30, 2))
    pos_std, vel_std = rng.uniform(0, 0.1, len(p.tracks)), rng.uniform(0, 0.2, len(p.tracks))
    unsure = replace(p, tracks=replace(p.tracks, position_std=pos_std, velocity_std=vel_std))
    b, u = evaluate(p, targets)[2], evaluate(unsure, targets)[2]
    assert set(b.near) <= set(u.near)                  # grown, they come nearer
    common = np.flatnonzero(np.isin(u.near, b.near))
    grown = p.cfg.track_uncertainty_gain * np.hypot(pos_std[b.near][:, None],
                                                    p.times * vel_std[b.near][:, None])
    np.testing.assert_allclose(u.clearances[common], b.clearances - grown[:, None, :],
                               atol=1e-12)
    off = replace(unsure, cfg=p.cfg.with_values(track_uncertainty_gain=0.0))
    np.testing.assert_allclose(evaluate(off, targets)[0], evaluate(p, targets)[0])
    with pytest.raises(ValueError, match='tracks.velocity_std'):
        replace(p.tracks, velocity_std=-vel_std)


def test_the_still_obstacle_d0_cap_waits_for_static_time():
    cfg = PlannerConfig()
    tracks = Tracks(np.array([[2.0, 0.0], [3.0, 1.0], [4.0, -1.0]]), np.full(3, 0.3),
                    np.array([[0.01, 0.0], [0.0, 0.0], [0.5, 0.0]]),
                    still_for=np.array([0.1, cfg.static_time, 0.0]))
    p = Problem(cfg=cfg, pose=np.zeros(3), command=np.zeros(2), goal=np.array([5.0, 0.0]),
                target=np.array([5.0, 0.0]), tracks=tracks, times=np.array([0.1]),
                preferred_speed=0.5, static_reach=0.2)
    # a walker pausing for one tick keeps its predictive d0; one standing for static_time,
    # as the static world counts it, is capped; a moving one never
    assert p.influence_cap.tolist() == [np.inf, 0.2, np.inf]


@pytest.mark.parametrize('max_obstacle_speed', [0.0, 1.2])
def test_d0_is_eq_8_worked_by_hand(max_obstacle_speed):
    # method.md section 3, with T = 1 s, d01 = 0.5 m, v_max = 0.8 m/s: an observed walker
    # at 0.5 m/s and a robot at 0.4 m/s: 1 * (0.4 + 0.5) + 0.5 = 1.4 m; a track of unknown
    # velocity: 1 * (0.4 + 1.2) + 0.5 = 2.1 m with a known bound, else 1 * 2 * 0.8 + 0.5
    # = 2.1 m whatever the robot's speed
    cfg = PlannerConfig(max_obstacle_speed=max_obstacle_speed)
    tracks = Tracks([[3.0, 0.0], [0.0, 3.0]], [0.3, 0.3], [[0.3, 0.4], [0.0, 0.0]],
                    observed=[True, False])
    p = Problem(cfg=cfg, pose=np.zeros(3), command=np.zeros(2), goal=np.array([5.0, 0.0]),
                target=np.array([5.0, 0.0]), tracks=tracks, times=np.array([0.1]),
                preferred_speed=0.8)
    base, slope = p.influence
    for robot_speed, unknown in ((0.4, 2.1), (0.0, 1.7 if max_obstacle_speed else 2.1)):
        d0 = base + slope * robot_speed
        assert d0[0] == pytest.approx(1.0 * (robot_speed + 0.5) + 0.5)
        assert d0[1] == pytest.approx(unknown)


def test_a_faster_walker_repels_from_farther():
    # end to end: the same walker 1.8 m ahead (1.35 m of clearance), one 0.1 s step: its
    # d0 (eq. 8) grows with its speed, 1.0 m standing (no repulsion), 1.5 m at 0.5 m/s,
    # 2.0 m at 1 m/s, and the repulsion of driving at it with it
    costs = []
    for speed in (0.0, 0.5, 1.0):
        tracks = Tracks([[1.8, 0.0]], [0.25], [[0.0, speed]])
        p = Problem(cfg=PlannerConfig(cost_terms=['repulsion']), pose=np.zeros(3),
                    command=np.array([0.5, 0.0]), goal=np.array([6.0, 0.0]),
                    target=np.array([6.0, 0.0]), tracks=tracks, times=np.array([0.1]),
                    preferred_speed=0.8)
        costs.append(evaluate(p, np.array([[0.5, 0.0]]))[1]['repulsion'][0])
    assert 0 == costs[0] < costs[1] < costs[2]


def test_a_candidate_and_a_manoeuvre_driving_the_same_commands_score_the_same():
    # a constant candidate rolled out is also a command sequence; given as a manoeuvre it
    # must cost the same on every term (speed and smoothness once used the candidate's
    # target but the manoeuvre's first ramped step)
    p, _ = problem(3)
    targets = np.array([[0.8, 0.5], [0.0, -0.5], [0.2, 0.0]])
    _, _, b = evaluate(p, targets)
    total, parts, _ = evaluate(p, targets, b.commands.copy())
    n = len(targets)
    for name, cost in parts.items():
        np.testing.assert_allclose(cost[:n], cost[n:], rtol=1e-12, atol=1e-12, err_msg=name)
    np.testing.assert_allclose(total[:n], total[n:], rtol=1e-12)
