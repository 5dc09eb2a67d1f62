"""Random message sequences into the planner node's callbacks, good values and bad (NaN,
inf, huge, broken quaternions, negative radii, stamps far off, time jumping back): the node
never raises, keeps its last good state, and every command it sends is finite and within
the limits."""
import math

import numpy as np
import pytest
from builtin_interfaces.msg import Time
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st
from rclpy.parameter import Parameter
from rclpy.serialization import serialize_message
from rclpy.time import Time as RosTime
from ros_fixtures import ros_context

from spsoipf_ros.ros import convert
from spsoipf_ros.ros.planner_node import STATUSES, PlannerNode
from spsoipf_ros.ros.send_goal import goal_message

value = st.one_of(st.floats(-20, 20), st.sampled_from([math.nan, math.inf, -math.inf, 3e6]))
stamp_sec = st.one_of(st.floats(0, 100), st.sampled_from([0.0, 1e9, 1.5e9]))
odometry = st.tuples(st.just('odom'), value, value, value, value, value,
                     st.sampled_from(['unit', 'zero', 'long']))
goal = st.tuples(st.just('goal'), value, value, st.sampled_from(['odom', 'map', '']))
tracks = st.tuples(st.just('tracks'), st.lists(st.tuples(
    st.integers(0, 4), value, value, st.one_of(st.floats(0, 2), st.just(-1.0), value),
    stamp_sec, st.sampled_from([0, 0, 0, 2, 3])), max_size=8))
clock = st.tuples(st.just('clock'), st.one_of(st.floats(0, 1), st.sampled_from([-30.0, 50.0])))
tick = st.tuples(st.just('tick'))
sequences = st.lists(st.one_of(odometry, goal, tracks, clock, tick, tick), max_size=40)


@pytest.fixture(scope='module')
def node():
    with ros_context() as (context, _, _):
        planner = PlannerNode(context=context, parameter_overrides=[
            Parameter('use_sim_time', value=True), Parameter('publish_swarm', value=False)])
        sent = []
        planner.cmd_pub.publish = sent.append          # record what would go to the wheels
        yield planner, sent
        planner.destroy_node()


def odometry_message(x, y, yaw, v, w, quaternion, stamp):
    msg = convert.odometry(0.0, 0.0, 0.0, 0.0, 0.0, 'odom', 'base_link', stamp)
    msg.pose.pose.position.x, msg.pose.pose.position.y = x, y
    msg.twist.twist.linear.x, msg.twist.twist.angular.z = v, w
    q = msg.pose.pose.orientation
    if quaternion == 'unit' and math.isfinite(yaw):
        q.z, q.w = math.sin(yaw / 2), math.cos(yaw / 2)
    else:
        q.x, q.y, q.z, q.w = (0.0, 0.0, 0.0, 0.0) if quaternion == 'zero' else \
            (yaw, 1.0, 1.0, 1.0)
    return msg


def markers_message(rows, stamp):
    msg = convert.circle_markers('t', [r[0] for r in rows], [(r[1], r[2]) for r in rows],
                                 [0.1] * len(rows), 'odom', stamp)
    for m, (_, _, _, diameter, sec, action) in zip(msg.markers, rows):
        m.scale.x, m.action = diameter, action
        m.header.stamp = convert.sec_to_stamp(sec)
    return serialize_message(msg)


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                 HealthCheck.function_scoped_fixture])
@given(sequences)
def test_any_message_sequence_gives_safe_commands(node, sequence):
    planner, sent = node
    now = 10.0
    clock = planner.get_clock()
    clock.set_ros_time_override(RosTime(seconds=now, clock_type=clock.clock_type))
    limits = planner.cfg.limits
    start = [('odom', 0.0, 0.0, 0.0, 0.0, 0.0, 'unit'), ('goal', 5.0, 0.0, 'odom'), ('tick',)]
    for action, *args in start + sequence:
        stamp = Time(sec=int(now), nanosec=0)
        if action == 'odom':
            before = planner.state
            msg = odometry_message(*args, stamp)
            planner.on_odometry(msg)
            try:
                taken = convert.odometry_to_state(msg)[0]
            except ValueError:
                assert planner.state is before               # the last good state stays
            else:
                assert planner.state == taken                # a good one is the state
        elif action == 'goal':
            x, y, frame = args
            planner.on_goal(goal_message(x, y, 0.0, frame, stamp))
        elif action == 'tracks':
            planner.on_obstacles(markers_message(args[0], stamp))
        elif action == 'clock':
            now = max(0.0, now + args[0])
            clock.set_ros_time_override(RosTime(seconds=now, clock_type=clock.clock_type))
        else:
            planner.on_tick()
        assert planner.status in STATUSES
        held = planner.tracks.tracks(now)
        assert np.isfinite(held.centers).all() and np.isfinite(held.velocities).all()
    assert sent                                # the start alone makes it drive
    event(f'commands sent: {min(len(sent), 5)}+')
    for msg in sent:
        v, w = msg.linear.x, msg.angular.z
        assert math.isfinite(v) and math.isfinite(w)
        assert limits.v_min - 1e-12 <= v <= limits.v_max + 1e-12
        assert abs(w) <= limits.w_max + 1e-12
    sent.clear()
    planner.tracks.clear()
    planner.nav.goal, planner.state, planner.last_tick = None, None, None


def test_bad_messages_are_dropped_naming_the_field():
    """Each kind of bad value, through the node: dropped, the warning names the field."""
    with ros_context() as (context, _, _):
        planner = PlannerNode(context=context)
        warnings = []
        logger = planner.get_logger()
        logger.warn = lambda text, **kw: warnings.append(text)
        try:
            stamp = Time(sec=1)
            good = odometry_message(1.0, 2.0, 0.0, 0.0, 0.0, 'unit', stamp)
            planner.on_odometry(good)
            for args, field in (((math.nan, 0, 0, 0, 0, 'unit'), 'pose.position.x'),
                                ((0, 2e6, 0, 0, 0, 'unit'), 'pose.position.y'),
                                ((0, 0, 0, math.inf, 0, 'unit'), 'twist.linear.x'),
                                ((0, 0, 0, 0, 0, 'zero'), 'pose.orientation'),
                                ((0, 0, 0.3, 0, 0, 'long'), 'pose.orientation')):
                planner.on_odometry(odometry_message(*args, stamp))
                assert field in warnings[-1] and planner.state.x == 1.0
            planner.on_obstacles(markers_message([(1, 0.0, 1.0, -1.0, 1.0, 0),
                                                  (2, math.inf, 1.0, 0.5, 1.0, 0)], stamp))
            assert 'scale.x is negative' in warnings[-2] and 'pose.position.x' in warnings[-1]
            assert len(planner.tracks) == 0
            planner.on_goal(goal_message(math.nan, 0.0, 0.0, 'odom', stamp))
            assert 'pose.position.x' in warnings[-1] and planner.nav.goal is None
        finally:
            planner.destroy_node()
