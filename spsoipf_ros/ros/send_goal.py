"""``send_goal X Y [--yaw A] [--frame odom] [--ns /r0] [--wait]``: publish one goal on
``goal_pose`` (under the namespace ``--ns``, a fleet's robot: ``/r0/goal_pose``).

The goal is published once a subscriber is matched (a goal published into the void is
lost). With ``--wait`` it waits for the planner's answer to this goal on
``spsoipf_planner/status`` and exits 0 on ``reached``, 1 on ``blocked``, 3 at once on
``refused`` (a goal in another frame, or malformed), 2 on timeout.
"""
import argparse
import math
import re
import sys
import time

import rclpy
from geometry_msgs.msg import PoseStamped
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from std_msgs.msg import String

from spsoipf_ros.ros import convert
from spsoipf_ros.ros.qos import STATUS

STATUS_TOPIC = 'spsoipf_planner/status'


def goal_message(x, y, yaw, frame, stamp):
    msg = PoseStamped()
    msg.header.frame_id, msg.header.stamp = frame, stamp
    msg.pose.position.x, msg.pose.position.y = float(x), float(y)
    convert.yaw_to_quaternion(float(yaw), msg.pose.orientation)
    return msg


class GoalSender:
    """Publishes a goal from ``node`` when matched and follows the planner's status."""

    def __init__(self, node, status_topic=STATUS_TOPIC, goal_topic='goal_pose'):
        self.node = node
        self.pub = node.create_publisher(PoseStamped, goal_topic, 10)
        self.statuses = []
        qos = STATUS
        node.create_subscription(String, status_topic,
                                 lambda m: self.statuses.append(m.data), qos)

    def send(self, executor, x, y, yaw=0.0, frame='odom', match_timeout=10.0):
        """Spin until a subscriber matches, publish the goal; False if none matched."""
        deadline = time.monotonic() + match_timeout
        while self.pub.get_subscription_count() == 0:
            if time.monotonic() > deadline:
                return False
            executor.spin_once(timeout_sec=0.05)
        self.statuses.clear()
        self.pub.publish(goal_message(x, y, yaw, frame, self.node.get_clock().now().to_msg()))
        return True

    def wait(self, executor, timeout, done=('reached', 'blocked')):
        """Spin until the planner answers the goal sent: ``refused`` at once, else one of
        ``done`` after the ``navigating`` it answers an accepted goal with (a status left
        from an earlier goal does not count); returns it, or None on timeout.
        ``stale_input`` meanwhile is logged: the robot stands until odometry returns."""
        deadline = time.monotonic() + timeout
        accepted = False
        while time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
            while self.statuses:
                s = self.statuses.pop(0)
                if s == 'refused' and not accepted:
                    return s
                accepted |= s == 'navigating'
                if accepted and s in done:
                    return s
                if accepted and s == 'stale_input':
                    self.node.get_logger().warn('the planner has no fresh odometry: the '
                                                'robot stands until it returns',
                                                throttle_duration_sec=5.0)
        return None


def parse_args(argv):
    ap = argparse.ArgumentParser(prog='send_goal', description=__doc__.splitlines()[0])
    ap.add_argument('x', type=float, help='goal x [m]')
    ap.add_argument('y', type=float, help='goal y [m]')
    ap.add_argument('--yaw', type=float, default=0.0, help='goal yaw [rad]')
    ap.add_argument('--frame', default='odom', help='frame of the goal (odometry frame)')
    ap.add_argument('--ns', default='', help='namespace of the robot (its planner\'s), e.g. '
                    '/r0; default: the root, or __ns of --ros-args')
    ap.add_argument('--wait', action='store_true', help='wait for reached, blocked or refused')
    ap.add_argument('--timeout', type=float, default=300.0, help='wait at most this [s]')
    a = ap.parse_args(argv)
    for name in ('x', 'y', 'yaw', 'timeout'):
        if not math.isfinite(getattr(a, name)):
            ap.error(f'{name} must be finite')
    if a.ns and not re.fullmatch(r'/?[A-Za-z_][A-Za-z0-9_]*(/[A-Za-z_][A-Za-z0-9_]*)*', a.ns):
        ap.error(f'--ns: {a.ns!r} is not a ROS namespace (e.g. /r0)')
    a.ns = '/' + a.ns.lstrip('/') if a.ns else None
    return a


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
        if not sender.send(executor, a.x, a.y, a.yaw, a.frame):
            node.get_logger().error('no subscriber on goal_pose: is the planner running?')
            return 2
        node.get_logger().info(f'goal ({a.x}, {a.y}, yaw {a.yaw}) sent in {a.frame}')
        if not a.wait:
            return 0
        result = sender.wait(executor, a.timeout)
        node.get_logger().info(f'planner status: {result or "timeout"}')
        return {'reached': 0, 'blocked': 1, 'refused': 3}.get(result, 2)
    except (KeyboardInterrupt, ExternalShutdownException):
        return 130
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    sys.exit(main())
