"""The planning step: bounds, determinism, bad input, overlap, kinematics, swarm."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from spsoipf_ros.core.base.kinematics import Limits, arc_step, pursuit, ramp, rollout
from spsoipf_ros.core.base.types import RobotState, Tracks
from spsoipf_ros.core.method.config import PlannerConfig
from spsoipf_ros.core.method.planner import plan
from spsoipf_ros.core.method.swarm import evolutionary_factor

CFG = PlannerConfig()


def field(n=5, seed=0):
    rng = np.random.default_rng(seed)
    return Tracks(rng.uniform(1, 6, (n, 2)), rng.uniform(0.2, 0.6, n),
                  rng.uniform(-0.5, 0.5, (n, 2)))


def test_core_does_not_import_rclpy():
    code = ('import sys, spsoipf_ros.core.method.planner, spsoipf_ros.core.sim.closed_loop, '
            'spsoipf_ros.core.sim.scenario; '
            'bad = [m for m in sys.modules if m.split(".")[0] in '
            '("rclpy", "geometry_msgs", "nav_msgs", "visualization_msgs")]; '
            'print(bad); sys.exit(1 if bad else 0)')
    assert subprocess.run([sys.executable, '-c', code]).returncode == 0


def test_warm_up_compiles_every_kernel_a_run_calls():
    """After the planner's and the laser's warm-ups, closed loops with walkers, a map and
    guidance, on tracks and on scans, compile nothing more (a kernel first compiled
    inside a tick takes a second, or milliseconds from the cache; the swarm's move and the
    node's dead reckoning once did). In a fresh process, so that no other test has
    compiled them already."""
    code = """if True:
        from pathlib import Path
        from spsoipf_ros.core.base import kernels, kinematics
        from spsoipf_ros.core.guidance import map_field
        from spsoipf_ros.core.method import swarm
        from spsoipf_ros.core.perception import (kalman_tracker, local_map, segmentation,
                                                 tracking)
        from spsoipf_ros.core.sim.closed_loop import run
        from spsoipf_ros.core.method.config import PlannerConfig
        from spsoipf_ros.core.perception.pipeline import Perception
        from spsoipf_ros.core.pilot.warm import warm_up
        from spsoipf_ros.core.sim.scenario import load_scenario
        def signatures():
            return {(m.__name__, n): len(getattr(m, n).signatures)
                    for m in (kalman_tracker, kernels, kinematics, local_map, map_field,
                              segmentation, swarm, tracking) for n in dir(m)
                    if hasattr(getattr(m, n), 'signatures')}
        warm_up(PlannerConfig())
        Perception.warm_up()
        before = signatures()
        for name, perception in (('mixed', 'tracks'), ('map_door', 'tracks'),
                                 ('crossing_walker', 'scan')):
            run(load_scenario(Path('scenarios') / (name + '.yaml')), PlannerConfig(),
                perception=perception)
        grown = [k for k, v in signatures().items() if v != before[k]]
        print(grown)
        raise SystemExit(1 if grown else 0)
    """
    done = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                          cwd=Path(__file__).resolve().parents[1])
    assert done.returncode == 0, done.stdout + done.stderr


def test_seeded_determinism():
    state = RobotState(0.0, 0.0, 0.3, 0.4, 0.1)
    out = []
    for _ in range(2):
        rng, swarm = np.random.default_rng(7), None
        cmds = []
        for _ in range(5):
            step = plan(state, [7.0, 3.0], field(), CFG, rng, swarm)
            swarm = step.swarm
            cmds.append(step.command)
        out.append(np.array(cmds))
    assert np.array_equal(out[0], out[1])


def finite_floats(lo=-50, hi=50):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False)


@settings(max_examples=60, deadline=None)
@given(x=finite_floats(), y=finite_floats(), yaw=finite_floats(-10, 10),
       v=finite_floats(-2, 2), w=finite_floats(-2, 2), gx=finite_floats(), gy=finite_floats(),
       n=st.integers(0, 6), seed=st.integers(0, 2 ** 16),
       acc=st.sampled_from([0.0, 1.0]), optimizer=st.sampled_from(['swarm', 'grid']))
def test_command_always_finite_and_within_bounds(x, y, yaw, v, w, gx, gy, n, seed, acc,
                                                 optimizer):
    rng = np.random.default_rng(seed)
    tracks = Tracks(rng.uniform(-50, 50, (n, 2)) + [x, y], rng.uniform(0, 3, n),
                    rng.uniform(-2, 2, (n, 2)))
    cfg = CFG.with_values(max_linear_acceleration=acc, optimizer=optimizer, particles=16)
    step = plan(RobotState(x, y, yaw, v, w), [gx, gy], tracks, cfg, rng)
    lim = cfg.limits
    assert np.all(np.isfinite(step.command))
    assert lim.v_min <= step.command[0] <= lim.v_max
    assert abs(step.command[1]) <= lim.w_max
    # the optimiser's own choice is within the limits before any clamp: the command is
    # the ramp towards it from the command in force (clamped: v, w may be out of bounds),
    # or the braking from that
    prev = lim.clamp(np.array([v, w]))
    assert lim.v_min <= step.target[0] <= lim.v_max and abs(step.target[1]) <= lim.w_max
    if step.info['braking'] != 'brake':
        np.testing.assert_allclose(step.command, ramp(prev, step.target, lim, [0.1])[0],
                                   atol=1e-12)


def test_acceleration_limit_bounds_the_change_of_command():
    cfg = CFG.with_values(max_linear_acceleration=1.0, max_angular_acceleration=1.5)
    step = plan(RobotState(0, 0, 0), [0.0, 5.0], Tracks(), cfg, np.random.default_rng(0),
                previous_command=[0.2, 0.0])
    assert abs(step.command[0] - 0.2) <= 0.1 + 1e-12
    assert abs(step.command[1]) <= 0.15 + 1e-12


@pytest.mark.parametrize('period,hold', [(0.05, 0.05), (1 / 30, 1 / 30), (0.2, 0.2),
                                         (0.13, 0.1)])
def test_the_rollout_starts_with_the_published_command_held_until_the_next_tick(period, hold):
    # whatever the control period, the pose predicted after the first step is where the
    # published command takes the robot by the next tick, and the command ramps from the
    # one in force over the time since it was sent; for the swarm, the constant candidates
    # and the manoeuvres alike
    cfg = CFG.with_values(max_linear_acceleration=1.0, max_angular_acceleration=1.5)
    chosen = set()
    for goal, prev, obstacles in (([6.0, 1.0], [0.4, 0.0], 4), ([-4.0, 0.5], [0.0, 0.0], 4),
                                  ([3.0, 4.0], [0.6, 0.2], 4), ([0.6, -0.4], [0.4, 0.0], 0),
                                  ([0.3, 1.0], [0.2, 0.3], 0), ([0.3, 1.0], [0.0, 0.0], 0)):
        state = RobotState(0.0, 0.0, 0.2, *prev)
        step = plan(state, goal, field(obstacles), cfg, np.random.default_rng(1),
                    previous_command=prev, period=period, hold=hold)
        chosen.add(step.info['best_from'])
        assert step.times[0] == pytest.approx(hold)
        np.testing.assert_allclose(np.diff(step.times), cfg.rollout_dt)
        np.testing.assert_allclose(step.path[0],
                                   arc_step(0.0, 0.0, 0.2, *step.command, hold), atol=1e-12)
        assert np.all(np.abs(step.command - prev) <= np.array([1.0, 1.5]) * period + 1e-12)
    assert chosen == {'swarm', 'candidate', 'manoeuvre'}


@pytest.mark.parametrize('kwargs,field_name', [
    (dict(goal=[np.nan, 0.0]), 'goal'),
    (dict(goal=[np.inf, 0.0]), 'goal'),
    (dict(goal=[1.0]), 'goal'),
    (dict(previous_command=[0.0, np.nan]), 'previous_command'),
])
def test_bad_step_input_names_the_field(kwargs, field_name):
    args = dict(state=RobotState(0, 0, 0), goal=[1.0, 1.0], tracks=Tracks(), cfg=CFG,
                rng=np.random.default_rng(0))
    args.update(kwargs)
    with pytest.raises(ValueError, match=field_name):
        plan(**args)


@pytest.mark.parametrize('make,field_name', [
    (lambda: RobotState(np.nan, 0, 0), 'state.x'),
    (lambda: RobotState(0, 0, np.inf), 'state.yaw'),
    (lambda: Tracks([[0, 0]], [-0.1]), 'tracks.radii'),
    (lambda: Tracks([[0, np.nan]], [0.1]), 'tracks.centers'),
    (lambda: Tracks([[0, 0]], [0.1], [[np.inf, 0]]), 'tracks.velocities'),
    (lambda: PlannerConfig(particles=0), 'particles'),
    (lambda: PlannerConfig(min_linear_velocity=0.5, max_linear_velocity=0.2),
     'min_linear_velocity'),
    (lambda: PlannerConfig(cost_terms=['attraction', 'teleport']), 'cost_terms'),
    (lambda: PlannerConfig(horizon=float('nan')), 'horizon'),
    (lambda: Limits(v_min=1.0, v_max=0.5), 'v_min'),
])
def test_bad_values_raise_naming_the_field(make, field_name):
    with pytest.raises(ValueError, match=field_name):
        make()


@pytest.mark.parametrize('v_min', [0.0, -0.3])
def test_overlapping_robot_does_not_push_in(v_min):
    # robot 0.1 m inside an obstacle's edge, facing it: nothing is non-finite, the barrier
    # is active, and the chosen motion never deepens the overlap; with reverse allowed it
    # backs out.
    tracks = Tracks([[0.8, 0.0]], [0.7], [[0.0, 0.0]])
    state = RobotState(0.0, 0.0, 0.0)
    cfg = CFG.with_values(min_linear_velocity=v_min, max_linear_acceleration=0.0,
                          max_angular_acceleration=0.0)
    step = plan(state, [5.0, 0.0], tracks, cfg, np.random.default_rng(0))
    assert np.all(np.isfinite(step.command)) and np.isfinite(step.cost)
    assert step.terms['barrier'] > 0
    dist = np.linalg.norm(step.path[:, :2] - [0.8, 0.0], axis=1)
    assert dist.min() >= 0.8 - 1e-9
    if v_min < 0:
        assert step.command[0] < 0 and dist[-1] > 0.9 + 1e-9


def test_rollout_matches_sequential_integration():
    rng = np.random.default_rng(3)
    cmds = rng.uniform([0, -0.5], [0.8, 0.5], (4, 6, 2))
    poses = rollout(np.array([1.0, 2.0, 0.4]), cmds, 0.1)
    for p in range(4):
        x, y, yaw = 1.0, 2.0, 0.4
        for k in range(6):
            x, y, yaw = arc_step(x, y, yaw, cmds[p, k, 0], cmds[p, k, 1], 0.1)
            np.testing.assert_allclose(poses[p, k], [x, y, yaw], atol=1e-12)


def test_ramp_respects_acceleration():
    lim = Limits(acc_v=1.0, acc_w=2.0)
    out = ramp(np.array([0.0, 0.0]), np.array([[0.8, -0.5]]), lim, [0.1, 0.2, 1.0])
    np.testing.assert_allclose(out[0], [[0.1, -0.2], [0.2, -0.4], [0.8, -0.5]])


def test_evolutionary_factor_is_one_for_the_outlier_and_near_zero_in_the_crowd():
    pts = np.array([[0.0, 0.0], [0.1, 0.0], [0.0, 0.1], [1.0, 1.0]])
    assert evolutionary_factor(pts, 3) == pytest.approx(1.0)   # the outlier is the best
    assert 0.0 <= evolutionary_factor(pts, 0) < 0.1


@pytest.mark.parametrize('w', [0.0, 1e-12, 0.3, -2.0])
def test_arc_step_is_the_circular_arc(w):
    x, y, yaw = arc_step(1.0, -1.0, 0.7, 0.6, w, 0.5)
    if abs(w) < 1e-9:
        expect = (1.0 + 0.3 * np.cos(0.7), -1.0 + 0.3 * np.sin(0.7))
    else:
        r = 0.6 / w
        expect = (1.0 + r * (np.sin(0.7 + w * 0.5) - np.sin(0.7)),
                  -1.0 - r * (np.cos(0.7 + w * 0.5) - np.cos(0.7)))
    np.testing.assert_allclose([x, y, yaw], [*expect, 0.7 + w * 0.5], atol=1e-12)


def test_pursuit_turns_in_place_then_drives_to_the_target_and_stops():
    lim = Limits(v_max=0.8, w_max=np.pi / 6, acc_v=1.0, acc_w=1.5)
    pose, target = np.array([0.0, 0.0, 0.0]), np.array([0.0, 1.5])      # 90 deg to the left
    cmds = pursuit(pose, np.zeros(2), target, 0.8, lim, np.full(60, 0.1), [0.1, np.pi], 2.0)
    path = rollout(pose, cmds, 0.1)
    pivot, sweep = cmds
    turning = np.flatnonzero(np.abs(pivot[:, 1]) > 0.05)
    assert np.all(pivot[:turning[0] + 20, 0] == 0.0)            # turns in place first ...
    assert np.all(sweep[:5, 1] > 0) and sweep[0, 0] < 1e-9     # turns as it drives
    for p, c in zip(path, cmds):
        assert np.hypot(*(p[-1, :2] - target)) < 0.15           # ... reaches the target
        assert abs(c[-1, 0]) < 0.05                             # and stops there
        assert np.all(c[:, 0] <= lim.v_max) and np.all(np.abs(c[:, 1]) <= lim.w_max)
        assert np.all(np.abs(np.diff(c[:, 0])) <= lim.acc_v * 0.1 + 1e-12)


def test_pursuit_along_a_path_keeps_to_it_round_a_bend_and_stops_at_its_end():
    lim = Limits(v_max=0.8, w_max=np.pi / 6, acc_v=1.0, acc_w=1.5)
    s = np.linspace(0.0, np.pi, 40)                    # a half circle of radius 1.5 m
    bend = np.column_stack([1.5 * np.sin(s), 1.5 - 1.5 * np.cos(s)])
    pose = np.array([0.0, 0.0, 0.0])
    cmds = pursuit(pose, np.zeros(2), bend, 0.8, lim, np.full(150, 0.1), [np.pi / 2], 2.0, 0.5)
    poses = rollout(pose, cmds, 0.1)[0]
    off = np.abs(np.hypot(poses[:, 0], poses[:, 1] - 1.5) - 1.5)
    assert off.max() < 0.2 and poses[:, 0].max() > 1.4    # round the bend, on it
    assert np.hypot(*(poses[-1, :2] - bend[-1])) < 0.15 and abs(cmds[0, -1, 0]) < 0.05


def test_dead_reckoning_carries_a_delayed_pose_by_the_commands_sent_since():
    from spsoipf_ros.core.base.kinematics import dead_reckon
    pose = np.array([1.0, 2.0, 0.0])
    # standing still, then 0.8 m/s straight from t = 10.1 s: at 10.4 s, 0.24 m on
    sent = [(9.9, 0.0, 0.0), (10.1, 0.8, 0.0), (10.2, 0.8, 0.0), (10.3, 0.8, 0.0)]
    np.testing.assert_allclose(dead_reckon(pose, 10.1, 10.4, sent), [1.24, 2.0, 0.0])
    # the command in force at the pose's stamp counts from the stamp; an arc is exact
    arc = dead_reckon(pose, 10.15, 10.4, [(10.1, 0.5, 0.5)])
    x, y, yaw = arc_step(1.0, 2.0, 0.0, 0.5, 0.5, 0.25)
    np.testing.assert_allclose(arc, [x, y, yaw])
    np.testing.assert_allclose(dead_reckon(pose, 10.4, 10.4, sent), pose)   # no age
    np.testing.assert_allclose(dead_reckon(pose, 1.0, 2.0, []), pose)      # no commands


def test_the_slowest_control_rate_with_the_shortest_evasion_horizon_keeps_costs_finite():
    # at 5 Hz the rollout's first step lasts 0.2 s, so it ends 0.1 s after ``horizon``;
    # the evasion window must still be open at its end (it once closed there: 0 / 0)
    cfg = CFG.with_values(evasion_horizon=0.1)
    walker = Tracks([[2.0, 0.0]], [0.3], [[-0.6, 0.0]])
    step = plan(RobotState(0.0, 0.0, 0.0), [5.0, 0.0], walker, cfg, np.random.default_rng(0),
                period=0.2, hold=0.2)
    assert np.isfinite(step.cost) and all(np.isfinite(v) for v in step.terms.values())


def test_the_plan_parks_where_it_reaches_the_goal():
    # a robot at full speed 0.5 m short of its goal: its rollout runs on past the goal,
    # but the plan it shows and shares as its intent stops where it arrives (the world
    # and the navigator stop it there), so a peer is not told it will drive on
    cfg = PlannerConfig()
    step = plan(RobotState(0.0, 0.0, 0.0, 0.8, 0.0), [0.5, 0.0], Tracks(), cfg,
                np.random.default_rng(0))
    gap = np.hypot(step.path[:, 0] - 0.5, step.path[:, 1])
    arrived = int(np.argmax(gap <= cfg.goal_tolerance))
    assert gap[arrived] <= cfg.goal_tolerance and 0 < arrived < len(gap) - 1
    np.testing.assert_array_equal(step.path[arrived:], step.path[arrived][None].repeat(
        len(gap) - arrived, axis=0))
    assert np.all(np.hypot(*np.diff(step.path[:arrived + 1, :2], axis=0).T) > 0)


def test_a_robot_facing_a_block_turns_to_the_path_in_sight_not_to_a_target_behind_it():
    # a block 0.1 m ahead of the robot's edge, the guidance target beyond it and the path
    # turning back round it (its farthest point in sight behind the robot, to the left):
    # facing the target, every way forward meets the block and turning away costs heading,
    # so the robot stood; facing the point in sight, it turns towards it
    from spsoipf_ros.core.guidance.map_field import MapField
    from spsoipf_ros.core.sim.scenario import GridMap
    occupied = np.zeros((40, 40), bool)
    occupied[:, 23:27] = True                              # x in [0.3, 0.7] m
    walls = MapField.from_grid_map(GridMap(occupied, 0.1, np.array([-2.0, -2.0])))
    state = RobotState(0.0, 0.0, 0.0, 0.0, 0.0)
    for seed in range(3):
        def command(pursue):
            return plan(state, np.array([3.0, 0.0]), Tracks(), CFG,
                        np.random.default_rng(seed), target=np.array([1.0, 0.0]),
                        target_offset=2.0, map_field=walls, pursue=pursue).command
        assert np.allclose(command(None), 0.0)                 # the target alone: stands
        v, w = command(np.array([-0.4, 0.3]))
        assert v == 0.0 and w > 0.1                            # turns left, towards it
