"""The ``spsoipf_planner`` node: odometry, goal, obstacle tracks and laser scans in; one
SPSO-IPF epoch per control tick; a clamped ``cmd_vel`` out. Plumbing only: convert, cache,
call, publish."""
import gc
import time
from collections import deque

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import Twist, TwistStamped
from nav_msgs.msg import OccupancyGrid, Odometry, Path
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.qos import qos_profile_sensor_data
from sensor_msgs.msg import LaserScan
from std_msgs.msg import Header, String
from trajectory_msgs.msg import MultiDOFJointTrajectory
from visualization_msgs.msg import MarkerArray

from spsoipf_ros.core.guidance.map_field import MapField, combine
from spsoipf_ros.core.guidance.replan import search
from spsoipf_ros.core.method.config import PARAMETERS, PlannerConfig
from spsoipf_ros.core.perception.pipeline import Perception, perceived
from spsoipf_ros.core.perception.pose_history import PoseHistory
from spsoipf_ros.core.perception.tracking import TrackTable
from spsoipf_ros.core.pilot.inputs import carried, nearest
from spsoipf_ros.core.pilot.intents import IntentBoard
from spsoipf_ros.core.pilot.navigator import Navigator
from spsoipf_ros.core.pilot.warm import warm_up
from spsoipf_ros.core.pilot.worker import GuidanceWorker
from spsoipf_ros.ros import cdr_writer, convert
from spsoipf_ros.ros.entry import spin_node
from spsoipf_ros.ros.goals import goal_id, status_text, subscribe_goals
from spsoipf_ros.ros.parameters import PLANNER_NODE, declare, validator
from spsoipf_ros.ros.qos import LATCHED, STATUS

STATUSES = ('idle', 'navigating', 'reached', 'stale_input', 'blocked')
PERCEPTION_PARAMETERS = tuple(k for k in PLANNER_NODE if k.startswith((
    'laser_', 'scan_', 'local_map'))) + ('max_circle_diameter', 'leg_merge_distance',
                                         'track_timeout')
"""What the laser perception is built from (a change rebuilds it, forgetting its tracks)."""
LOCAL_MAP_PERIOD = 0.5
"""Least time [s] between two publications of ``~/local_map`` (for RViz)."""
SENT_KEPT = 200
"""Commands kept for carrying delayed odometry to now (20 s at 10 Hz, 6.7 s at 30 Hz)."""
DIAGNOSTIC_NAME = '{}: control loop'
"""Name of the planner's status on /diagnostics, of its fully qualified node name (the
planners of a fleet share the topic)."""
VIEWS_PERIOD = 0.2
"""Least time [s] between two publications of ``~/plan`` and ``~/swarm`` (for RViz)."""
SWARM_COLOR = (0.1, 0.4, 1.0, 0.9)
"""RGBA of the swarm's rollout end points on ``~/swarm``."""
WORKER_START = 10.0
"""Longest wait [s] at start for the guidance worker to be up and warm (about a second)."""
SHUTDOWN_ACK = 2.0
"""Longest wait [s] on shutdown for the zero command to be acknowledged by its subscribers."""


class PlannerNode(Node):
    """guidance_search: the search the guidance worker runs (core.guidance.replan.search; a test
    double in tests); other keyword arguments go to rclpy's Node."""

    def __init__(self, guidance_search=search, **kwargs):
        super().__init__('spsoipf_planner', **kwargs)
        self.values = {**declare(self, PARAMETERS), **declare(self, PLANNER_NODE)}
        problems = validator(self.values, PLANNER_NODE)(
            [rclpy.parameter.Parameter(k, value=v) for k, v in self.values.items()])
        if not problems.successful:
            raise ValueError(f'invalid parameters: {problems.reason}')
        self.add_on_set_parameters_callback(validator(self.values, PLANNER_NODE))
        self.add_post_set_parameters_callback(self.on_parameters_set)

        self.state = None            # RobotState from the newest good odometry
        self.odom_frame = None
        self.odom_received = None    # node-clock time [s] of that odometry
        self.goal_frame = None
        self.goal_id = None          # the stamp of the goal taken last (ros.goals.goal_id)
        self.status = None
        self.status_sent = None      # the ~/status text published last
        self.stopped = False         # a zero command has been sent since the last motion
        self.last_tick = None
        self.poses = PoseHistory()   # odometry by its stamps, to place scans
        self.command_sent = None     # node-clock time [s] the last command went out
        self.commanded = 0.0         # perf_counter time [s] it was published
        self.sent = deque(maxlen=SENT_KEPT)   # (node-clock time [s], v, w) of each command
        self.odom_stamp = None       # stamp [s] of the newest odometry
        self.scans = 0               # scans taken
        self.scan_ms = 0.0           # the last scan's callback time [ms]
        self.local_map_sent = -float('inf')
        self.views_sent = -float('inf')     # node-clock time [s] of the last ~/plan, ~/swarm
        self.guidance_sent = None           # the guidance path last published

        self.cmd_pub = self.create_publisher(
            TwistStamped if self.values['stamped'] else Twist, 'cmd_vel', 10)
        self.plan_pub = self.create_publisher(Path, '~/plan', 1)
        self.swarm_pub = self.create_publisher(MarkerArray, '~/swarm', 1)
        self.guide_pub = self.create_publisher(Path, '~/guidance', 1)
        self.status_pub = self.create_publisher(String, '~/status', STATUS)
        self.tracks_pub = self.create_publisher(MarkerArray, '~/tracks', 1)
        self.local_map_pub = self.create_publisher(OccupancyGrid, '~/local_map', 1)
        self.diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self.create_subscription(Odometry, 'odom', self.on_odometry, qos_profile_sensor_data)
        subscribe_goals(self, 'goal_pose', self.on_goal)
        self.create_subscription(MarkerArray, 'obstacles', self.on_obstacles,
                                 qos_profile_sensor_data, raw=True)   # read as CDR
        self.create_subscription(OccupancyGrid, 'map', self.on_map, LATCHED)
        self.create_subscription(Path, 'plan', self.on_plan, 10)
        self.create_subscription(LaserScan, 'scan', self.on_scan, qos_profile_sensor_data)
        self.intents_pub, self.intents_used = None, 0
        if self.values['share_intents']:
            self.intents_pub = self.create_publisher(
                MultiDOFJointTrajectory, self.values['intents_topic'], 10)
            self.create_subscription(MultiDOFJointTrajectory, self.values['intents_topic'],
                                     self.on_intent, 10)
        self.map_field = self.map_frame = None
        self.worker = GuidanceWorker(guidance_search, self.get_logger().error) \
            if self.values['guidance_in_background'] else None
        self.configure()
        warm_up(self.cfg)             # compile (or load) the core's kernels now, not in a tick
        Perception.warm_up()          # and the laser's, not at the first scan
        gc.collect()                  # and leave what lives on (modules, kernels, ROS) out of
        gc.freeze()                   # every later collection: a full one took 50-180 ms
        if self.worker is not None and not self.worker.wait_ready(WORKER_START):
            self.get_logger().warn(f'guidance worker not up after {WORKER_START} s: the first '
                                   'goals may be planned without guidance for a while')
        self.set_status('idle')

    # -- configuration ---------------------------------------------------------------
    def configure(self, changed=None):
        """Build what depends on the parameters; ``changed`` (names) limits the rebuild to
        what those affect, so a weight change keeps the tracks, the random stream and the
        timer. None rebuilds everything."""
        v = self.values

        def touched(*names):
            return changed is None or not changed.isdisjoint(names)
        self.cfg = PlannerConfig(**{k: v[k] for k in PARAMETERS})
        if touched('track_timeout', 'track_velocity_smoothing', 'static_speed',
                   'track_velocity_window', 'track_settle_time'):
            self.tracks = TrackTable(v['track_timeout'], v['track_velocity_smoothing'],
                                     v['static_speed'], v['track_velocity_window'],
                                     settle_time=v['track_settle_time'])
        if touched(*PERCEPTION_PARAMETERS):
            self.perception = Perception.from_parameters(v)
        if touched('seed'):
            goal = getattr(self, 'nav', None) and self.nav.goal
            self.nav = Navigator(self.cfg, np.random.default_rng(v['seed']), self.worker)
            self.nav.goal = goal
        self.nav.reconfigure(self.cfg)
        if touched('robot_id', 'intent_timeout', 'intent_gate', 'fleet_priority'):
            self.robot_id = v['robot_id'] or self.get_namespace().strip('/').replace('/', '_') \
                or self.get_name()
            self.board = IntentBoard.of(self.robot_id, self.cfg)
        if touched('control_frequency'):
            if getattr(self, 'timer', None) is not None:
                self.destroy_timer(self.timer)
            self.timer = self.create_timer(self.period, self.on_tick)

    def on_parameters_set(self, params):
        for p in params:
            self.values[p.name] = p.value
        for p in params:
            if p.name in ('stamped', 'guidance_in_background'):
                self.get_logger().warn(f'{p.name} takes effect at the next start')
        self.configure({p.name for p in params})
        self.get_logger().info('parameters set: ' + ', '.join(
            f'{p.name}={p.value}' for p in params))

    # -- inputs ----------------------------------------------------------------------
    @property
    def period(self):
        """The control period [s], 1 / control_frequency."""
        return 1.0 / self.values['control_frequency']

    def now(self):
        return self.get_clock().now().nanoseconds * 1e-9

    def converted(self, what, conversion, *args):
        """``conversion(*args)`` (a ros.convert function), or None, with a warning that
        ``what`` was dropped and why (the message named the field that was wrong)."""
        try:
            return conversion(*args)
        except ValueError as exc:
            self.get_logger().warn(f'{what} dropped: {exc}', throttle_duration_sec=2.0)
            return None

    def on_odometry(self, msg):
        got = self.converted('odometry', convert.odometry_to_state, msg)
        if got is None:
            return
        state, _, frame = got
        self.state, self.odom_frame, self.odom_received = state, frame, self.now()
        stamp = convert.stamp_to_sec(msg.header.stamp) or self.odom_received
        self.odom_stamp = stamp
        self.poses.add(stamp, state.x, state.y, state.yaw, state.v, state.w)

    def on_goal(self, msg):
        asked = goal_id(msg.header.stamp)
        try:
            goal, _, frame = convert.goal_from_pose(msg)
        except ValueError as exc:
            return self.refuse(str(exc), asked)
        if not frame:
            return self.refuse('it has no header.frame_id', asked)
        if self.odom_frame is not None and frame != self.odom_frame:
            return self.refuse(f'its frame "{frame}" is not the odometry frame '
                               f'"{self.odom_frame}" (no tf here)', asked)
        self.nav.set_goal(goal)
        self.goal_frame, self.goal_id = frame, asked
        now = self.now()
        if self.state is not None and now - self.odom_received <= self.values['odom_timeout']:
            _, still, walls = self.perceived(now)
            self.nav.plan_ahead(now, self.current_state(now).position, still, walls)
        self.stopped = False
        self.get_logger().info(f'new goal ({goal[0]:.2f}, {goal[1]:.2f}) in {frame}')
        self.set_status('navigating', force=True)       # the answer to this goal

    def refuse(self, reason, asked):
        """The goal ``asked`` (its id) refused: say why, answer ``refused`` for it on
        ~/status, then the status in force again (the current goal, if any, stands)."""
        stands = '; the current goal stands' if self.nav.goal is not None else ''
        self.get_logger().error(f'goal refused: {reason}{stands}')
        self.status_pub.publish(String(data=status_text('refused', asked)))
        self.set_status(self.status, force=True)

    def on_obstacles(self, raw):
        now = self.now()
        got = self.converted('obstacles', convert.marker_updates, raw, now)
        if got is None:
            return
        u, problems = got
        for p in problems:
            self.get_logger().warn(f'track dropped: {p}', throttle_duration_sec=2.0)
        if u.clear:
            self.tracks.clear()
        self.tracks.remove(u.deleted)
        keep = nearest(u.positions, None if self.state is None else self.state.position,
                       self.values['max_tracks'])
        stamps = u.stamps[keep]
        skewed = np.abs(stamps - now) > self.tracks.timeout       # clock skew: trust receipt
        self.tracks.update_many([u.keys[i] for i in keep], u.positions[keep],
                                u.radii[keep], np.where(skewed, now, stamps))

    def on_intent(self, msg):
        """A peer's intent (or this robot's own, which the board ignores)."""
        got = self.converted('intent', convert.intent_from_message, msg)
        if got is None:
            return
        intent, frame = got
        if self.odom_frame is not None and frame != self.odom_frame:
            self.get_logger().warn(f'intent of {intent.robot} dropped: its frame "{frame}" is '
                                   f'not the odometry frame "{self.odom_frame}" (no tf here)',
                                   throttle_duration_sec=10.0)
            return
        self.board.add(intent)

    def on_scan(self, msg):
        """A laser scan, placed with the robot's pose at its stamp, into the perception
        (``scan_ms`` on /diagnostics: the last one's time to here [ms])."""
        t0, now = time.perf_counter(), self.now()
        got = self.converted('scan', convert.scan_from_message, msg)
        if got is None:
            return
        scan = got
        age = self.values['scan_max_age']
        if abs(scan.stamp - now) > age:
            self.get_logger().warn(f'scan dropped: its stamp {scan.stamp:.3f} s is '
                                   f'{scan.stamp - now:+.3f} s from the clock (more than '
                                   f'scan_max_age {age} s)', throttle_duration_sec=2.0)
            return
        pose = self.poses.at(scan.stamp)
        if pose is None:
            self.get_logger().warn(f'scan dropped: no odometry at its stamp {scan.stamp:.3f} s',
                                   throttle_duration_sec=2.0)
            return
        self.perception.process(scan, pose)
        self.perception.walls()             # the grid's field built here, not in the tick
        self.scans += 1
        self.scan_ms = (time.perf_counter() - t0) * 1e3
        if self.odom_frame is None:
            return
        tracks = self.perception.tracker.tracks(now, confirmed_only=True)
        self.tracks_pub.publish(convert.track_markers(
            self.perception.tracker.track_ids(now, confirmed_only=True), tracks.centers,
            tracks.radii, np.where(tracks.observed[:, None], tracks.velocities, np.nan),
            self.odom_frame, msg.header.stamp))
        grid = self.perception.map
        if now - self.local_map_sent >= LOCAL_MAP_PERIOD and grid.origin is not None:
            self.local_map_sent = now
            self.local_map_pub.publish(convert.occupancy_grid(
                grid.occupancy(), grid.cfg.resolution, grid.origin, self.odom_frame,
                msg.header.stamp, unknown=grid.logodds == 0))

    def on_plan(self, msg):
        got = self.converted('plan', convert.path_points, msg)
        if got is None:
            return
        points, frame = got
        if not frame:
            self.get_logger().error('plan refused: it has no header.frame_id')
            return
        new_goal = self.nav.goal is None or np.hypot(*(points[-1] - self.nav.goal)) > 1e-6
        self.nav.set_external_path(points, self.now())
        self.goal_frame = frame
        self.stopped = False
        if new_goal:
            self.goal_id = goal_id(msg.header.stamp)
            self.get_logger().info(f'following an external plan of {len(points)} poses to '
                                   f'({points[-1][0]:.2f}, {points[-1][1]:.2f}) in {frame}')

    def on_map(self, msg):
        try:
            occupied, res, origin, frame = convert.map_from_occupancy(msg)
            field = MapField(occupied, res, origin)
        except ValueError as exc:
            self.get_logger().warn(f'map dropped: {exc}')
            return
        self.map_field, self.map_frame = field, frame
        self.get_logger().info(f'map {occupied.shape[1]} x {occupied.shape[0]} cells of '
                               f'{res} m in {frame}, {int(occupied.sum())} occupied')

    def walls(self):
        """The map, if it is in the odometry frame (there is no tf here)."""
        if self.map_field is None:
            return None
        if self.map_frame != self.odom_frame:
            self.get_logger().warn(f'map ignored: its frame "{self.map_frame}" is not the '
                                   f'odometry frame "{self.odom_frame}"',
                                   throttle_duration_sec=10.0)
            return None
        return self.map_field

    # -- control loop ----------------------------------------------------------------
    def on_tick(self):
        """One control tick; /diagnostics reports it whatever the state (idle, stale input,
        blocked), as ROS diagnostics do: its time to the command (``tick_ms``; the whole
        tick when it sent none) and the whole callback's, the views and intents published
        after the command included (``callback_ms``)."""
        t0 = self.commanded = time.perf_counter()
        now = self.now()
        until = self.timer.time_until_next_call()      # rcl already moved the schedule on
        late = 0.0 if until is None else \
            max(0.0, self.period - until * 1e-9)
        decision = self._tick(now)
        done = time.perf_counter()
        to_command = self.commanded if self.commanded > t0 else done
        self.publish_diagnostics(now, (to_command - t0) * 1e3, decision, late * 1e3,
                                 (done - t0) * 1e3)

    def _tick(self, now):
        """The tick's work; returns the Decision when it planned, else None."""
        if self.last_tick is not None and now < self.last_tick:
            self.get_logger().warn(f'time jumped back ({self.last_tick:.2f} -> {now:.2f} s): '
                                   'resetting timers and track estimates')
            self.tracks.clear()
            self.perception.clear()
            self.poses.clear()
            self.sent.clear()
            self.nav.reset()
            self.state = self.odom_received = None      # odometry of the old timeline
        self.last_tick = now
        if self.nav.goal is None:
            return self.halt('idle' if self.status not in ('reached', 'blocked')
                             else self.status)
        if self.state is None or now - self.odom_received > self.values['odom_timeout']:
            return self.halt('stale_input', 'no fresh odometry')
        if self.goal_frame != self.odom_frame:      # taken before odometry named its frame
            self.nav.goal = None
            self.halt('idle')
            return self.refuse(f'its frame "{self.goal_frame}" is not the odometry frame '
                               f'"{self.odom_frame}" (no tf here)', self.goal_id)
        nominal = self.period
        period = nominal if self.command_sent is None else \
            min(max(now - self.command_sent, 0.0), 2.0 * nominal)
        state = self.current_state(now)
        tracks, still, walls = self.perceived(now)
        if self.intents_pub is not None:
            tracks, matched = self.board.apply(tracks, now, self.nav.goal, self.cfg.robot_radius)
            self.intents_used = len(matched)
        decision = self.nav.tick(now, state, tracks, still, walls, period, nominal)
        if decision.status != 'navigating':
            if decision.reason:
                self.get_logger().error(f'{decision.status}: {decision.reason}; goal dropped')
            self.nav.goal = None
            return self.halt(decision.status)
        self.publish_command(decision.command)
        self.set_status('navigating')
        self.publish_views(decision, now)
        if self.intents_pub is not None and decision.step is not None \
                and self.intents_pub.get_subscription_count() > 1:    # a peer, not only us
            self.intents_pub.publish(convert.intent_message(
                self.robot_id, np.vstack([[state.x, state.y, state.yaw], decision.step.path]),
                np.concatenate([[0.0], decision.step.times]), self.odom_frame,
                convert.sec_to_stamp(now)))
        return decision

    def perceived(self, now):
        """(obstacles, those standing still: core.base.types.Tracks, the walls: a MapField or
        None) at now [s], from the track table, the laser and the map."""
        self.tracks.expire(now)
        tracks, still = perceived(now, self.tracks, self.perception, self.cfg.static_time)
        return tracks, still, combine(self.walls(), self.perception.walls())

    def destroy_node(self):
        if self.worker is not None:
            self.worker.close()
        return super().destroy_node()

    def on_shutdown(self):
        """The node is stopping: leave the robot standing, not at its last command; waits
        (at most SHUTDOWN_ACK) until every subscriber has the zero, as the context going
        down after it could otherwise drop it under load."""
        self.publish_command(np.zeros(2))
        acked = self.cmd_pub.wait_for_all_acked(Duration(seconds=SHUTDOWN_ACK))
        self.get_logger().info('shutting down: zero velocity published'
                               + ('' if acked else ' (not acknowledged by every subscriber)'))

    def halt(self, status, reason=None):
        if not self.stopped:
            self.publish_command(np.zeros(2))
            self.stopped = True
            if reason:
                self.get_logger().warn(f'stopping: {reason}', throttle_duration_sec=5.0)
        self.set_status(status)

    def current_state(self, now):
        """The robot now [s]: the newest odometry carried to now (core.pilot.inputs)."""
        return carried(self.state, self.odom_stamp, now, self.sent, self.values['odom_timeout'])

    def publish_command(self, command):
        """Publish ``command`` (v, w) clamped to the limits; it becomes the command the next
        tick ramps from, whichever path published it (plan, stop, halt, shutdown)."""
        command = self.cfg.limits.clamp(np.asarray(command, dtype=float))
        self.nav.command = command
        self.command_sent = self.now()
        self.sent.append((self.command_sent, float(command[0]), float(command[1])))
        if np.any(command != 0):
            self.stopped = False
        stamped = self.values['stamped']
        self.cmd_pub.publish(convert.twist(
            command, stamped, convert.sec_to_stamp(self.command_sent) if stamped else None,
            'base_link'))
        self.commanded = time.perf_counter()             # a tick's time runs to here

    def set_status(self, status, force=False):
        """Publish ``status``, for the goal taken last, on ~/status (ros.goals) when it
        changes (or when ``force``d: the answer to a goal)."""
        self.status = status
        text = status_text(status, self.goal_id)
        if force or text != self.status_sent:
            self.status_sent = text
            self.status_pub.publish(String(data=text))

    def publish_views(self, decision, now):
        """The plan and the swarm at most every VIEWS_PERIOD, the guidance path when it
        changed, serialized straight to CDR (ros.cdr_writer)."""
        if not self.values['publish_swarm'] or (0 <= now - self.views_sent < VIEWS_PERIOD):
            return
        self.views_sent = now
        stamp = convert.sec_to_stamp(now)
        stamp = stamp.sec, stamp.nanosec
        step = decision.step
        if step is not None:
            self.plan_pub.publish(cdr_writer.path(step.path, self.odom_frame, stamp))
            self.swarm_pub.publish(cdr_writer.point_markers('swarm', step.ends, self.odom_frame,
                                                            stamp, SWARM_COLOR, 0.05))
        path = self.nav.guidance.path
        if path is not None and path is not self.guidance_sent:
            self.guidance_sent = path
            self.guide_pub.publish(cdr_writer.path(path, self.odom_frame, stamp))

    def publish_diagnostics(self, now, tick_ms, decision, late_ms, callback_ms):
        """/diagnostics for a tick: its time to the command, how late it started against
        the timer's schedule (node clock), the whole callback's time, status, inputs held
        and, when it planned, the command, its cost and the planner's scalars."""
        stamp = convert.sec_to_stamp(now)
        info = {'tick_ms': f'{tick_ms:.3f}', 'tick_late_ms': f'{late_ms:.3f}',
                'callback_ms': f'{callback_ms:.3f}',
                'tracks': str(len(self.tracks)),
                'laser_tracks': str(len(self.perception.tracker)), 'scans': str(self.scans),
                'scan_ms': f'{self.scan_ms:.3f}',
                'intents_used': str(self.intents_used)}
        if decision is not None:
            info.update(mode=decision.mode, v=f'{decision.command[0]:.3f}',
                        w=f'{decision.command[1]:.3f}')
            if decision.step is not None:
                info.update(cost=f'{decision.step.cost:.4g}',
                            **{k: str(v) for k, v in decision.step.info.items()})
            info.update({k: str(v) for k, v in decision.info.items()})
        level = DiagnosticStatus.WARN if self.status in ('stale_input', 'blocked') \
            else DiagnosticStatus.OK
        st = DiagnosticStatus(level=level, name=DIAGNOSTIC_NAME.format(
                                  self.get_fully_qualified_name()),
                              message=self.status, hardware_id='spsoipf_planner',
                              values=[KeyValue(key=k, value=v) for k, v in info.items()])
        self.diag_pub.publish(DiagnosticArray(header=Header(stamp=stamp),
                                              status=[st]))


def main(args=None):
    return spin_node(PlannerNode, 'planner.yaml', 'planner', args)
