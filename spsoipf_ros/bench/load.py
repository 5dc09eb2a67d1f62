"""Load and soak: the planner node under many tracks and fast odometry, on the wall clock.

``spsoipf-load-bench [--tracks 2000] [--rate 20] [--odom-rate 100] [--duration 60]
[-p NAME:=VALUE ...]`` runs a publisher process (odometry and a MarkerArray of moving
tracks) against the planner node in this process, and prints JSON: the control rate it
held, its tick time, how many tracks it considered, and its resident memory over the run
(means of either half, the largest, and once a minute from the start).
"""
import argparse
import json
import multiprocessing
import os
import sys
import time

import numpy as np

from spsoipf_ros.cli import console, number, overrides
from spsoipf_ros.ros.parameters import checked_planner_values


def _publisher(domain, tracks, rate, odom_rate, duration, seed, parent):
    """Publish odometry (robot at rest at the origin) and ``tracks`` walkers, for
    ``duration`` [s] or until the ``parent`` process is gone."""
    import rclpy
    from nav_msgs.msg import Odometry
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node
    from rclpy.qos import qos_profile_sensor_data
    from visualization_msgs.msg import MarkerArray

    from spsoipf_ros.ros import convert
    context = Context()
    rclpy.init(context=context, domain_id=domain)
    node = Node('load_publisher', context=context)
    odom = node.create_publisher(Odometry, 'odom', qos_profile_sensor_data)
    obstacles = node.create_publisher(MarkerArray, 'obstacles', qos_profile_sensor_data)
    rng = np.random.default_rng(seed)
    start = rng.uniform(-30, 30, (tracks, 2))
    velocity = rng.uniform(-0.5, 0.5, (tracks, 2))
    radii = rng.uniform(0.1, 0.4, tracks)
    t0 = time.monotonic()

    def send_odom():
        odom.publish(convert.odometry(0.0, 0.0, 0.0, 0.0, 0.0, 'odom', 'base_link',
                                      node.get_clock().now().to_msg()))

    def send_tracks():
        t = time.monotonic() - t0
        obstacles.publish(convert.circle_markers('load', range(tracks), start + t * velocity,
                                                 radii, 'odom',
                                                 node.get_clock().now().to_msg()))
    node.create_timer(1.0 / odom_rate, send_odom)
    node.create_timer(1.0 / rate, send_tracks)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    try:
        while time.monotonic() - t0 < duration and os.getppid() == parent:
            executor.spin_once(timeout_sec=0.01)
    finally:
        node.destroy_node()
        rclpy.try_shutdown(context=context)


def rss_mib():
    """Resident memory of this process [MiB]."""
    with open('/proc/self/status') as f:
        for line in f:
            if line.startswith('VmRSS:'):
                return int(line.split()[1]) / 1024.0
    return float('nan')


def run(tracks=2000, rate=20.0, odom_rate=100.0, duration=60.0, params=None, domain=140):
    import rclpy
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.parameter import Parameter

    from spsoipf_ros.ros.parameters import node_file_parameters
    from spsoipf_ros.ros.planner_node import PlannerNode
    from spsoipf_ros.ros.send_goal import GoalSender
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    pub = multiprocessing.get_context('spawn').Process(
        target=_publisher, args=(domain, tracks, rate, odom_rate, duration + 5.0, 0, os.getpid()),
        daemon=True)
    pub.start()
    context = Context()
    rclpy.init(context=context, domain_id=domain)
    values = node_file_parameters('planner.yaml', 'spsoipf_planner')
    values.update(blocked_timeout=3600.0, **(params or {}))
    planner = PlannerNode(context=context, parameter_overrides=[
        Parameter(k, value=v) for k, v in values.items()])
    ticks, considered = [], []
    tick = planner.on_tick

    def timed_tick():
        t = time.perf_counter()
        tick()
        ticks.append((time.monotonic(), (time.perf_counter() - t) * 1e3))
    planner.timer.callback = timed_tick
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(planner)
    sender = GoalSender(planner)
    memory = []
    try:
        while planner.state is None:
            executor.spin_once(timeout_sec=0.05)
        sender.send(executor, 1000.0, 0.0, frame='odom')
        t0 = time.monotonic()
        next_sample = t0
        while time.monotonic() - t0 < duration:
            executor.spin_once(timeout_sec=0.01)
            if time.monotonic() >= next_sample:
                memory.append((time.monotonic() - t0, rss_mib()))
                considered.append(len(planner.tracks))
                next_sample += 1.0
    finally:
        planner.destroy_node()
        rclpy.try_shutdown(context=context)
        pub.join(timeout=10)
        if pub.is_alive():
            pub.terminate()
    times = np.array([t for t, _ in ticks if t >= t0])
    ms = np.array([m for t, m in ticks if t >= t0])
    gaps = np.diff(times) if len(times) > 1 else np.array([np.nan])
    mem = np.array([m for _, m in memory])
    half = len(mem) // 2
    return dict(tracks=tracks, track_rate_hz=rate, odom_rate_hz=odom_rate, duration_s=duration,
                params=params or {}, control_rate_hz=round(len(times) / duration, 2),
                tick_gap_ms_p99=round(float(np.percentile(gaps, 99) * 1e3), 1),
                tick_ms_p50=round(float(np.median(ms)), 2) if len(ms) else None,
                tick_ms_p99=round(float(np.percentile(ms, 99)), 2) if len(ms) else None,
                tracks_held=int(np.median(considered)) if considered else 0,
                rss_mib_first_half=round(float(mem[:half].mean()), 1) if half else None,
                rss_mib_second_half=round(float(mem[half:].mean()), 1) if half else None,
                rss_mib_max=round(float(mem.max()), 1) if len(mem) else None,
                rss_mib_each_minute=[round(float(m), 1) for _, m in memory[::60]])


@console('spsoipf-load-bench')
def main(argv=None):
    ap = argparse.ArgumentParser(prog='spsoipf-load-bench', description=__doc__.splitlines()[0])
    ap.add_argument('--tracks', type=number(int, 0), default=2000)
    ap.add_argument('--rate', type=number(float, 0.1, 1000.0), default=20.0,
                    help='track publication rate [Hz]')
    ap.add_argument('--odom-rate', type=number(float, 0.1, 1000.0), default=100.0)
    ap.add_argument('--duration', type=number(float, 1.0), default=60.0,
                    help='[s] of wall time')
    ap.add_argument('--domain', type=number(int, 0, 232), default=140)
    ap.add_argument('-p', dest='params', action='append', default=[], metavar='NAME:=VALUE',
                    help='planner parameter override')
    a = ap.parse_args(argv)
    params = checked_planner_values(overrides(a.params), '-p ')
    print(json.dumps(run(a.tracks, a.rate, a.odom_rate, a.duration, params, a.domain),
                     indent=2))
    return 0


if __name__ == '__main__':
    sys.exit(main())
