"""Runs as rosbag2 bags in MCAP storage, written and read with ``rosbags`` (pure Python;
there is no ``ros2 bag`` here): the message bytes as they went over DDS (CDR), each topic
with its message type's definition and the QoS its publishers offered, as
``ros2 bag record -s mcap`` writes them, so ``ros2 bag info``, ``ros2 bag play`` and
Foxglove read them.
"""
import importlib
import pathlib

from rclpy.qos import (
    DurabilityPolicy,
    HistoryPolicy,
    LivelinessPolicy,
    QoSProfile,
    ReliabilityPolicy,
)
from rosbags.interfaces import (
    Qos,
    QosDurability,
    QosHistory,
    QosLiveliness,
    QosReliability,
    QosTime,
)
from rosbags.rosbag2 import Reader, StoragePlugin, Writer
from rosbags.typesys import Stores, get_typestore

RUN_TOPICS = {
    '/clock': 'rosgraph_msgs/msg/Clock',
    '/odom': 'nav_msgs/msg/Odometry',
    '/cmd_vel': 'geometry_msgs/msg/Twist',
    '/obstacles': 'visualization_msgs/msg/MarkerArray',
    '/scan': 'sensor_msgs/msg/LaserScan',
    '/map': 'nav_msgs/msg/OccupancyGrid',
    '/goal_pose': 'geometry_msgs/msg/PoseStamped',
    '/spsoipf_planner/plan': 'nav_msgs/msg/Path',
    '/spsoipf_planner/swarm': 'visualization_msgs/msg/MarkerArray',
    '/spsoipf_planner/guidance': 'nav_msgs/msg/Path',
    '/spsoipf_planner/tracks': 'visualization_msgs/msg/MarkerArray',
    '/spsoipf_planner/local_map': 'nav_msgs/msg/OccupancyGrid',
    '/spsoipf_planner/status': 'std_msgs/msg/String',
    '/diagnostics': 'diagnostic_msgs/msg/DiagnosticArray',
    '/fake_world/outcome': 'std_msgs/msg/String',
}
"""What a run's bag holds: topic -> message type."""
TYPESTORE = get_typestore(Stores.ROS2_JAZZY)
"""The message definitions written into the bag (Jazzy's)."""
LATCHED_TOPICS = ('/map', '/spsoipf_planner/status', '/fake_world/outcome')
"""Topics published transient-local (a volatile subscription would miss what was
published before it; a transient-local one matches no volatile publisher)."""


def record_qos(topic):
    """The recorder's subscription to ``topic``: reliable and deep, transient-local for
    LATCHED_TOPICS."""
    return QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL if topic in LATCHED_TOPICS
                      else DurabilityPolicy.VOLATILE)

_HISTORY = {HistoryPolicy.KEEP_LAST: QosHistory.KEEP_LAST,
            HistoryPolicy.KEEP_ALL: QosHistory.KEEP_ALL}
_RELIABILITY = {ReliabilityPolicy.RELIABLE: QosReliability.RELIABLE,
                ReliabilityPolicy.BEST_EFFORT: QosReliability.BEST_EFFORT}
_DURABILITY = {DurabilityPolicy.TRANSIENT_LOCAL: QosDurability.TRANSIENT_LOCAL,
               DurabilityPolicy.VOLATILE: QosDurability.VOLATILE}
_LIVELINESS = {LivelinessPolicy.AUTOMATIC: QosLiveliness.AUTOMATIC,
               LivelinessPolicy.MANUAL_BY_TOPIC: QosLiveliness.MANUAL_BY_TOPIC}


def message_class(msgtype):
    """The rclpy message class of a type name: 'nav_msgs/msg/Odometry' -> Odometry."""
    package, kind, name = msgtype.split('/')
    return getattr(importlib.import_module(f'{package}.{kind}'), name)


def _time(duration):
    ns = duration.nanoseconds
    return QosTime(sec=ns // 10 ** 9, nsec=ns % 10 ** 9)


def offered_qos(profile):
    """An rclpy QoSProfile as the rosbag2 metadata's ``offered_qos_profiles`` entry."""
    return Qos(history=_HISTORY.get(profile.history, QosHistory.UNKNOWN),
               depth=profile.depth,
               reliability=_RELIABILITY.get(profile.reliability, QosReliability.UNKNOWN),
               durability=_DURABILITY.get(profile.durability, QosDurability.UNKNOWN),
               deadline=_time(profile.deadline), lifespan=_time(profile.lifespan),
               liveliness=_LIVELINESS.get(profile.liveliness, QosLiveliness.UNKNOWN),
               liveliness_lease_duration=_time(profile.liveliness_lease_duration),
               avoid_ros_namespace_conventions=False)


class Recorder:
    """Records ``topics`` ({topic: type}) seen by ``node`` into a new bag folder ``path``
    (it must not exist), stamped with the node's clock (simulated time in a lockstep run)
    when each message arrives. A topic gets its connection, with the QoS its publishers
    offer, when its first message comes; :meth:`close` writes the metadata."""

    def __init__(self, node, path, topics=None):
        self.node, self.path = node, pathlib.Path(path)
        self.writer = Writer(self.path, version=9, storage_plugin=StoragePlugin.MCAP)
        self.writer.open()
        self.connections, self.counts = {}, {}
        for topic, msgtype in (topics or RUN_TOPICS).items():
            node.create_subscription(message_class(msgtype), topic,
                                     lambda data, t=topic, m=msgtype: self._write(t, m, data),
                                     record_qos(topic), raw=True)

    def _write(self, topic, msgtype, data):
        if topic not in self.connections:
            offered = [offered_qos(info.qos_profile)
                       for info in self.node.get_publishers_info_by_topic(topic)]
            self.connections[topic] = self.writer.add_connection(
                topic, msgtype, typestore=TYPESTORE, offered_qos_profiles=offered)
            self.counts[topic] = 0
        self.writer.write(self.connections[topic], self.node.get_clock().now().nanoseconds,
                          bytes(data))
        self.counts[topic] += 1

    def close(self):
        self.writer.close()


def read_bag(path, topics=None):
    """Messages of a bag folder in log-time order: [(topic, type, log time [ns], CDR
    bytes)], only ``topics`` (names) if given."""
    with Reader(pathlib.Path(path)) as reader:
        conns = [c for c in reader.connections if topics is None or c.topic in topics]
        return [(c.topic, c.msgtype, t, bytes(raw)) for c, t, raw in reader.messages(conns)]


def bag_topics(path):
    """{topic: (type, message count)} of a bag folder."""
    with Reader(pathlib.Path(path)) as reader:
        return {c.topic: (c.msgtype, c.msgcount) for c in reader.connections}
