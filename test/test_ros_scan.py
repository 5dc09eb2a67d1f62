"""The planner's laser input through ROS: bad scans are dropped with the node alive and its
commands in bounds; a scan is placed at the pose of its stamp; tracks and the local map are
published; a closed loop on scans alone, judged by the shared referee."""
import math

import numpy as np
import pytest
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import OccupancyGrid, Odometry
from rclpy.node import Node
from referee import referee
from ros_fixtures import next_domain, planner_rig, spin_until
from sensor_msgs.msg import LaserScan
from visualization_msgs.msg import MarkerArray

from spsoipf_ros.core.perception.laser import LaserSpec
from spsoipf_ros.ros import convert
from spsoipf_ros.ros.send_goal import goal_message
from spsoipf_ros.tools.run_scenario import run

SPEC = LaserSpec(noise=0.0)


class Laser:
    """Publishes odometry, scans of discs and a goal; records what the planner sends."""

    def __init__(self, context, executor):
        self.node = Node('laser_probe', context=context)
        executor.add_node(self.node)
        self.odom = self.node.create_publisher(Odometry, 'odom', 10)
        self.scan = self.node.create_publisher(LaserScan, 'scan', 10)
        self.goal = self.node.create_publisher(PoseStamped, 'goal_pose', 10)
        self.cmds, self.tracks, self.maps = [], [], []
        self.node.create_subscription(Twist, 'cmd_vel', lambda m: self.cmds.append(
            (m.linear.x, m.angular.z)), 10)
        self.node.create_subscription(MarkerArray, 'spsoipf_planner/tracks',
                                      self.tracks.append, 10)
        self.node.create_subscription(OccupancyGrid, 'spsoipf_planner/local_map',
                                      self.maps.append, 10)

    def now(self):
        return self.node.get_clock().now().nanoseconds * 1e-9

    def send_odom(self, t, yaw=0.0, w=0.0):
        self.odom.publish(convert.odometry(0.0, 0.0, yaw, 0.0, w, 'odom', 'base_link',
                                           convert.sec_to_stamp(t)))

    def scan_of(self, centers, radii, stamp, yaw=0.0):
        scan, _ = SPEC.read((0.0, 0.0, yaw), np.asarray(centers, float), np.asarray(radii),
                            np.zeros((0, 4)), None, stamp)
        return convert.scan_message(scan, 'laser')


@pytest.fixture
def rig():
    with planner_rig(Laser, lambda p: p.scan.get_subscription_count() > 0
                     and p.goal.get_subscription_count() > 0, odom_timeout=5.0) as rig:
        yield rig


def test_bad_scans_are_dropped_and_the_node_keeps_commanding_in_bounds(rig):
    planner, probe, executor = rig
    t = probe.now()
    probe.send_odom(t)
    probe.goal.publish(goal_message(5.0, 0.0, 0.0, 'odom', convert.sec_to_stamp(t)))
    bad = []
    for change in ({'ranges': [1.0] * 10}, {'angle_increment': 0.0},
                   {'angle_increment': -0.01}, {'range_min': 40.0},
                   {'angle_min': math.nan}, {'stamp': t - 100.0}):
        msg = probe.scan_of([[3.0, 0.0]], [0.3], t)
        for key, value in change.items():
            if key == 'stamp':
                msg.header.stamp = convert.sec_to_stamp(value)
            elif key == 'ranges':
                msg.ranges = value
            else:
                setattr(msg, key, value)
        bad.append(msg)
    for msg in bad:
        probe.scan.publish(msg)
        probe.send_odom(probe.now())
        spin_until(executor, lambda: False, 0.1)
    assert planner.scans == 0
    t = probe.now()
    probe.send_odom(t)
    spin_until(executor, lambda: False, 0.05)
    probe.scan.publish(probe.scan_of([[3.0, 0.0]], [0.3], t))
    assert spin_until(executor, lambda: planner.scans == 1, 3.0)
    assert spin_until(executor, lambda: len(probe.cmds) > 3, 3.0)
    assert all(math.isfinite(v) and math.isfinite(w) and 0 <= v <= 0.8
               and abs(w) <= math.pi / 6 + 1e-9 for v, w in probe.cmds)


def test_a_scan_is_placed_at_the_pose_of_its_stamp(rig):
    planner, probe, executor = rig
    t0 = probe.now()
    for k in range(6):                      # turning at 0.5 rad/s, odometry every 20 ms
        probe.send_odom(t0 + 0.02 * k, 0.5 * 0.02 * k, 0.5)
        spin_until(executor, lambda k=k: len(planner.poses) == k + 1, 1.0)
    assert len(planner.poses) == 6
    # a disc at (4, 0) in the world, seen at t0 + 0.04 with the robot then at yaw 0.02:
    # at the newest pose (yaw 0.05) it would be placed 12 cm off
    stamp = t0 + 0.04
    for k in range(4):
        probe.scan.publish(probe.scan_of([[4.0, 0.0]], [0.3], stamp, yaw=0.5 * 0.04))
        spin_until(executor, lambda k=k: planner.scans == k + 1, 2.0)
    assert planner.scans == 4
    tracks = planner.perception.tracker.tracks(stamp)
    assert len(tracks) == 1
    assert np.hypot(*(tracks.centers[0] - [4.0, 0.0])) < 0.02


def test_tracks_and_the_local_map_are_published(rig):
    planner, probe, executor = rig
    t = probe.now()
    probe.send_odom(t)
    spin_until(executor, lambda: planner.odom_frame is not None, 2.0)
    assert spin_until(executor, lambda: planner.tracks_pub.get_subscription_count() > 0, 5.0)
    for k in range(8):
        stamp = t + 0.1 * k
        spin_until(executor, lambda: probe.now() > stamp - 0.3, 1.0)   # scan_max_age
        probe.send_odom(stamp)
        probe.scan.publish(probe.scan_of([[3.0, 0.5]], [0.25], stamp))
        assert spin_until(executor, lambda k=k: planner.scans == k + 1, 2.0)
    assert spin_until(executor, lambda: len(probe.tracks) == 8 and probe.maps, 2.0)
    seen = [convert.tracks_from_markers(m) for m in probe.tracks]
    assert [len(s) for s in seen] == [0, 0] + [1] * 6         # confirmed at the third hit
    (_, _, first), = seen[2].values()
    assert np.isnan(first).all()          # no arrow: its velocity is not yet known
    (centre, radius, velocity), = seen[-1].values()
    assert np.hypot(*(centre - [3.0, 0.5])) < 0.02 and radius == pytest.approx(0.25, abs=0.03)
    assert np.array_equal(velocity, [0.0, 0.0])              # then seen standing still
    # with no goal no tick has looked at the walls: the scans' callbacks built them
    local = planner.perception.map
    built, walls = local._field or (None, None)
    assert built == local.version and 'boxes' in vars(walls) and planner.scan_ms > 0
    grid = probe.maps[-1]
    assert grid.header.frame_id == 'odom' and grid.info.resolution == pytest.approx(0.05)
    assert max(grid.data) <= 100 and min(grid.data) >= -1


def test_closed_loop_through_the_laser_alone(scenario_dir, tmp_path):
    for name in ('static_circles', 'crossing_walker'):
        csv = tmp_path / f'{name}__spsoipf__s0.csv'
        out = run(scenario_dir / f'{name}.yaml', seed=0, trajectory_file=csv,
                  domain_id=next_domain(), wall_timeout=240,
                  world_params={'perception': 'scan'})
        assert out['status'] == 'success', out
        assert out['tracking']['frames'] > 50
        if name == 'crossing_walker':
            assert out['tracking']['vel_rmse'] < 0.05 and out['tracking']['id_switches'] == 0
            assert 0 < out['tracking']['vel_unknown'] < 0.2
    res = referee([scenario_dir / f'{n}.yaml' for n in ('static_circles', 'crossing_walker')],
                  tmp_path, tmp_path)
    if res is not None:
        assert len(res) == 2 and all(r['success'] and not r['collision'] for r in res)


def test_the_node_s_perception_defaults_are_the_core_s():
    from spsoipf_ros.core.perception.pipeline import Perception
    from spsoipf_ros.ros.parameters import PLANNER_NODE
    node = Perception.from_parameters({k: s.default for k, s in PLANNER_NODE.items()})
    core = Perception()
    assert node.laser == core.laser and node.segmentation == core.segmentation
    assert node.tracker.cfg == core.tracker.cfg and node.map.cfg == core.map.cfg
