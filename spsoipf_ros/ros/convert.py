"""The one place that converts between ROS messages and core types.

Readers raise ``ValueError`` naming the offending field; writers take plain numbers.
"""
import array
import math
from typing import NamedTuple

import numpy as np
from builtin_interfaces.msg import Duration, Time
from geometry_msgs.msg import Point, Transform, Twist, TwistStamped
from nav_msgs.msg import OccupancyGrid, Odometry
from rclpy.serialization import serialize_message
from sensor_msgs.msg import LaserScan
from trajectory_msgs.msg import MultiDOFJointTrajectory, MultiDOFJointTrajectoryPoint
from visualization_msgs.msg import Marker, MarkerArray

from spsoipf_ros.core.base.types import RobotState
from spsoipf_ros.core.perception.laser import Scan
from spsoipf_ros.core.pilot.intents import Intent
from spsoipf_ros.ros.marker_cdr import read_markers

MAX_COORDINATE = 1e6     # [m]; anything larger is a corrupt message, not a place


def stamp_to_sec(stamp):
    return stamp.sec + stamp.nanosec * 1e-9


def sec_to_stamp(t):
    sec = math.floor(t)
    return Time(sec=int(sec), nanosec=min(int(round((t - sec) * 1e9)), 999_999_999))


def _finite(name, value, limit=MAX_COORDINATE):
    if not math.isfinite(value):
        raise ValueError(f'{name} is not finite ({value})')
    if abs(value) > limit:
        raise ValueError(f'{name} is out of range (|{value}| > {limit:g})')
    return float(value)


def yaw_from_quaternion(q, name='orientation'):
    """Yaw [rad] of a unit quaternion; a zero, non-unit or non-finite one is refused."""
    for axis in 'xyzw':
        _finite(f'{name}.{axis}', getattr(q, axis), 2.0)
    norm = math.sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w)
    if abs(norm - 1.0) > 1e-2:
        raise ValueError(f'{name} is not a unit quaternion (norm {norm:.3g})')
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def yaw_to_quaternion(yaw, q):
    q.x = q.y = 0.0
    q.z = math.sin(yaw / 2.0)
    q.w = math.cos(yaw / 2.0)
    return q


def odometry_to_state(msg):
    """nav_msgs/Odometry -> (RobotState, stamp [s], frame id)."""
    p, t = msg.pose.pose.position, msg.twist.twist
    state = RobotState(_finite('pose.position.x', p.x), _finite('pose.position.y', p.y),
                       yaw_from_quaternion(msg.pose.pose.orientation, 'pose.orientation'),
                       _finite('twist.linear.x', t.linear.x, 1e3),
                       _finite('twist.angular.z', t.angular.z, 1e3))
    return state, stamp_to_sec(msg.header.stamp), msg.header.frame_id


def goal_from_pose(msg):
    """geometry_msgs/PoseStamped -> (goal (2,) [m], yaw [rad], frame id)."""
    p = msg.pose.position
    goal = np.array([_finite('pose.position.x', p.x), _finite('pose.position.y', p.y)])
    return goal, yaw_from_quaternion(msg.pose.orientation, 'pose.orientation'), \
        msg.header.frame_id


class TrackUpdates(NamedTuple):
    """What one obstacle message does to the tracks, in this order: ``clear`` all, drop
    ``deleted`` (keys), then record ``keys`` (K keys (ns, id)) at ``positions`` (K, 2) [m]
    with ``radii`` (K,) [m] at ``stamps`` (K,) [s]."""

    clear: bool
    deleted: list
    keys: list
    positions: np.ndarray
    radii: np.ndarray
    stamps: np.ndarray


def marker_updates(msg, fallback_stamp):
    """visualization_msgs/MarkerArray, as a message or serialized (bytes), -> (TrackUpdates,
    problems).

    Key = (ns, id), centre = pose.position, radius = scale.x / 2. Markers before the last
    DELETEALL are void; after it, each key's last marker decides (ADD/MODIFY or DELETE).
    A zero stamp takes ``fallback_stamp`` [s]. problems: 'marker ns/id: reason' for each
    marker dropped as invalid (non-finite or out-of-range position or scale, negative
    scale, unknown action).
    """
    raw = msg if isinstance(msg, (bytes, bytearray, memoryview)) else serialize_message(msg)
    f = read_markers(raw)
    keys = list(zip(f.ns.tolist(), f.id.tolist()))
    valid = np.ones(len(f), bool)
    problems = []

    def refuse(bad, reason):
        for i in np.flatnonzero(bad & valid):
            problems.append((i, f'marker {keys[i][0]}/{keys[i][1]}: {reason(i)}'))
        valid[bad] = False
    refuse(~np.isin(f.action, (Marker.ADD, Marker.DELETE, Marker.DELETEALL)),
           lambda i: f'unknown action {f.action[i]}')
    adding = f.action == Marker.ADD               # ADD and MODIFY share the value 0
    for name, v in (('pose.position.x', f.x), ('pose.position.y', f.y), ('scale.x', f.scale_x)):
        refuse(adding & ~np.isfinite(v), lambda i, v=v, name=name: f'{name} is not finite '
                                                                   f'({v[i]})')
        refuse(adding & (np.abs(v) > MAX_COORDINATE),
               lambda i, v=v, name=name: f'{name} is out of range (|{v[i]}| > '
                                         f'{MAX_COORDINATE:g})')
    refuse(adding & (f.scale_x < 0), lambda i: f'scale.x is negative ({f.scale_x[i]})')

    wipe = np.flatnonzero(valid & (f.action == Marker.DELETEALL))
    first = wipe[-1] + 1 if len(wipe) else 0
    index = (np.flatnonzero(valid[first:]) + first).tolist()
    last = dict(zip((keys[i] for i in index), index))    # key -> its last valid marker
    take = np.array([i for i in last.values() if f.action[i] == Marker.ADD], dtype=int)
    stamps = f.stamp[take]
    return TrackUpdates(bool(len(wipe)), [k for k, i in last.items()
                                          if f.action[i] == Marker.DELETE],
                        [keys[i] for i in take], np.column_stack([f.x[take], f.y[take]]),
                        f.scale_x[take] / 2.0, np.where(stamps == 0, fallback_stamp, stamps)
                        ), [text for _, text in sorted(problems)]


def twist(command, stamped=False, stamp=None, frame_id=''):
    """(v, w) -> geometry_msgs/Twist, or TwistStamped when ``stamped``."""
    t = Twist()
    t.linear.x, t.angular.z = float(command[0]), float(command[1])
    if not stamped:
        return t
    msg = TwistStamped()
    msg.header.stamp, msg.header.frame_id, msg.twist = stamp, frame_id, t
    return msg


def twist_command(msg):
    """geometry_msgs/Twist -> (v, w), refusing non-finite values."""
    return _finite('linear.x', msg.linear.x, 1e3), _finite('angular.z', msg.angular.z, 1e3)


def odometry(x, y, yaw, v, w, frame_id, child_frame_id, stamp):
    msg = Odometry()
    msg.header.frame_id, msg.header.stamp, msg.child_frame_id = frame_id, stamp, child_frame_id
    msg.pose.pose.position.x, msg.pose.pose.position.y = float(x), float(y)
    yaw_to_quaternion(float(yaw), msg.pose.pose.orientation)
    msg.twist.twist.linear.x, msg.twist.twist.angular.z = float(v), float(w)
    return msg


def circle_markers(ns, ids, centers, radii, frame_id, stamp, color=(0.8, 0.2, 0.2, 0.8),
                   height=0.5):
    """Circles as CYLINDER markers (scale.x = diameter): the tracks the planner reads."""
    msg = MarkerArray()
    for i, (c, r) in zip(ids, zip(centers, radii)):
        m = Marker()
        m.header.frame_id, m.header.stamp = frame_id, stamp
        m.ns, m.id, m.type, m.action = ns, int(i), Marker.CYLINDER, Marker.ADD
        m.pose.position.x, m.pose.position.y = float(c[0]), float(c[1])
        m.pose.position.z = height / 2
        m.pose.orientation.w = 1.0
        m.scale.x = m.scale.y = 2.0 * float(r)
        m.scale.z = height
        m.color.r, m.color.g, m.color.b, m.color.a = color
        msg.markers.append(m)
    return msg


OCCUPIED = 50
"""OccupancyGrid values at or above this are walls; below (and -1, unknown) are free."""


def occupancy_grid(occupied, resolution, origin, frame_id, stamp, unknown=None):
    """(R, C) bool grid (row 0 at the bottom), cell size [m], origin (2,) [m] ->
    nav_msgs/OccupancyGrid (100 occupied, 0 free, -1 where ``unknown`` (R, C) bool)."""
    occupied = np.asarray(occupied, dtype=bool)
    values = occupied.astype(np.int8) * 100
    if unknown is not None:
        values[np.asarray(unknown, bool) & ~occupied] = -1
    msg = OccupancyGrid()
    msg.header.frame_id, msg.header.stamp = frame_id, stamp
    msg.info.resolution = float(resolution)
    msg.info.height, msg.info.width = occupied.shape
    msg.info.origin.position.x, msg.info.origin.position.y = (float(v) for v in origin)
    msg.info.origin.orientation.w = 1.0
    msg.data = array.array('b', values.tobytes())
    return msg


def map_from_occupancy(msg):
    """nav_msgs/OccupancyGrid -> (occupied (R, C) bool, row 0 at the bottom, resolution [m],
    origin (2,) [m], frame_id). Refuses empty or inconsistent grids and rotated origins."""
    info = msg.info
    res = _finite('map.info.resolution', info.resolution, 1e3)
    if res <= 0:
        raise ValueError(f'map.info.resolution must be > 0, got {res}')
    if info.width == 0 or info.height == 0:
        raise ValueError('map.info.width/height: the grid is empty')
    if len(msg.data) != info.width * info.height:
        raise ValueError(f'map.data has {len(msg.data)} cells, width x height is '
                         f'{info.width * info.height}')
    yaw = yaw_from_quaternion(info.origin.orientation, 'map.info.origin.orientation')
    if abs(yaw) > 1e-6:
        raise ValueError('map.info.origin.orientation: rotated maps are not supported')
    origin = np.array([_finite('map.info.origin.position.x', info.origin.position.x),
                       _finite('map.info.origin.position.y', info.origin.position.y)])
    data = np.asarray(msg.data, dtype=np.int16).reshape(info.height, info.width)
    return data >= OCCUPIED, res, origin, msg.header.frame_id


def path_points(msg):
    """nav_msgs/Path -> ((P, 2) positions [m], frame_id); refuses fewer than 2 poses and
    non-finite or out-of-range coordinates, naming the pose."""
    if len(msg.poses) < 2:
        raise ValueError(f'plan: needs at least 2 poses, got {len(msg.poses)}')
    pts = np.array([[_finite(f'plan.poses[{i}].pose.position.x', p.pose.position.x),
                     _finite(f'plan.poses[{i}].pose.position.y', p.pose.position.y)]
                    for i, p in enumerate(msg.poses)])
    return pts, msg.header.frame_id


def intent_message(robot, poses, times, frame_id, stamp):
    """A robot's intent -> trajectory_msgs/MultiDOFJointTrajectory: joint_names [robot],
    one point per pose of ``poses`` (P, 3) (x [m], y [m], yaw [rad]), each at its
    ``times`` (P,) [s] after ``stamp`` (time_from_start)."""
    msg = MultiDOFJointTrajectory()
    msg.header.frame_id, msg.header.stamp, msg.joint_names = frame_id, stamp, [robot]
    for (x, y, yaw), when in zip(np.asarray(poses, dtype=float), times):
        point = MultiDOFJointTrajectoryPoint()
        point.transforms = [_transform(x, y, yaw)]
        t = sec_to_stamp(float(when))
        point.time_from_start = Duration(sec=t.sec, nanosec=t.nanosec)
        msg.points.append(point)
    return msg


def _transform(x, y, yaw):
    tf = Transform()
    tf.translation.x, tf.translation.y = float(x), float(y)
    yaw_to_quaternion(float(yaw), tf.rotation)
    return tf


def intent_from_message(msg):
    """trajectory_msgs/MultiDOFJointTrajectory -> (core.pilot.intents.Intent on the stamps'
    clock, frame_id); refuses a message that is not one robot's, points without a
    transform, non-finite or out-of-range coordinates and times that do not increase."""
    if len(msg.joint_names) != 1 or not msg.joint_names[0]:
        raise ValueError(f'intent.joint_names: expected one robot id, got {msg.joint_names}')
    robot, t0 = msg.joint_names[0], stamp_to_sec(msg.header.stamp)
    times, points = [], []
    for i, p in enumerate(msg.points):
        if not p.transforms:
            raise ValueError(f'intent.points[{i}].transforms: empty')
        tr = p.transforms[0].translation
        points.append((_finite(f'intent.points[{i}].x', tr.x),
                       _finite(f'intent.points[{i}].y', tr.y)))
        times.append(t0 + stamp_to_sec(p.time_from_start))
    return Intent(robot, np.array(times), np.array(points).reshape(-1, 2)), \
        msg.header.frame_id


def scan_from_message(msg):
    """sensor_msgs/LaserScan -> core.perception.laser.Scan; refuses (ValueError naming the field) a
    ranges length that disagrees with the angles, a zero, negative or non-finite angle
    increment, range_min > range_max, non-finite angles or range limits."""
    for name in ('angle_min', 'angle_max', 'angle_increment', 'range_min', 'range_max'):
        if not math.isfinite(getattr(msg, name)):
            raise ValueError(f'scan.{name} is not finite ({getattr(msg, name)})')
    if not msg.angle_increment > 0:
        raise ValueError(f'scan.angle_increment must be > 0, got {msg.angle_increment}')
    if msg.range_min > msg.range_max:
        raise ValueError(f'scan.range_min {msg.range_min} > range_max {msg.range_max}')
    n = len(msg.ranges)
    expected = (msg.angle_max - msg.angle_min) / msg.angle_increment + 1
    if n == 0 or abs(expected - n) > 1.01:       # drivers differ by one on the last beam
        raise ValueError(f'scan.ranges has {n} beams, its angles '
                         f'[{msg.angle_min:.4f}, {msg.angle_max:.4f}] by '
                         f'{msg.angle_increment:.6f} give {expected:.1f}')
    return Scan(np.asarray(msg.ranges, dtype=float), msg.angle_min, msg.angle_increment,
                msg.range_min, msg.range_max, stamp_to_sec(msg.header.stamp))


def scan_message(scan, frame_id, scan_time=0.0):
    """core.perception.laser.Scan -> sensor_msgs/LaserScan (ranges as float32)."""
    msg = LaserScan()
    msg.header.frame_id, msg.header.stamp = frame_id, sec_to_stamp(scan.stamp)
    msg.angle_min = float(scan.angle_min)
    msg.angle_increment = float(scan.angle_increment)
    msg.angle_max = float(scan.angle_min + scan.angle_increment * (len(scan.ranges) - 1))
    msg.range_min, msg.range_max = float(scan.range_min), float(scan.range_max)
    msg.scan_time = float(scan_time)
    msg.ranges = array.array('f', scan.ranges.astype(np.float32).tobytes())
    return msg


TRACK_HEIGHT = 1.0    # [m], how tall the planner draws its tracks


def track_markers(ids, centers, radii, velocities, frame_id, stamp):
    """Tracks as a MarkerArray for RViz: a DELETEALL (tracks that ended vanish), then per
    track a CYLINDER (ns ``tracks``, id = track id, scale.x = diameter) and, where its
    velocity is known (a finite row of ``velocities`` (M, 2) [m/s]; NaN: not yet known), an
    ARROW (ns ``velocity``, same id) from its centre to where it will be in one second."""
    msg = MarkerArray()
    wipe = Marker()
    wipe.header.frame_id, wipe.header.stamp, wipe.action = frame_id, stamp, Marker.DELETEALL
    msg.markers.append(wipe)
    for i, c, r, u in zip(ids, centers, radii, velocities):
        for ns, kind in (('tracks', Marker.CYLINDER), ('velocity', Marker.ARROW)):
            if kind == Marker.ARROW and not np.all(np.isfinite(u)):
                continue
            m = Marker()
            m.header.frame_id, m.header.stamp = frame_id, stamp
            m.ns, m.id, m.type, m.action = ns, int(i), kind, Marker.ADD
            m.pose.orientation.w = 1.0
            if kind == Marker.CYLINDER:
                m.pose.position.x, m.pose.position.y = float(c[0]), float(c[1])
                m.pose.position.z = TRACK_HEIGHT / 2
                m.scale.x = m.scale.y = 2.0 * float(r)
                m.scale.z = TRACK_HEIGHT
                m.color.r, m.color.g, m.color.b, m.color.a = 1.0, 0.6, 0.0, 0.6
            else:
                m.points = [Point(x=float(c[0]), y=float(c[1]), z=TRACK_HEIGHT),
                            Point(x=float(c[0] + u[0]), y=float(c[1] + u[1]),
                                  z=TRACK_HEIGHT)]
                m.scale.x, m.scale.y, m.scale.z = 0.05, 0.1, 0.1
                m.color.r, m.color.g, m.color.b, m.color.a = 1.0, 0.2, 0.0, 1.0
            msg.markers.append(m)
    return msg


def tracks_from_markers(msg):
    """The planner's ``~/tracks`` MarkerArray -> {id: (centre (2,), radius, velocity
    (2,))} [m, m, m/s] (for the benchmark's tracking metrics); a track without an arrow
    has its velocity not yet known: NaN."""
    out = {}
    for m in msg.markers:
        if m.action != Marker.ADD:
            continue
        if m.ns == 'tracks':
            c, _, u = out.get(m.id, (None, 0.0, np.full(2, np.nan)))
            out[m.id] = (np.array([m.pose.position.x, m.pose.position.y]), m.scale.x / 2, u)
        elif m.ns == 'velocity' and len(m.points) == 2:
            c, r, _ = out.get(m.id, (None, 0.0, None))
            out[m.id] = (c, r, np.array([m.points[1].x - m.points[0].x,
                                         m.points[1].y - m.points[0].y]))
    return {k: v for k, v in out.items() if v[0] is not None}
