"""Passive safety: the braking check after the optimiser, and the evasion term."""
from dataclasses import replace

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from spsoipf_ros.core.base.kinematics import braking_sequences
from spsoipf_ros.core.base.types import RobotState, Tracks
from spsoipf_ros.core.method.braking import holds_at_rest, passes, safe_command, safety_problem
from spsoipf_ros.core.method.config import PlannerConfig
from spsoipf_ros.core.method.costs import Problem, evaluate, struck_at_rest
from spsoipf_ros.core.method.planner import plan

BLIND = ['attraction', 'speed', 'heading']
"""An objective that ignores obstacles: what the check alone does shows."""


def problem(cfg, pose, command, tracks):
    times = cfg.rollout_dt * np.arange(1, int(round(cfg.horizon / cfg.rollout_dt)) + 1)
    return Problem(cfg=cfg, pose=np.asarray(pose, float), command=np.asarray(command, float),
                   goal=np.array([5.0, 0.0]), target=np.array([5.0, 0.0]), tracks=tracks,
                   times=times, preferred_speed=cfg.max_linear_velocity)


def test_braking_sequence_holds_one_step_then_ramps_to_rest():
    lim = PlannerConfig().limits                       # 1 m/s^2, 1.5 rad/s^2
    seq = braking_sequences(np.array([[0.8, -0.4], [-0.2, 0.0]]), lim, 0.1 * np.arange(1, 13))
    assert np.allclose(seq[:, 0], [[0.8, -0.4], [-0.2, 0.0]])
    assert np.allclose(seq[0, 1:4, 0], [0.7, 0.6, 0.5])
    assert np.allclose(seq[0, 1:4, 1], [-0.25, -0.1, 0.0])
    assert np.allclose(seq[1, 1:, 0], [-0.1] + [0.0] * 10)
    assert np.all(seq[0, 8:] == 0.0)


def test_walker_crossing_just_ahead_fails_the_check_at_speed_not_at_rest():
    # robot at 0.8 m/s towards +x; a walker crossing 0.7 m ahead: braking from full speed
    # stops the robot 0.36 m on, in the walker's way while still moving; from rest, fine
    cfg = PlannerConfig()
    walker = Tracks([[0.75, 1.0]], [0.25], [[0.0, -1.0]])
    ok, _ = passes(problem(cfg, [0, 0, 0], [0.8, 0.0], walker),
                   np.array([[0.8, 0.0], [0.0, 0.0]]))
    assert ok.tolist() == [False, True]


def test_check_rejects_the_command_the_unchecked_optimiser_takes():
    state = RobotState(0.0, 0.0, 0.0, 0.8, 0.0)
    walker = Tracks([[0.75, 1.0]], [0.25], [[0.0, -1.0]])
    blind = PlannerConfig(cost_terms=BLIND, braking_check=False)
    unchecked = plan(state, [5.0, 0.0], walker, blind, np.random.default_rng(0))
    checked = plan(state, [5.0, 0.0], walker, blind.with_values(braking_check=True),
                   np.random.default_rng(0))
    p = problem(blind, [0, 0, 0], [0.8, 0.0], walker)
    assert not passes(p, unchecked.command[None])[0][0]
    assert checked.info['braking'] in ('replaced', 'brake')
    assert checked.command[0] < unchecked.command[0]
    assert passes(p, checked.command[None])[0][0]


def test_a_clear_rollout_is_followed_where_braking_would_stop_in_a_walkers_way():
    # a walker crossing just behind the robot's start at 1 m/s: driving on at 0.8 m/s
    # keeps 9 cm; braking would leave the robot, still moving, in its way: the chosen
    # command is kept for its rollout, though braking from it fails. A walker 5 cm
    # further ahead leaves the rollout 5 cm: no longer clear, and braking still leaves the
    # robot moving in its way: the candidate whose rollout keeps the most clearance goes.
    state = RobotState(0.0, 0.0, 0.0, 0.8, 0.0)
    blind = PlannerConfig(cost_terms=BLIND)
    for x, braking in ((-0.05, 'clear'), (0.0, 'evaded')):
        walker = Tracks([[x, -0.8]], [0.25], [[0.0, 1.0]])
        checked = plan(state, [5.0, 0.0], walker, blind, np.random.default_rng(0))
        unchecked = plan(state, [5.0, 0.0], walker, blind.with_values(braking_check=False),
                         np.random.default_rng(0))
        assert checked.info['braking'] == braking
        assert not passes(problem(blind, [0, 0, 0], [0.8, 0.0], walker),
                          unchecked.command[None])[0][0]
        assert (checked.command.tolist() == unchecked.command.tolist()) == (x < 0)


def test_robot_within_the_margin_may_still_back_away():
    # already inside an uncertain track's grown disc: moving away passes, closing in fails
    cfg = PlannerConfig(min_linear_velocity=-0.3)
    rock = Tracks([[0.6, 0.0]], [0.3], [[0.0, 0.0]], position_std=[0.1])
    ok, _ = passes(problem(cfg, [0, 0, 0], [0.0, 0.0], rock),
                   np.array([[-0.1, 0.0], [0.1, 0.0]]))
    assert ok.tolist() == [True, False]


def test_evasion_prefers_driving_out_of_the_way_of_a_walker_heading_at_a_standing_robot():
    # a walker walking straight at the robot: standing costs, more the nearer the walker;
    # an arc that ends off its line costs nothing; the term ends where its window does
    cfg = PlannerConfig()
    costs = []
    for distance in (3.0, 2.5, 2.0, 8.0):
        walker = Tracks([[distance, 0.0]], [0.25], [[-0.8, 0.0]])
        p = problem(cfg, [0, 0, 0], [0.0, 0.0], walker)
        total, parts, _ = evaluate(p, np.array([[0.0, 0.0], [0.8, 0.52]]))
        costs.append(parts['evasion'] / cfg.evasion_weight)
    (stand3, arc3), (stand25, _), (stand2, _), (stand8, _) = costs
    assert 0 < stand3 < stand25 < stand2 <= 1
    assert arc3 == 0.0
    assert stand8 == 0.0                   # beyond horizon + evasion_horizon


def test_a_rollout_that_ends_at_rest_looks_further_for_a_walker_than_one_at_top_speed():
    # a head-on walker that reaches the robot standing where it is 4.25 s after the
    # rollout ends, beyond the 3 s of evasion_horizon: a stop costs only with the restart
    # time (the 2 s a stopped robot needs to turn and get going); a rollout that ends at
    # top speed is scored as before, whatever the restart time
    walker = Tracks([[5.5, 0.0]], [0.25], [[-0.8, 0.0]])
    stop, drive = np.array([[0.0, 0.0]]), np.array([[0.8, 0.0]])
    scores = {}
    for restart in (0.0, 2.0):
        cfg = PlannerConfig(evasion_restart_time=restart)
        p = problem(cfg, [0, 0, 0], [0.0, 0.0], walker)
        scores[restart] = [evaluate(p, c)[1]['evasion'][0] / cfg.evasion_weight
                           for c in (stop, drive)]
    assert scores[0.0][0] == 0.0
    assert np.isclose(scores[2.0][0], (1.0 - 4.25 / 5.0) ** 2)
    assert 0.0 < scores[0.0][1] == scores[2.0][1]


def test_a_robot_of_the_fleet_heading_at_a_standing_one_is_not_waited_out_as_a_walker_is():
    # the same disc coming at a standing robot: a walker may walk into it, so standing
    # costs; a robot of the fleet runs this check with the robot standing where it is, so
    # it stops short, and standing costs nothing for it
    cfg = PlannerConfig()
    costs = {}
    for peer in (False, True):
        other = Tracks([[2.5, 0.0]], [0.2], [[-0.8, 0.0]], peer=[peer])
        _, parts, _ = evaluate(problem(cfg, [0, 0, 0], [0.0, 0.0], other),
                               np.array([[0.0, 0.0]]))
        costs[peer] = parts['evasion'][0]
    assert costs[False] > 0.0 and costs[True] == 0.0


def test_a_robot_that_braking_leaves_in_a_walkers_way_drives_clear_instead():
    # a walker coming down at 0.8 m/s onto the path just ahead of a robot at full speed:
    # no command passes the check and braking stops the robot in the walker's way; the
    # candidate whose rollout keeps the most clearance is taken if that rollout touches
    # no grown disc (0.9 m to the side), braking if every rollout would (0.8 m)
    cfg = PlannerConfig()
    state = RobotState(0.0, 0.0, 0.0, 0.8, 0.0)
    stop = np.array([[0.7, 0.0]])                          # braking's first command
    for side, braking in ((0.9, 'evaded'), (0.8, 'brake')):
        walker = Tracks([[0.3, side]], [0.25], [[0.0, -0.8]])
        step = plan(state, [6.0, 0.0], walker, cfg, np.random.default_rng(0))
        ok, brakes = passes(problem(cfg, [0, 0, 0], [0.8, 0.0], walker), stop)
        assert not ok[0]
        assert step.info['braking'] == braking
        centres = walker.predicted(step.times)[:, 0]       # (K, 2)
        clearance = np.hypot(*(step.path[:, :2] - centres).T) - 0.25 - cfg.robot_radius
        if braking == 'evaded':
            assert step.command[0] > stop[0, 0]
            assert clearance.min() > max(0.0, brakes.min_clearance[0].min())
        else:
            assert np.allclose(step.command, stop[0])


def test_a_command_is_not_replaced_by_one_that_brakes_into_a_walkers_way():
    # a robot at 0.6 m/s; a walker 1 m to its left, 0.3 m ahead, coming down at 0.5 m/s,
    # its velocity known to 0.29 m/s: the chosen command fails the check, and every slower
    # one that passes stops the robot in the walker's way, to be walked into at rest
    # (the robot in fig7_complex through a laser, seed 2); the robot drives on clear
    cfg = PlannerConfig()
    walker = Tracks([[0.3, 1.0]], [0.3], [[0.0, -0.5]], position_std=[0.04],
                    velocity_std=[0.29])
    step = plan(RobotState(0.0, 0.0, 0.0, 0.6, 0.0), [6.0, 0.0], walker, cfg,
                np.random.default_rng(0))
    assert step.info['braking'] in ('committed', 'evaded')
    assert step.command[0] > 0.6
    p = problem(cfg, [0, 0, 0], [0.6, 0.0], walker)
    slower = np.array([[v, w] for v in (0.5, 0.55, 0.6) for w in (-0.15, 0.0, 0.15)])
    ok, brakes = passes(p, slower)
    struck = struck_at_rest(p, brakes.poses[:, -1, :2], np.full(len(slower), p.times[-1]))
    assert ok.any() and np.all(~ok | (struck > 0))


def guessed(centers, guesses):
    """Tracks standing at ``centers`` (M, 2) to the objective (Tracks.assumed) that the
    braking check takes moving at ``guesses`` (M, 2) [m/s] (Tracks.path), as the laser's
    tracks whose motion is not yet evident."""
    c, u = np.asarray(centers, float), np.asarray(guesses, float)
    m = len(c)
    return Tracks(c, np.full(m, 0.25), np.zeros((m, 2)), observed=np.zeros(m, bool),
                  path=np.stack([c, c + 0.1 * u], axis=1), assumed=np.stack([c, c], axis=1))


def test_the_check_takes_a_guess_only_within_braking_reach():
    # a walker guessed coming down at 1 m/s: 1 m off it matters to braking, 4 m off not
    cfg = PlannerConfig()
    for y, near in ((1.0, True), (4.0, False)):
        p = problem(cfg, [0, 0, 0], [0.8, 0.0], guessed([[0.5, y]], [[0.0, -1.0]]))
        assert (safety_problem(p) is not p) == near


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2 ** 16), n=st.integers(1, 6))
def test_a_guess_beyond_braking_reach_changes_nothing_the_check_decides(seed, n):
    # guesses left out as beyond reach: braking from any command passes or fails alike
    # with them and without them
    rng = np.random.default_rng(seed)
    cfg = PlannerConfig(max_linear_acceleration=1.0)
    tracks = guessed(rng.uniform(-4, 4, (n, 2)), rng.uniform(-1.5, 1.5, (n, 2)))
    p = problem(cfg, [0, 0, rng.uniform(-3, 3)], [0.5, 0.0], tracks)
    commands = np.column_stack([rng.uniform(0, 0.8, 16), rng.uniform(-0.5, 0.5, 16)])
    if safety_problem(p) is p:
        forced = replace(p, safety=True)
        assert passes(forced, commands)[0].tolist() == passes(p, commands)[0].tolist()


@settings(max_examples=40, deadline=None)
@given(v=st.floats(-2, 2), w=st.floats(-2, 2), n=st.integers(1, 8),
       seed=st.integers(0, 2 ** 16), acc=st.sampled_from([0.0, 1.0]))
def test_checked_command_always_finite_and_within_bounds(v, w, n, seed, acc):
    # obstacles all round the robot, some overlapping it, some fast: whatever the check
    # does, the command is finite, within the limits and the acceleration bounds
    rng = np.random.default_rng(seed)
    tracks = Tracks(rng.uniform(-2, 2, (n, 2)), rng.uniform(0.1, 0.8, n),
                    rng.uniform(-1.5, 1.5, (n, 2)), position_std=rng.uniform(0, 0.3, n))
    cfg = PlannerConfig(max_linear_acceleration=acc, particles=16)
    state = RobotState(0.0, 0.0, 0.3, v, w)
    step = plan(state, [4.0, 1.0], tracks, cfg, rng)
    lim = cfg.limits
    assert np.all(np.isfinite(step.command))
    assert lim.v_min <= step.command[0] <= lim.v_max
    assert abs(step.command[1]) <= lim.w_max
    if acc:
        prev = lim.clamp(np.array([v, w]))
        assert abs(step.command[0] - prev[0]) <= acc * cfg.rollout_dt + 1e-9
    assert step.info['braking'] in ('clear', 'kept', 'replaced', 'held', 'committed',
                                     'evaded', 'brake')


def test_a_robot_at_rest_stays_while_a_walker_passes_close_by_its_best_guessed_path():
    # a robot at rest; a walker coming head-on along a lane 2 cm clear of it, its disc
    # grown by its uncertainty over every way out: the chosen command, setting off on a
    # rollout that does not keep the margin, is replaced by the best-scoring one that keeps
    # the robot at rest (turning in place); not when the walker's best-guessed path
    # overlaps the robot by more than hold_at_rest_overlap, nor passes beyond the margin,
    # nor when the robot is moving, its rollout keeps the margin, or the rule is off
    cfg = PlannerConfig()
    r = cfg.robot_radius

    def walker(gap):
        return Tracks([[1.5, r + 0.3 + gap]], [0.3], [[-0.5, 0.0]], position_std=[0.03],
                      velocity_std=[0.1])

    published = np.array([[0.1, -0.04], [0.0, 0.0], [0.0, -0.5]])
    scores, clearance = np.array([1.0, 3.0, 2.0]), np.array([-0.3, -0.5, -0.5])
    at_rest = problem(cfg, [0, 0, 0.28], [0.0, 0.1], walker(0.02))
    command, j, _, info = safe_command(at_rest, published, scores, 0, 0.1, clearance)
    assert info['braking'] == 'held' and j == 2 and np.allclose(command, [0.0, -0.5])
    assert holds_at_rest(at_rest, published[0], clearance[0])
    for gap in (-0.01, 0.0, 0.04):
        assert holds_at_rest(problem(cfg, [0, 0, 0.28], [0, 0], walker(gap)), published[0],
                             -0.3)
    for case, (pose_command, gap, kept, c) in {
            'overlapping by 3 cm': ([0.0, 0.0], -0.03, -0.3, cfg),
            'beyond the margin': ([0.0, 0.0], cfg.safety_margin + 0.01, -0.3, cfg),
            'moving': ([0.3, 0.0], 0.02, -0.3, cfg),
            'a rollout keeping the margin': ([0.0, 0.0], 0.02, cfg.safety_margin, cfg),
            'off': ([0.0, 0.0], 0.02, -0.3, cfg.with_values(hold_at_rest=False))}.items():
        p = problem(c, [0, 0, 0.28], pose_command, walker(gap))
        assert not holds_at_rest(p, published[0], kept), case
