"""The cost terms one by one, against values worked by hand from method.md (eq. 9-10 and
section 4), on rollouts whose poses are known: constant commands without acceleration
limits, from the origin."""
import math

import numpy as np
import pytest

from spsoipf_ros.core.base.types import RobotState, Tracks
from spsoipf_ros.core.method.config import PlannerConfig
from spsoipf_ros.core.method.costs import TERMS, Batch, Problem
from spsoipf_ros.core.method.planner import preferred_speed

W_MAX = math.pi / 6


def problem(goal, tracks=Tracks(), steps=10, command=(0.0, 0.0), v_des=0.8, **cfg):
    """Robot at the origin facing +x, no acceleration limits, steps of 0.1 s."""
    cfg = PlannerConfig(max_linear_acceleration=0.0, max_angular_acceleration=0.0, **cfg)
    goal = np.asarray(goal, dtype=float)
    return Problem(cfg=cfg, pose=np.zeros(3), command=np.asarray(command, dtype=float),
                   goal=goal, target=goal, tracks=tracks,
                   times=0.1 * np.arange(1, steps + 1), preferred_speed=v_des)


def term(name, p, targets, sequences=None):
    return TERMS[name](p, Batch(p, np.asarray(targets, dtype=float), sequences))


def test_eq_10_line_of_sight_rate_above_w_max_costs_and_below_it_does_not():
    # 0.5 m/s straight for 1 s ends at (0.5, 0) moving along +x with the goal 0.3 m to
    # its left: J (q_g - q) = (-0.3, 0), so thetadot = 0.15 / (0.09 + eps0) = 1.5 rad/s
    p = problem([0.5, 0.3])
    rate = 0.5 * 0.3 / (0.3 ** 2 + 0.01)
    cost = term('kinematic', p, [[0.5, 0.0], [0.0, 0.0]])
    assert cost[0] == pytest.approx(((rate - W_MAX) / W_MAX) ** 2)
    assert cost[1] == 0.0                                   # standing: no line-of-sight rate
    far = problem([0.5, 3.0])                               # 0.5 * 3 / 9.01 < w_max
    assert term('kinematic', far, [[0.5, 0.0]])[0] == 0.0
    ahead = problem([3.0, 0.0])                             # driving at the goal: rate 0
    assert term('kinematic', ahead, [[0.8, 0.0]])[0] == 0.0


def test_speed_is_the_mean_command_against_v_des_over_v_max():
    p = problem([10.0, 0.0], v_des=0.6)
    cost = term('speed', p, [[0.6, 0.0], [0.2, 0.1], [0.8, 0.0]])
    np.testing.assert_allclose(cost, [0.0, (0.4 / 0.8) ** 2, (0.2 / 0.8) ** 2], atol=1e-15)
    # a sequence: half the rollout at 0.8, half standing: its mean 0.4
    seq = np.zeros((1, 10, 2))
    seq[0, :5, 0] = 0.8
    assert term('speed', p, np.zeros((0, 2)), seq)[0] == pytest.approx((0.2 / 0.8) ** 2)


def test_speed_counts_the_steps_up_to_the_goal_only():
    # at 0.5 m/s the goal 0.45 m ahead is within its 0.2 m tolerance after 0.3 s: the
    # rollout ends there, and a sequence that would stop later is scored on its driving
    p = problem([0.45, 0.0], v_des=0.5)
    seq = np.zeros((1, 10, 2))
    seq[0, :, 0] = 0.5
    seq[0, 5:, 0] = 0.0
    assert term('speed', p, np.zeros((0, 2)), seq)[0] == pytest.approx(0.0)


def test_smoothness_is_the_first_step_change_normalised_by_the_bounds():
    p = problem([10.0, 0.0], command=(0.4, 0.2))
    cost = term('smoothness', p, [[0.4, 0.2], [0.8, -0.2], [0.0, 0.2]])
    np.testing.assert_allclose(cost, [0.0, (0.4 / 0.8) ** 2 + (0.4 / W_MAX) ** 2,
                                      (0.4 / 0.8) ** 2])


def test_heading_is_half_one_minus_cos_of_the_error_fading_at_the_target():
    p = problem([10.0, 0.0])
    c = term('heading', p, [[0.0, 0.0], [0.0, W_MAX]])
    # standing facing the target: 0; turning w_max for 1 s: error w_max at 10 m
    assert c[0] == pytest.approx(0.0)
    assert c[1] == pytest.approx(0.5 * (1 - math.cos(W_MAX)) * 10 / 10.2)
    behind = problem([-10.0, 0.0])
    assert term('heading', behind, [[0.0, 0.0]])[0] == pytest.approx(10 / 10.2)
    here = problem([0.0, 0.0])                          # on the target: facing is moot
    assert term('heading', here, [[0.0, 0.0]])[0] == 0.0


def test_heading_faces_the_point_given_to_face_instead_of_the_target():
    from dataclasses import replace
    p = replace(problem([10.0, 0.0]), facing=np.array([-10.0, 0.0]))
    assert term('heading', p, [[0.0, 0.0]])[0] == pytest.approx(10 / 10.2)
    assert term('heading', replace(p, facing=None), [[0.0, 0.0]])[0] == pytest.approx(0.0)


def test_barrier_is_zero_clear_of_the_margin_and_grows_with_an_earlier_contact():
    # a disc of radius 0.3 at (1.5, 0): the robot (0.2) touches it when x > 1.0
    tracks = Tracks([[1.5, 0.0]], [0.3])
    p = problem([5.0, 3.0], tracks, steps=20)
    cost = term('barrier', p, [[0.0, 0.0], [0.8, 0.0], [0.6, 0.0], [0.4, W_MAX]])
    assert cost[0] == 0.0 and cost[3] == 0.0          # standing; turning away keeps clear
    margin = p.cfg.safety_margin

    def expect(v):
        x = v * 0.1 * np.arange(1, 21)
        clear = np.abs(1.5 - x) - 0.5
        hit = np.flatnonzero(clear < margin)[0]
        return 1 + (20 - hit) / 20 + np.maximum(margin - clear, 0).mean() / margin
    assert cost[1] == pytest.approx(expect(0.8))
    assert cost[2] == pytest.approx(expect(0.6))
    assert cost[1] > cost[2] > 1.0


def test_preferred_speed_brakes_for_the_goal_and_turns_into_a_target_off_the_heading():
    cfg = PlannerConfig()                        # v_max 0.8, a 1 m/s^2, w_max pi / 6
    at = RobotState(0.0, 0.0, 0.0)
    assert preferred_speed(at, np.array([10.0, 0.0]), cfg) == pytest.approx(0.8)
    assert preferred_speed(at, np.array([0.2, 0.0]), cfg) == pytest.approx(math.sqrt(0.4))
    assert preferred_speed(at, np.array([0.2, 0.0]), cfg, 1.0) == pytest.approx(0.8)
    # a target 1 m to the left: the circle through both tangent to the heading has radius
    # 0.5 m, so v = w_max * 0.5
    assert preferred_speed(at, np.array([0.0, 1.0]), cfg) == pytest.approx(W_MAX * 0.5)
    # 30 degrees off at 1 m: radius 1 / (2 sin 30) = 1 m
    off = np.array([math.cos(math.pi / 6), math.sin(math.pi / 6)])
    assert preferred_speed(at, off, cfg) == pytest.approx(W_MAX * 1.0)
    assert preferred_speed(at, np.array([-1.0, 0.0]), cfg) == pytest.approx(W_MAX * 0.5)


def test_people_term_keeps_its_distance_from_movers_and_fleet_robots_standing_or_not():
    """A disc 0.2 m of clearance ahead of the standing robot: nothing if it is a standing
    obstacle, (1 - 0.2 / 0.5)^2 if it is a robot of the fleet standing (it may set off;
    one parked beside another's way out pinned it there), as for a walker."""
    center, radius, still = np.array([[0.7, 0.0]]), np.array([0.3]), np.array([5.0])
    cfg = dict(people_distance=0.5, robot_radius=0.2)
    cases = {'post': Tracks(center, radius, still_for=still),
             'robot': Tracks(center, radius, still_for=still, peer=np.array([True])),
             'walker': Tracks(center, radius, np.array([[0.0, 0.01]]))}
    cost = {k: term('people', problem([5.0, 0.0], t, **cfg), [[0.0, 0.0]])[0]
            for k, t in cases.items()}
    assert cost['post'] == 0.0
    assert cost['robot'] == pytest.approx((1 - 0.2 / 0.5) ** 2)
    assert cost['walker'] == pytest.approx((1 - 0.2 / 0.5) ** 2, abs=0.01)
