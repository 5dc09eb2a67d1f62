"""``send_goal X Y [--yaw A] [--frame odom] [--ns /r0] [--wait]``: publish one goal on
``goal_pose`` (under the namespace ``--ns``, a fleet's robot: ``/r0/goal_pose``).

The goal is published latched (ros.goals) once every subscription the graph shows is
matched, so every node that listens gets it, however late it subscribed while this runs.
It exits once the planner has answered this goal on ``spsoipf_planner/status`` (answers
name their goal: one left from an earlier goal never counts): 0 when taken, 3 at once on
``refused`` (a goal in another frame, or malformed). With ``--wait`` it waits on for the
outcome: 0 on ``reached``, 1 on ``blocked``, 4 when another goal replaced it. 2: no
planner, or no answer within ``--timeout``; 130: Ctrl-C.
"""
import argparse
import math
import re
import sys
import time

import rclpy
from geometry_msgs.msg import PoseStamped
from rclpy.duration import Duration
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from std_msgs.msg import String

from spsoipf_ros.cli import console
from spsoipf_ros.ros import convert
from spsoipf_ros.ros.goals import GOAL_LATCHED, goal_id, parse_status
from spsoipf_ros.ros.qos import STATUS

STATUS_TOPIC = 'spsoipf_planner/status'
EXIT_CODES = {'navigating': 0, 'reached': 0, 'blocked': 1, 'timeout': 2, 'refused': 3,
              'preempted': 4}
"""Exit status of send_goal by the planner's answer (see the module)."""
ACCEPT_TIMEOUT = 10.0
"""Longest wait [s] without ``--wait`` for the planner to take the goal."""
ACK_TIMEOUT = 2.0
"""Longest wait [s], before exiting, for every subscriber to acknowledge the goal."""


def goal_message(x, y, yaw, frame, stamp):
    msg = PoseStamped()
    msg.header.frame_id, msg.header.stamp = frame, stamp
    msg.pose.position.x, msg.pose.position.y = float(x), float(y)
    convert.yaw_to_quaternion(float(yaw), msg.pose.orientation)
    return msg


class GoalSender:
    """Publishes goals from ``node``, latched, and follows the planner's answers to them."""

    def __init__(self, node, status_topic=STATUS_TOPIC, goal_topic='goal_pose'):
        self.node = node
        self.pub = node.create_publisher(PoseStamped, goal_topic, GOAL_LATCHED)
        self.goal_topic = self.pub.topic_name
        self.sent = None                # id of the goal sent last (ros.goals.goal_id)
        self.statuses = []              # (status, goal id) as received, not yet read
        self.status = None              # the last status received for the goal sent
        node.create_subscription(String, status_topic,
                                 lambda m: self.on_status(parse_status(m.data)), STATUS)

    def on_status(self, answer):
        self.statuses.append(answer)
        if self.sent is not None and answer[1] == self.sent:
            self.status = answer[0]

    def matched(self):
        """True when a subscriber is matched and so is every subscription to the goal
        topic that the graph shows."""
        have = self.pub.get_subscription_count()
        return have > 0 and have >= self.node.count_subscribers(self.goal_topic)

    def send(self, executor, x, y, yaw=0.0, frame='odom', match_timeout=10.0):
        """Spin until a subscriber matches, and every subscription known (up to
        ``match_timeout`` [s]), publish the goal; False if none matched."""
        deadline = time.monotonic() + match_timeout
        while not self.matched() and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        if self.pub.get_subscription_count() == 0:
            return False
        msg = goal_message(x, y, yaw, frame, self.node.get_clock().now().to_msg())
        self.sent, self.status = goal_id(msg.header.stamp), None
        self.pub.publish(msg)
        return True

    def wait(self, executor, timeout, done=('reached', 'blocked')):
        """Spin until the planner answers the goal sent: ``refused`` at once, else, after
        the ``navigating`` it takes a goal with, one of ``done`` (``navigating`` itself
        when done is empty), or ``preempted`` when a status for another goal follows;
        returns it, or None on timeout. Statuses of other goals before this one's are
        not answers. ``stale_input`` meanwhile is logged: the robot stands until
        odometry returns."""
        deadline = time.monotonic() + timeout
        accepted = False
        while time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
            while self.statuses:
                status, goal = self.statuses.pop(0)
                if goal != self.sent:
                    if accepted and goal is not None and status != 'refused':
                        return 'preempted'
                    continue
                if status == 'refused':        # at once, or once odometry named its frame
                    return status
                accepted |= status == 'navigating'
                if accepted and (status in done or not done):
                    return status
                if accepted and status == 'stale_input':
                    self.node.get_logger().warn('the planner has no fresh odometry: the '
                                                'robot stands until it returns',
                                                throttle_duration_sec=5.0)
        return None

    def delivered(self, timeout=ACK_TIMEOUT):
        """Wait up to ``timeout`` [s] until every subscriber has acknowledged the goal."""
        return self.pub.wait_for_all_acked(Duration(seconds=timeout))


def parse_args(argv):
    ap = argparse.ArgumentParser(prog='send_goal', description=__doc__.splitlines()[0])
    ap.add_argument('x', type=float, help='goal x [m]')
    ap.add_argument('y', type=float, help='goal y [m]')
    ap.add_argument('--yaw', type=float, default=0.0, help='goal yaw [rad]')
    ap.add_argument('--frame', default='odom', help='frame of the goal (odometry frame)')
    ap.add_argument('--ns', default='', help='namespace of the robot (its planner\'s), e.g. '
                    '/r0; default: the root, or __ns of --ros-args')
    ap.add_argument('--wait', action='store_true', help='wait for the outcome (reached, '
                    'blocked), not only for the planner to take the goal')
    ap.add_argument('--timeout', type=float, default=300.0, help='wait at most this [s]')
    a = ap.parse_args(argv)
    for name in ('x', 'y', 'yaw', 'timeout'):
        if not math.isfinite(getattr(a, name)):
            ap.error(f'{name} must be finite')
    if a.timeout <= 0:
        ap.error(f'--timeout must be positive, not {a.timeout}')
    if a.ns and not re.fullmatch(r'/?[A-Za-z_][A-Za-z0-9_]*(/[A-Za-z_][A-Za-z0-9_]*)*', a.ns):
        ap.error(f'--ns: {a.ns!r} is not a ROS namespace (e.g. /r0)')
    a.ns = '/' + a.ns.lstrip('/') if a.ns else None
    return a


@console('send_goal')
def main(args=None):
    argv = sys.argv if args is None else args
    a = parse_args(rclpy.utilities.remove_ros_args(argv)[1:])
    rclpy.init(args=argv)
    node = None
    try:
        node = Node('send_goal', namespace=a.ns)
        executor = rclpy.executors.SingleThreadedExecutor()
        executor.add_node(node)
        sender = GoalSender(node)
        log = node.get_logger()
        if not sender.send(executor, a.x, a.y, a.yaw, a.frame):
            log.error(f'no subscriber on {sender.goal_topic}: is the planner running?')
            return 2
        log.info(f'goal ({a.x}, {a.y}, yaw {a.yaw}) sent in {a.frame} (id {sender.sent})')
        if a.wait:
            result = sender.wait(executor, a.timeout)
        else:
            result = sender.wait(executor, min(a.timeout, ACCEPT_TIMEOUT), done=())
        sender.delivered()
        log.info(f'planner: {result or "no answer"} for goal {sender.sent}')
        return EXIT_CODES[result or 'timeout']
    except (KeyboardInterrupt, ExternalShutdownException):
        return 130
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    sys.exit(main())
