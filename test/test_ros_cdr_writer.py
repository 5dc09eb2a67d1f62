"""The views serialized straight to CDR read back, through rclpy, as the messages rclpy
would have built."""
import numpy as np
import pytest
from builtin_interfaces.msg import Time
from geometry_msgs.msg import Point, PoseStamped
from nav_msgs.msg import Path
from rclpy.serialization import deserialize_message, serialize_message
from visualization_msgs.msg import Marker, MarkerArray

from spsoipf_ros.ros import cdr_writer


def through_rclpy(msg):
    """What a subscriber gets of ``msg`` (float32 fields rounded, as on the wire)."""
    return deserialize_message(serialize_message(msg), type(msg))


@pytest.mark.parametrize('frame', ['odom', 'map', 'o', 'robot_7/odom'])
@pytest.mark.parametrize('count', [0, 1, 4])
def test_the_path_reads_back_pose_by_pose(frame, count):
    rng = np.random.default_rng(count)
    poses = rng.uniform(-5, 5, (count, 3))
    expect = Path()
    expect.header.frame_id, expect.header.stamp = frame, Time(sec=12, nanosec=345)
    for x, y, yaw in poses:
        ps = PoseStamped(header=expect.header)
        ps.pose.position.x, ps.pose.position.y = x, y
        ps.pose.orientation.z, ps.pose.orientation.w = np.sin(yaw / 2), np.cos(yaw / 2)
        expect.poses.append(ps)
    got = deserialize_message(cdr_writer.path(poses, frame, (12, 345)), Path)
    assert got == through_rclpy(expect)


def test_a_path_of_points_faces_each_next_point():
    got = deserialize_message(cdr_writer.path(np.array([[0.0, 0.0], [0.0, 1.0], [1.0, 1.0]]),
                                              'odom', (0, 0)), Path)
    yaw = [2 * np.arctan2(p.pose.orientation.z, p.pose.orientation.w) for p in got.poses]
    assert yaw == pytest.approx([np.pi / 2, 0.0, 0.0])


@pytest.mark.parametrize('ns', ['swarm', 'ab'])
@pytest.mark.parametrize('count', [0, 1, 2, 7])
def test_the_points_marker_reads_back_as_the_marker(ns, count):
    points = np.random.default_rng(count).uniform(-3, 3, (count, 2))
    m = Marker(ns=ns, id=0, type=Marker.POINTS, action=Marker.ADD)
    m.header.frame_id, m.header.stamp = 'odom', Time(sec=3, nanosec=7)
    m.pose.orientation.w = 1.0
    m.scale.x = m.scale.y = 0.05
    m.color.r, m.color.g, m.color.b, m.color.a = 0.1, 0.4, 1.0, 0.9
    m.points = [Point(x=x, y=y) for x, y in points]
    got = deserialize_message(cdr_writer.point_markers(ns, points, 'odom', (3, 7),
                                                       (0.1, 0.4, 1.0, 0.9), 0.05),
                              MarkerArray)
    assert got == through_rclpy(MarkerArray(markers=[m]))
