"""The ``fake_world`` node: a scenario simulated for closed-loop tests and benchmarks.

Integrates unicycle kinematics from ``cmd_vel``, publishes ``odom``, by ``perception``
``obstacles`` (the MarkerArray the planner reads) and ``map``, or a simulated laser's
``scan`` (sensor_msgs/LaserScan, ray cast against obstacles and map cells), or both,
``/clock`` and the run's outcome on ``~/outcome`` (std_msgs/String holding JSON).
``~/reset`` (std_srvs/Trigger) starts the run again. With ``per_goal_runs`` (the default)
each goal on ``goal_pose`` starts a run from where the robot is and the world runs on
after its outcome, which stays latched on ``~/outcome``; without, one run from start-up
to the scenario's goal, and the world stops at its outcome (the benchmark's way).
In lockstep, simulated time advances ``lockstep_period`` per cmd_vel received (or after
``lockstep_timeout`` of wall time without one), so a run is as fast as the planner.
"""
import json
import math
import pathlib
import time
from dataclasses import replace

import numpy as np
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import OccupancyGrid, Odometry
from rclpy.node import Node
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan
from std_msgs.msg import String
from std_srvs.srv import Trigger
from visualization_msgs.msg import MarkerArray

from spsoipf_ros.core.faults import Faults
from spsoipf_ros.core.laser import PRESETS, LaserPose, LaserSpec
from spsoipf_ros.core.scenario import load_scenario
from spsoipf_ros.core.world import World
from spsoipf_ros.ros import convert
from spsoipf_ros.ros.entry import spin_node
from spsoipf_ros.ros.parameters import FAKE_WORLD_NODE, declare, validator
from spsoipf_ros.ros.qos import LATCHED


class FakeWorldNode(Node):
    def __init__(self, **kwargs):
        super().__init__('fake_world', **kwargs)
        self.values = declare(self, FAKE_WORLD_NODE)
        check = validator(self.values, FAKE_WORLD_NODE, core=False)
        problems = check([Parameter(k, value=v) for k, v in self.values.items()])
        if not problems.successful:
            raise ValueError(f'invalid parameters: {problems.reason}')
        self.add_on_set_parameters_callback(check)
        if not self.values['scenario']:
            raise ValueError('parameter scenario: a scenario file is required')
        self.scenario = load_scenario(self.values['scenario'])
        self.world = World(self.scenario, self.values['physics_step'])
        v = self.values
        self.per_goal = v['per_goal_runs']
        self.run = 0                   # runs started (per goal), 0 before the first goal
        self.judged = None             # the run whose outcome was logged (and written)
        if self.per_goal:
            self.world.status = 'idle'                  # no run until a goal comes
        self.faults = Faults(np.random.default_rng(v['fault_seed']), v['odom_noise'],
                             v['track_noise'], v['track_dropout'], v['message_delay'],
                             v['cmd_loss'])
        self.command = (0.0, 0.0)
        self.command_time = None       # simulated time [s] the newest cmd_vel arrived at
        self.pending = False           # lockstep: a cmd_vel arrived since the last advance
        self.waiting_since = time.monotonic()
        self.laser = laser_spec(v)
        self.rng = np.random.default_rng(v['fault_seed'] + 1)        # laser noise
        self.next_scan = 0.0                 # simulated time [s] of the next scan
        self.tracks_out = v['perception'] != 'scan'
        self.scan_out = v['perception'] != 'tracks'
        self.scan_pub = self.create_publisher(LaserScan, 'scan', 10)
        self.odom_pub = self.create_publisher(Odometry, 'odom', 10)
        self.obstacle_pub = self.create_publisher(MarkerArray, 'obstacles', 10)
        self.clock_pub = self.create_publisher(Clock, '/clock', 10)
        self.outcome_pub = self.create_publisher(String, '~/outcome', LATCHED)
        if self.scenario.map is not None and self.tracks_out:    # latched, as map_server
            m = self.scenario.map
            self.map_pub = self.create_publisher(OccupancyGrid, 'map', LATCHED)
            self.map_pub.publish(convert.occupancy_grid(
                m.occupied, m.resolution, m.origin, self.values['frame_id'],
                convert.sec_to_stamp(0.0)))
        self.create_subscription(Twist, 'cmd_vel', self.on_cmd_vel, 10)
        if self.per_goal:
            self.create_subscription(PoseStamped, 'goal_pose', self.on_goal, 10)
        self.create_service(Trigger, '~/reset', self.on_reset)
        self.get_logger().info(
            f'scenario {self.scenario.name} ({self.values["scenario"]}): '
            f'{len(self.scenario.obstacles)} obstacles'
            f'{", a map" if self.scenario.map is not None else ""}; '
            + ('each goal on goal_pose starts a run' if self.per_goal else
               f'one run to ({self.scenario.goal[0]:g}, {self.scenario.goal[1]:g})'))
        period = 1.0 / self.values['publish_rate']
        self.timer = self.create_timer(0.005 if self.values['lockstep'] else period,
                                       self.on_timer)
        self.publish_state()

    def on_cmd_vel(self, msg):
        try:
            v, w = convert.twist_command(msg)
        except ValueError as exc:
            self.get_logger().warn(f'cmd_vel dropped: {exc}', throttle_duration_sec=2.0)
            return
        if not self.faults.command_lost():
            self.command, self.command_time = (v, w), self.world.t
        self.pending = True
        if self.values['lockstep'] and (self.world.status == 'running' or self.per_goal):
            self.step(self.values['lockstep_period'])     # at once: as fast as the planner

    def on_goal(self, msg):
        """A goal starts a new run from where the robot is (per_goal_runs)."""
        if msg.header.frame_id != self.values['frame_id']:
            self.get_logger().warn(f'goal ignored: frame "{msg.header.frame_id}" is not '
                                   f'"{self.values["frame_id"]}"')
            return
        goal = (msg.pose.position.x, msg.pose.position.y)
        if not all(math.isfinite(g) for g in goal):
            return
        self.run += 1
        self.world.start_run(goal)
        self.get_logger().info(f'run {self.run}: to ({goal[0]:.2f}, {goal[1]:.2f}) at '
                               f't = {self.world.t:.2f} s')
        self.publish_outcome()

    def on_reset(self, request, response):
        self.world.reset()
        if self.per_goal:
            self.world.status = 'idle'
        self.judged = None
        self.faults.clear()
        self.command, self.command_time, self.pending = (0.0, 0.0), None, False
        self.next_scan = 0.0
        self.publish_state()
        response.success, response.message = True, f'{self.scenario.name} reset'
        return response

    def on_timer(self):
        if self.world.status != 'running' and not self.per_goal:
            return
        if self.values['lockstep']:
            waited = time.monotonic() - self.waiting_since
            if not self.pending and waited < self.values['lockstep_timeout']:
                return
            self.step(self.values['lockstep_period'])
        else:
            self.step(1.0 / self.values['publish_rate'])

    def stand_still_to_the_end(self):
        """Simulate the rest of the run at once with the robot stopped (moving obstacles may
        still hit it): for an in-process harness that knows no command will come."""
        if self.world.status == 'running':
            self.world.advance(0.0, 0.0, self.scenario.time_limit
                               - (self.world.t - self.world.started))
            self.publish_state()

    def step(self, duration):
        """Advance ``duration`` [s] of simulated time under the command in force; a command
        older than cmd_timeout (simulated time) is replaced by a stop."""
        fresh = self.command_time is not None and \
            self.world.t - self.command_time <= self.values['cmd_timeout']
        v, w = self.command if fresh else (0.0, 0.0)
        self.world.advance(v, w, duration, keep_going=self.per_goal)
        self.pending, self.waiting_since = False, time.monotonic()
        self.publish_state()

    def publish_state(self):
        """Odometry and obstacles (through the injected faults), clock and outcome."""
        w, v = self.world, self.values
        stamp = convert.sec_to_stamp(w.t)
        x, y, yaw = self.faults.odometry(w.x, w.y, w.yaw)
        obs = self.scenario.obstacles
        messages = [(self.odom_pub, convert.odometry(x, y, yaw, w.v, w.w, v['frame_id'],
                                                     v['child_frame_id'], stamp))]
        if self.tracks_out:
            centers, kept = self.faults.tracks(w.obstacles_at())
            ids = np.flatnonzero(kept)
            messages.append((self.obstacle_pub, convert.circle_markers(
                'obstacles', ids, centers[ids], [obs[i].radius for i in ids],
                v['frame_id'], stamp)))
        if self.scan_out and w.t >= self.next_scan - 1e-9:
            scan, _ = w.scan(self.laser, LaserPose(), self.rng)
            self.next_scan = w.t + 1.0 / self.laser.rate
            messages.append((self.scan_pub, convert.scan_message(
                scan, v['laser_frame'], 1.0 / self.laser.rate)))
        for batch in self.faults.send(w.t, messages):      # at once, or once delayed
            for pub, msg in batch:
                pub.publish(msg)
        self.clock_pub.publish(Clock(clock=stamp))
        self.publish_outcome()

    def outcome(self):
        w = self.world
        return {'scenario': self.scenario.name, 'run': self.run, 'status': w.status,
                'time': round(w.t - w.started, 4),
                'path_length': round(w.path_length, 4),
                'min_clearance': None if not np.isfinite(w.min_clearance)
                else round(w.min_clearance, 4)}

    def publish_outcome(self):
        outcome = self.outcome()
        self.outcome_pub.publish(String(data=json.dumps(outcome)))
        if self.world.status in ('running', 'idle') or self.judged == self.run:
            return
        self.judged = self.run
        self.get_logger().info(f'run {self.run}: {outcome["status"]} after '
                               f'{outcome["time"]:.2f} s, path {outcome["path_length"]:.2f} m')
        path = self.values['trajectory_file']
        if path:
            if self.per_goal:
                p = pathlib.Path(path)
                path = str(p.with_name(f'{p.stem}_{self.run}{p.suffix}'))
            self.world.write_trajectory(path)


def laser_spec(v):
    """The simulated laser (core.laser.LaserSpec) of the fake world's parameter values."""
    if v['scan_preset']:
        spec = PRESETS[v['scan_preset']]
    else:
        spec = LaserSpec(v['scan_rate'], math.radians(v['scan_fov']), v['scan_beams'],
                         v['scan_range_min'], v['scan_range_max'])
    return replace(spec, noise=v['scan_noise'], dropout=v['scan_dropout'])


def main(args=None):
    return spin_node(FakeWorldNode, 'fake_world.yaml', args)
