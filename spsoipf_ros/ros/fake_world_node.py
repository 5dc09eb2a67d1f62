"""The ``fake_world`` node: a scenario simulated for closed-loop tests and benchmarks.

Integrates unicycle kinematics from ``cmd_vel``, publishes ``odom``, by ``perception``
``obstacles`` (the MarkerArray the planner reads) and ``map``, or a simulated laser's
``scan`` (sensor_msgs/LaserScan, ray cast against obstacles and map cells), or both,
``/clock`` and the run's outcome on ``~/outcome`` (std_msgs/String holding JSON). In a
scenario with several robots each has these topics under its name (``/r0/odom``,
``/r0/cmd_vel``, ``/r0/map``, ...), sees the others among its obstacles and in its scans,
and ``~/outcome`` reports every robot.
``~/reset`` (std_srvs/Trigger) starts the run again. With ``per_goal_runs`` (the default)
each goal on ``goal_pose`` starts a run from where the robot is and the world runs on
after its outcome, which stays latched on ``~/outcome``; without, one run from start-up
to the scenario's goal, and the world stops at its outcome (the benchmark's way).
In lockstep, simulated time advances ``lockstep_period`` once every robot that runs has
sent a cmd_vel (or after ``lockstep_timeout`` of wall time without), so a run is as fast
as the planners.
"""
import json
import math
import pathlib
import time
from dataclasses import replace

import numpy as np
from geometry_msgs.msg import Twist
from nav_msgs.msg import OccupancyGrid, Odometry
from rclpy.node import Node
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan
from std_msgs.msg import String
from std_srvs.srv import Trigger
from visualization_msgs.msg import MarkerArray

from spsoipf_ros.core.perception.laser import PRESETS, LaserPose, LaserSpec
from spsoipf_ros.core.sim.closed_loop import robot_seed
from spsoipf_ros.core.sim.faults import Faults
from spsoipf_ros.core.sim.scenario import load_scenario
from spsoipf_ros.core.sim.scenario_lint import walkers_through
from spsoipf_ros.core.sim.world import World
from spsoipf_ros.ros import convert
from spsoipf_ros.ros.entry import spin_node
from spsoipf_ros.ros.goals import subscribe_goals
from spsoipf_ros.ros.parameters import FAKE_WORLD_NODE, declare, validator
from spsoipf_ros.ros.qos import LATCHED

OVERLAPS_LOGGED = 3
"""Overlaps of walkers (core.sim.scenario_lint) named one by one at start; the rest counted."""


def topic(robot, name):
    """A robot's topic: ``name`` for a one-robot scenario, ``<robot>/<name>`` in a fleet."""
    return f'{robot}/{name}' if robot else name


class Port:
    """One robot's side of the world: its publishers, the command in force (v, w) and when
    it arrived (command_time, simulated [s]), whether one arrived since the last advance
    (pending), the runs started (run, per goal; 0 before the first), the run whose outcome
    was logged (judged), its faults and when its next scan is due [s]."""

    def __init__(self, node, index, spec, faults):
        self.index, self.name, self.faults = index, spec.name, faults
        self.odom_pub = node.create_publisher(Odometry, topic(spec.name, 'odom'), 10)
        self.obstacle_pub = node.create_publisher(MarkerArray, topic(spec.name, 'obstacles'),
                                                  10)
        self.scan_pub = node.create_publisher(LaserScan, topic(spec.name, 'scan'), 10)
        node.create_subscription(Twist, topic(spec.name, 'cmd_vel'),
                                 lambda m: node.on_cmd_vel(self, m), 10)
        if node.per_goal:
            subscribe_goals(node, topic(spec.name, 'goal_pose'), lambda m: node.on_goal(self, m))
        self.clear()
        self.run, self.judged = 0, None

    def clear(self):
        self.command, self.command_time, self.pending = (0.0, 0.0), None, False
        self.released = False          # no command will come: not waited for, stopped
        self.next_scan = 0.0
        self.faults.clear()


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
        if self.per_goal:
            self.world.status = 'idle'                  # no run until a goal comes
        self.waiting_since = time.monotonic()
        self.laser = laser_spec(v)
        self.rng = np.random.default_rng(v['fault_seed'] + 1)        # laser noise
        self.tracks_out = v['perception'] != 'scan'
        self.scan_out = v['perception'] != 'tracks'
        if self.scan_out:
            overlaps = walkers_through(self.scenario)
            for overlap in overlaps[:OVERLAPS_LOGGED]:
                self.get_logger().warn(f'{self.scenario.name}: {overlap}; the simulated '
                                       'laser sees the two as one')
            if len(overlaps) > OVERLAPS_LOGGED:
                more = len(overlaps) - OVERLAPS_LOGGED
                self.get_logger().warn(f'{self.scenario.name}: and {more} more such '
                                       'overlaps (core.sim.scenario_lint)')
        self.ports = [Port(self, i, r, Faults(
            np.random.default_rng(robot_seed(v['fault_seed'], i)), v['odom_noise'],
            v['track_noise'], v['track_dropout'], v['message_delay'], v['cmd_loss']))
            for i, r in enumerate(self.scenario.robots)]
        self.clock_pub = self.create_publisher(Clock, '/clock', 10)
        self.outcome_pub = self.create_publisher(String, '~/outcome', LATCHED)
        self.map_pubs = []
        if self.scenario.map is not None and self.tracks_out:    # latched, as map_server
            m = self.scenario.map
            grid = convert.occupancy_grid(m.occupied, m.resolution, m.origin,
                                          self.values['frame_id'], convert.sec_to_stamp(0.0))
            for port in self.ports:               # each robot's planner reads its own map
                self.map_pubs.append(self.create_publisher(
                    OccupancyGrid, topic(port.name, 'map'), LATCHED))
                self.map_pubs[-1].publish(grid)
        self.create_service(Trigger, '~/reset', self.on_reset)
        robots = ', '.join(p.name for p in self.ports) if self.scenario.fleet else 'one robot'
        self.get_logger().info(
            f'scenario {self.scenario.name} ({self.values["scenario"]}): {robots}, '
            f'{len(self.scenario.obstacles)} obstacles'
            f'{", a map" if self.scenario.map is not None else ""}; '
            + ('each goal on goal_pose starts a run' if self.per_goal else
               'one run to the scenario\'s goal' + ('s' if self.scenario.fleet else '')))
        period = 1.0 / self.values['publish_rate']
        self.timer = self.create_timer(0.005 if self.values['lockstep'] else period,
                                       self.on_timer)
        self.publish_state()

    @property
    def run(self):
        """Runs the first robot started (per goal)."""
        return self.ports[0].run

    def on_cmd_vel(self, port, msg):
        try:
            v, w = convert.twist_command(msg)
        except ValueError as exc:
            self.get_logger().warn(f'cmd_vel dropped: {exc}', throttle_duration_sec=2.0)
            return
        if not port.faults.command_lost():
            port.command, port.command_time = (v, w), self.world.t
        port.pending = True
        if self.values['lockstep'] and self.answered():
            self.step(self.values['lockstep_period'])     # at once: as fast as the planners

    def answered(self):
        """Lockstep: every robot that runs has sent a command since the last advance (with
        none running, per goal, any has)."""
        running = [p for p, b in zip(self.ports, self.world.bodies)
                   if b.status == 'running' and not p.released]
        if running:
            return all(p.pending for p in running)
        return self.per_goal and any(p.pending for p in self.ports)

    def on_goal(self, port, msg):
        """A goal starts a new run of the port's robot from where it is (per_goal_runs)."""
        if msg.header.frame_id != self.values['frame_id']:
            self.get_logger().warn(f'goal ignored: frame "{msg.header.frame_id}" is not '
                                   f'"{self.values["frame_id"]}"')
            return
        goal = (msg.pose.position.x, msg.pose.position.y)
        if not all(math.isfinite(g) for g in goal):
            return
        port.run += 1
        self.world.start_run(goal, port.index)
        self.get_logger().info(f'{self.who(port)}run {port.run}: to ({goal[0]:.2f}, '
                               f'{goal[1]:.2f}) at t = {self.world.t:.2f} s')
        self.publish_outcome()

    def who(self, port):
        return f'{port.name}: ' if port.name else ''

    def on_reset(self, request, response):
        self.world.reset()
        if self.per_goal:
            self.world.status = 'idle'
        for port in self.ports:
            port.clear()
            port.judged = None
        self.publish_state()
        response.success, response.message = True, f'{self.scenario.name} reset'
        return response

    def on_timer(self):
        if self.world.status != 'running' and not self.per_goal:
            return
        if self.values['lockstep']:
            waited = time.monotonic() - self.waiting_since
            if not self.answered() and waited < self.values['lockstep_timeout']:
                return
            self.step(self.values['lockstep_period'])
        else:
            self.step(1.0 / self.values['publish_rate'])

    def release(self, robot):
        """For an in-process harness that knows no command will come from robot
        ``robot``'s (name) planner (it stopped: reached, blocked): stop the robot and do
        not wait for it in lockstep (the others would wait lockstep_timeout a step)."""
        port = next(p for p in self.ports if p.name == robot)
        port.released, port.command = True, (0.0, 0.0)

    def stand_still_to_the_end(self):
        """Simulate the rest of the run at once with the robots stopped (moving obstacles
        may still hit them): for an in-process harness that knows no command will come."""
        if self.world.status == 'running':
            started = min(b.started for b in self.world.bodies if b.status == 'running')
            self.world.advance_all([(0.0, 0.0)] * len(self.ports), self.scenario.time_limit
                                   - (self.world.t - started))
            self.publish_state()

    def step(self, duration):
        """Advance ``duration`` [s] of simulated time under the commands in force; a command
        older than cmd_timeout (simulated time) is replaced by a stop."""
        commands = []
        for port in self.ports:
            fresh = port.command_time is not None and \
                self.world.t - port.command_time <= self.values['cmd_timeout']
            commands.append(port.command if fresh else (0.0, 0.0))
            port.pending = False
        self.world.advance_all(commands, duration, keep_going=self.per_goal)
        self.waiting_since = time.monotonic()
        self.publish_state()

    def publish_state(self):
        """Per robot odometry and obstacles, the other robots among them (through its
        injected faults) and scans; the clock and the outcome."""
        w, v = self.world, self.values
        stamp = convert.sec_to_stamp(w.t)
        m = len(self.scenario.obstacles)
        for port, body in zip(self.ports, w.bodies):
            x, y, yaw = port.faults.odometry(body.x, body.y, body.yaw)
            messages = [(port.odom_pub, convert.odometry(x, y, yaw, body.v, body.w,
                                                         v['frame_id'], v['child_frame_id'],
                                                         stamp))]
            if self.tracks_out:
                centers, radii = w.discs(port.index)
                ids = np.concatenate([np.arange(m), [m + j for j in range(len(self.ports))
                                                     if j != port.index]]).astype(int)
                centers, kept = port.faults.tracks(centers)
                messages.append((port.obstacle_pub, convert.circle_markers(
                    'obstacles', ids[kept], centers[kept], radii[kept], v['frame_id'], stamp)))
            if self.scan_out and w.t >= port.next_scan - 1e-9:
                scan, _ = w.scan(self.laser, LaserPose(), self.rng, port.index)
                port.next_scan = w.t + 1.0 / self.laser.rate
                messages.append((port.scan_pub, convert.scan_message(
                    scan, v['laser_frame'], 1.0 / self.laser.rate)))
            for batch in port.faults.send(w.t, messages):      # at once, or once delayed
                for pub, msg in batch:
                    pub.publish(msg)
        self.clock_pub.publish(Clock(clock=stamp))
        self.publish_outcome()

    def robot_outcome(self, port):
        """The outcome of a robot's current run (a dict)."""
        b = self.world.bodies[port.index]
        end = self.world.t if b.status in ('running', 'idle') else b.rows[-1][0]
        return {'run': port.run, 'status': b.status, 'time': round(end - b.started, 4),
                'path_length': round(b.path_length, 4),
                'min_clearance': None if not np.isfinite(b.min_clearance)
                else round(b.min_clearance, 4)}

    def outcome(self):
        """The run's outcome: the first robot's fields (the only one's, in a one-robot
        scenario) and, in a fleet, ``robots`` {name: its outcome} and the fleet's status
        and time (the last robot's)."""
        out = {'scenario': self.scenario.name, **self.robot_outcome(self.ports[0])}
        if self.scenario.fleet:
            robots = {p.name: self.robot_outcome(p) for p in self.ports}
            out.update(status=self.world.status, robots=robots,
                       time=max(r['time'] for r in robots.values()))
        return out

    def publish_outcome(self):
        self.outcome_pub.publish(String(data=json.dumps(self.outcome())))
        for port, body in zip(self.ports, self.world.bodies):
            if body.status in ('running', 'idle') or port.judged == port.run:
                continue
            port.judged = port.run
            o = self.robot_outcome(port)
            self.get_logger().info(f'{self.who(port)}run {port.run}: {o["status"]} after '
                                   f'{o["time"]:.2f} s, path {o["path_length"]:.2f} m')
            path = self.values['trajectory_file']
            if path:
                p = pathlib.Path(path)
                stem = p.stem + (f'__{port.name}' if port.name else '') + \
                    (f'_{port.run}' if self.per_goal else '')
                self.world.write_trajectory(str(p.with_name(stem + p.suffix)), port.index)


def laser_spec(v):
    """The simulated laser (core.perception.laser.LaserSpec) of the fake world's parameter
    values."""
    if v['scan_preset']:
        spec = PRESETS[v['scan_preset']]
    else:
        spec = LaserSpec(v['scan_rate'], math.radians(v['scan_fov']), v['scan_beams'],
                         v['scan_range_min'], v['scan_range_max'])
    return replace(spec, noise=v['scan_noise'], dropout=v['scan_dropout'])


def main(args=None):
    return spin_node(FakeWorldNode, 'fake_world.yaml', 'fake_world', args)
