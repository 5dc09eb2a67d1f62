"""Goals on ``goal_pose``: how they reach every node that listens, however late it
subscribed, and how the planner's ``~/status`` names the goal it answers.

A goal is subscribed twice: with the default (volatile) QoS, which any publisher matches
(RViz's *2D Goal Pose*, ``ros2 topic pub``), and transient-local (``GOAL_LATCHED``), which
a latched publisher (``send_goal``) matches so that a node subscribing after it published
still gets the goal while the publisher lives. A latched goal arrives on both; it is taken
once.

``~/status`` is ``'<status>'`` before any goal, else ``'<status> <stamp>'``: the stamp
(``sec.nanosec``, as ``goal_id``) of the goal that status concerns, so that an answer left
from an earlier goal is never taken for this one's.
"""
from collections import OrderedDict

from geometry_msgs.msg import PoseStamped
from rclpy.qos import QoSDurabilityPolicy, QoSProfile

GOAL_LATCHED = QoSProfile(depth=1, durability=QoSDurabilityPolicy.TRANSIENT_LOCAL)
"""The goal of a latched publisher: the last one, to subscribers that come after it."""
GOAL_DEPTH = 10
"""Queue depth of the volatile goal subscription."""
REMEMBERED = 64
"""How many goals taken are remembered to recognise the same goal on the other
subscription."""


def goal_id(stamp):
    """The id of a goal: its header stamp (builtin_interfaces/Time) as ``'sec.nanosec'``."""
    return f'{stamp.sec}.{stamp.nanosec:09d}'


def status_text(status, goal=None):
    """What ``~/status`` carries: ``status``, then the id of the goal it concerns (None:
    no goal yet)."""
    return status if goal is None else f'{status} {goal}'


def parse_status(text):
    """``~/status`` text -> (status, goal id or None)."""
    status, _, goal = text.partition(' ')
    return status, goal or None


def _key(msg):
    p, q = msg.pose.position, msg.pose.orientation
    return (msg.header.stamp.sec, msg.header.stamp.nanosec, msg.header.frame_id,
            p.x, p.y, p.z, q.x, q.y, q.z, q.w)


def subscribe_goals(node, topic, callback):
    """Subscribe ``node`` to goals (geometry_msgs/PoseStamped) on ``topic`` both ways (see
    the module) and call ``callback(msg)`` once per goal: the same message (stamp, frame,
    pose) coming again on the other subscription is dropped; sent again on the same one
    (a publisher repeating it), it is a goal again."""
    taken = OrderedDict()                   # key -> the subscription it came on

    def on(way):
        def take(msg):
            key = _key(msg)
            if taken.get(key, way) != way:
                return
            taken[key] = way
            taken.move_to_end(key)
            while len(taken) > REMEMBERED:
                taken.popitem(last=False)
            callback(msg)
        return take
    return [node.create_subscription(PoseStamped, topic, on('volatile'), GOAL_DEPTH),
            node.create_subscription(PoseStamped, topic, on('latched'), GOAL_LATCHED)]
