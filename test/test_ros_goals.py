"""Goals from the command line as a user sends them: every node that listens gets the goal
however late it subscribed, and send_goal counts only the answers to its own goal."""
import contextlib
import os
import pathlib
import subprocess
import sys
import threading
import time

import pytest
import yaml
from builtin_interfaces.msg import Time
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import qos_profile_sensor_data
from ros_fixtures import ros_context, spin_until
from std_msgs.msg import String

from spsoipf_ros.ros.fake_world_node import FakeWorldNode
from spsoipf_ros.ros.goals import GOAL_LATCHED, goal_id, parse_status, status_text, subscribe_goals
from spsoipf_ros.ros.planner_node import PlannerNode
from spsoipf_ros.ros.qos import STATUS
from spsoipf_ros.ros.send_goal import goal_message

WAIT = 60.0
"""Longest wall time [s] for a node process to come up or a run to end (a loaded machine
starts a planner in seconds: numba's kernels are loaded from the cache)."""


def open_field(tmp_path, time_limit=60.0):
    path = tmp_path / 'open.yaml'
    path.write_text(yaml.safe_dump({'name': 'open', 'robot': {'start': [0, 0, 0],
                                                              'radius': 0.2},
                                    'goal': [9, 9], 'time_limit': time_limit}))
    return path


def script(name):
    """The installed console script ``name`` (what ``ros2 run spsoipf_ros NAME`` starts)."""
    return str(pathlib.Path(sys.executable).parent / name)


def send_goal(domain, *args):
    """A send_goal process on ``domain``, as a user starts it."""
    return subprocess.Popen([sys.executable, '-m', 'spsoipf_ros.ros.send_goal', *args],
                            env=dict(os.environ, ROS_DOMAIN_ID=str(domain)),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


@contextlib.contextmanager
def spinning(executor):
    """The executor spun in a thread, so that this one can start processes and nodes."""
    stop = threading.Event()
    spinner = threading.Thread(target=lambda: [executor.spin_once(timeout_sec=0.02)
                                               for _ in iter(stop.is_set, True)])
    spinner.start()
    try:
        yield
    finally:
        stop.set()
        spinner.join()


def until(predicate, timeout=WAIT):
    deadline = time.monotonic() + timeout
    while not predicate() and time.monotonic() < deadline:
        time.sleep(0.02)
    return predicate()


def test_a_latched_goal_is_taken_once_a_volatile_one_each_time_it_comes():
    with ros_context() as (context, executor, _):
        node = Node('listener', context=context)
        executor.add_node(node)
        got = []
        subscribe_goals(node, 'goal_pose', got.append)
        latched = send_goal_publisher(node, latched=True)
        volatile = send_goal_publisher(node, latched=False)
        assert spin_until(executor, lambda: latched.get_subscription_count() == 2
                          and volatile.get_subscription_count() == 1)
        first = goal_message(1.0, 2.0, 0.0, 'odom', node.get_clock().now().to_msg())
        latched.publish(first)                        # on both subscriptions: taken once
        assert spin_until(executor, lambda: len(got) == 1)
        spin_until(executor, lambda: len(got) > 1, 0.5)
        assert len(got) == 1
        volatile.publish(first)                       # sent again by hand: a goal again
        volatile.publish(first)
        assert spin_until(executor, lambda: len(got) == 3)
        node.destroy_node()


def send_goal_publisher(node, latched):
    return node.create_publisher(PoseStamped, 'goal_pose', GOAL_LATCHED if latched else 10)


def test_status_text_names_the_goal_it_answers():
    stamp = goal_message(0, 0, 0, 'odom', Time(sec=12, nanosec=5)).header.stamp
    assert goal_id(stamp) == '12.000000005'
    assert parse_status(status_text('reached', goal_id(stamp))) == ('reached', '12.000000005')
    assert parse_status(status_text('idle')) == ('idle', None)


@pytest.mark.parametrize('first', ['planner', 'fake_world'])
def test_a_goal_reaches_the_planner_and_the_world_whichever_subscribed_first(tmp_path, first):
    # send_goal is started with only one of them up; the other subscribes only once the
    # first has taken the goal (too late for a goal published once on a volatile topic)
    with ros_context() as (context, executor, domain):
        make = {
            'planner': lambda: PlannerNode(context=context, parameter_overrides=[
                Parameter('use_sim_time', value=True)]),
            'fake_world': lambda: FakeWorldNode(context=context, parameter_overrides=[
                Parameter('scenario', value=str(open_field(tmp_path))),
                Parameter('lockstep', value=True)])}
        took = {'planner': lambda n: n.goal_id is not None,
                'fake_world': lambda n: n.ports[0].run == 1}
        nodes = {first: make[first]()}
        executor.add_node(nodes[first])
        with spinning(executor):
            proc = send_goal(domain, '2.0', '0.5', '--wait', '--timeout', str(WAIT))
            try:
                assert until(lambda: took[first](nodes[first]) or proc.poll() is not None)
                assert proc.poll() is None
                second = 'fake_world' if first == 'planner' else 'planner'
                nodes[second] = make[second]()
                executor.add_node(nodes[second])
                out = proc.communicate(timeout=WAIT + 30)
            finally:
                proc.kill()
                for node in nodes.values():
                    node.destroy_node()
        assert proc.returncode == 0, out
        assert all(took[name](node) for name, node in nodes.items())
        assert nodes['fake_world'].world.status == 'success'


def test_two_goals_in_a_row_each_answered_for_itself(tmp_path):
    # world and planner as `ros2 run` starts them (processes, the world in real time),
    # then send_goal --wait twice: the second must not take the first one's 'reached',
    # latched on ~/status, for its own answer (it did, 0.04 s after sending)
    with ros_context() as (context, executor, domain):
        env = dict(os.environ, ROS_DOMAIN_ID=str(domain))
        world = subprocess.Popen(
            [script('fake_world'), '--ros-args', '-p',
             f'scenario:={open_field(tmp_path)}'], env=env, stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE, text=True)
        planner = subprocess.Popen(
            [script('planner')], env=env,
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        probe = Node('probe', context=context)
        executor.add_node(probe)
        pose, ready = [], []
        probe.create_subscription(Odometry, 'odom', lambda m: pose.append(
            (m.pose.pose.position.x, m.pose.pose.position.y)), qos_profile_sensor_data)
        probe.create_subscription(String, 'spsoipf_planner/status',
                                  lambda m: ready.append(m.data), STATUS)
        try:
            assert spin_until(executor, lambda: pose and ready, WAIT), 'nodes not up'
            with spinning(executor):
                for goal in ((2.0, 0.5), (0.5, -1.5)):
                    sent = send_goal(domain, *map(str, goal), '--wait', '--timeout', '60')
                    out = sent.communicate(timeout=90)
                    assert sent.returncode == 0, out
                    x, y = pose[-1]
                    assert abs(x - goal[0]) < 0.35 and abs(y - goal[1]) < 0.35, (pose[-1], out)
        finally:
            for proc in (world, planner):
                proc.terminate()
            errors = [proc.communicate(timeout=30)[1] for proc in (world, planner)]
            probe.destroy_node()
        assert not any('Traceback' in e for e in errors), errors


def test_send_goal_without_a_planner_says_so_and_a_stray_answer_is_not_taken():
    # a listener that answers with another goal's id: send_goal gets no answer of its own
    with ros_context() as (context, executor, domain):
        node = Node('impostor', context=context)
        executor.add_node(node)
        status = node.create_publisher(String, 'spsoipf_planner/status', STATUS)
        subscribe_goals(node, 'goal_pose', lambda m: status.publish(
            String(data=status_text('reached', '1.000000000'))))
        with spinning(executor):
            proc = send_goal(domain, '1', '2', '--timeout', '3')
            out = proc.communicate(timeout=60)
        assert proc.returncode == 2, out
        assert 'no answer' in out[1]
        node.destroy_node()
