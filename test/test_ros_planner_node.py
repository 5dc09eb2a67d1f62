"""The planner node's contract: parameters, stale input, frames, bounds, send_goal."""
import gc
import os
import pathlib
import signal
import subprocess
import sys
import threading

import numpy as np
import pytest
import yaml
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped, Twist, TwistStamped
from nav_msgs.msg import OccupancyGrid, Odometry, Path
from rclpy.exceptions import ParameterException
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import QoSDurabilityPolicy, QoSProfile
from ros_fixtures import planner_rig, ros_context, spin_until
from std_msgs.msg import String
from visualization_msgs.msg import MarkerArray

from spsoipf_ros.core.method.config import PARAMETERS
from spsoipf_ros.ros import cdr_writer, convert
from spsoipf_ros.ros.fake_world_node import FakeWorldNode
from spsoipf_ros.ros.goals import parse_status
from spsoipf_ros.ros.parameters import FAKE_WORLD_NODE, PLANNER_NODE, default_params_file
from spsoipf_ros.ros.planner_node import PlannerNode
from spsoipf_ros.ros.qos import STATUS
from spsoipf_ros.ros.send_goal import goal_message


class Probe:
    """A test node that publishes odometry and goals and records cmd_vel and status; with
    ``stamped``, cmd_vel is TwistStamped and ``stamped`` also keeps (stamp [s], v), the
    stamp being the planner's clock when it published."""

    def __init__(self, context, executor, stamped=False):
        self.node = Node('probe', context=context)
        executor.add_node(self.node)
        self.cmds, self.statuses, self.stamped = [], [], []
        self.odom = self.node.create_publisher(Odometry, 'odom', 10)
        self.goal = self.node.create_publisher(PoseStamped, 'goal_pose', 10)
        self.node.create_subscription(TwistStamped if stamped else Twist, 'cmd_vel',
                                      self.on_cmd, 10)
        self.node.create_subscription(
            String, 'spsoipf_planner/status',
            lambda m: self.statuses.append(parse_status(m.data)[0]), STATUS)

    def on_cmd(self, m):
        if isinstance(m, TwistStamped):
            self.stamped.append((convert.stamp_to_sec(m.header.stamp), m.twist.linear.x))
            m = m.twist
        self.cmds.append((m.linear.x, m.angular.z))

    def send_odom(self, x=0.0, y=0.0, yaw=0.0, frame='odom'):
        self.odom.publish(convert.odometry(x, y, yaw, 0.0, 0.0, frame, 'base_link',
                                           self.node.get_clock().now().to_msg()))

    def send_goal(self, x, y, frame='odom'):
        self.goal.publish(goal_message(x, y, 0.0, frame, self.node.get_clock().now().to_msg()))


@pytest.fixture
def rig():
    with planner_rig(Probe, lambda p: p.odom.get_subscription_count() > 0
                     and p.goal.get_subscription_count() > 0, odom_timeout=0.3) as rig:
        yield rig


def drive(executor, probe, predicate, timeout=5.0, odom=True):
    def step():
        if odom:
            probe.send_odom()
        return predicate()
    return spin_until(executor, step, timeout)


def test_moves_towards_goal_within_bounds_then_stale_odometry_stops(rig):
    planner, probe, executor = rig
    probe.send_odom()
    probe.send_goal(5.0, 0.0)
    assert drive(executor, probe, lambda: len(probe.cmds) > 5)
    assert 'navigating' in probe.statuses
    for v, w in probe.cmds:
        assert 0.0 <= v <= 0.8 and abs(w) <= 3.14159 / 6 + 1e-9
    assert any(v > 0 for v, _ in probe.cmds)
    assert spin_until(executor, lambda: 'stale_input' in probe.statuses
                      and probe.cmds[-1] == (0.0, 0.0), 3.0)
    n = len(probe.cmds)
    spin_until(executor, lambda: False, 0.5)
    assert len(probe.cmds) == n                                # one zero, then silence
    moving = next(i for i, (v, _) in enumerate(probe.cmds) if v > 0)
    assert probe.cmds[moving:].count((0.0, 0.0)) == 1         # (an idle zero may precede)


def test_what_lives_on_after_start_up_is_left_out_of_later_collections(rig):
    """The planner freezes what start-up made (modules, compiled kernels, ROS: a full
    collection of it took 50-180 ms, a stall in whichever tick it fell), so the oldest
    generation holds only what came since, and a tick still runs after a collection."""
    planner, probe, executor = rig
    frozen = gc.get_freeze_count()
    assert frozen > 50_000
    assert len(gc.get_objects(generation=2)) < frozen / 10
    gc.collect()
    probe.send_odom()
    probe.send_goal(5.0, 0.0)
    assert drive(executor, probe, lambda: len(probe.cmds) > 3)
    assert all(np.isfinite(c).all() for c in probe.cmds)


def test_after_an_odometry_gap_the_command_ramps_up_from_the_stop(rig):
    planner, probe, executor = rig
    probe.send_odom()
    probe.send_goal(5.0, 0.0)
    assert drive(executor, probe, lambda: len(probe.cmds) > 8 and probe.cmds[-1][0] > 0.5)
    assert spin_until(executor, lambda: probe.cmds[-1] == (0.0, 0.0), 3.0)    # stale input
    n = len(probe.cmds)
    assert drive(executor, probe, lambda: len(probe.cmds) > n)                 # resumed
    # from the stop, over at most two control periods (the ramp's longest step)
    step = planner.cfg.max_linear_acceleration * 2.0 / planner.values['control_frequency']
    assert probe.cmds[n][0] <= step + 1e-9, probe.cmds[n - 2:n + 2]


def test_diagnostics_report_at_the_control_rate_while_idle(rig):
    planner, probe, executor = rig
    seen = []
    probe.node.create_subscription(DiagnosticArray, '/diagnostics', lambda m: seen.extend(
        st.message for st in m.status), 10)
    spin_until(executor, lambda: False, 1.0)          # no goal, no odometry: idle
    assert len(seen) >= 5 and set(seen) == {'idle'}


def test_diagnostics_time_the_tick_to_the_command_and_the_views_after_it(rig):
    planner, probe, executor = rig
    times = []
    probe.node.create_subscription(DiagnosticArray, '/diagnostics', lambda m: times.extend(
        (float(v['tick_ms']), float(v['callback_ms'])) for v in (
            {kv.key: kv.value for kv in st.values} for st in m.status) if 'cost' in v), 10)
    probe.send_odom()
    probe.send_goal(5.0, 0.0)
    assert drive(executor, probe, lambda: len(times) > 6)
    assert all(0 < tick <= callback for tick, callback in times)
    assert any(tick < callback for tick, callback in times)    # the views come after


@pytest.mark.parametrize('hz', [5.0, 20.0, 30.0])
def test_commands_respect_the_acceleration_limit_over_the_real_period(hz):
    # a generous odom_timeout: on a loaded machine a stall of the probe's odometry would
    # stop the robot at once (a stale-input halt does not ramp), which is not tested here
    with planner_rig(lambda c, e: Probe(c, e, stamped=True),
                     lambda p: p.odom.get_subscription_count() > 0
                     and p.goal.get_subscription_count() > 0, odom_timeout=5.0,
                     control_frequency=hz, stamped=True) as (planner, probe, executor):
        stamped = probe.stamped             # (node clock at publication, v)
        probe.send_odom()
        probe.send_goal(5.0, 0.0)
        assert drive(executor, probe, lambda: len(stamped) > 2 * hz, 5.0)
    a_v = planner.cfg.max_linear_acceleration
    for (t0, v0), (t1, v1) in zip(stamped, stamped[1:]):
        assert abs(v1 - v0) <= a_v * (t1 - t0) + 1e-3, (hz, t1 - t0, v0, v1)
    assert max(v for _, v in stamped) > 0.3


def test_goal_in_another_frame_is_refused(rig):
    planner, probe, executor = rig
    probe.send_odom()
    probe.send_goal(5.0, 0.0, frame='map')
    assert drive(executor, probe, lambda: 'refused' in probe.statuses)
    drive(executor, probe, lambda: False, 1.0)
    assert planner.nav.goal is None and planner.status == 'idle'
    assert all(c == (0.0, 0.0) for c in probe.cmds)


def test_a_refused_goal_leaves_the_active_one_driving(rig):
    planner, probe, executor = rig
    probe.send_odom()
    probe.send_goal(5.0, 0.0)
    assert drive(executor, probe, lambda: len(probe.cmds) > 5 and probe.cmds[-1][0] > 0)
    probe.send_goal(-3.0, 2.0, frame='map')
    n = len(probe.cmds)
    assert drive(executor, probe, lambda: len(probe.cmds) > n + 5)
    assert list(planner.nav.goal) == [5.0, 0.0] and planner.status == 'navigating'
    assert all(v > 0 for v, _ in probe.cmds[n:])          # never stopped for it


def test_parameters_change_at_runtime_and_bad_ones_are_refused(rig):
    planner, probe, executor = rig
    ok = planner.set_parameters([Parameter('particles', value=16)])[0]
    assert ok.successful and planner.cfg.particles == 16
    for bad in ([Parameter('max_linear_velocity', value=-1.0)],
                [Parameter('min_linear_velocity', value=0.9)],
                [Parameter('cost_terms', value=['attraction', 'teleport'])],
                [Parameter('optimizer', value='annealing')],
                [Parameter('control_frequency', value=0.0)],
                [Parameter('max_linear_velocity', value=0.0)]):
        result = planner.set_parameters(bad)[0]
        assert not result.successful and result.reason
    assert planner.cfg.max_linear_velocity == 0.8 and planner.cfg.min_linear_velocity == 0.0
    assert planner.get_parameter('cost_terms').value == list(PARAMETERS['cost_terms'].default)
    ok = planner.set_parameters([Parameter('max_linear_velocity', value=0.4)])[0]
    assert ok.successful
    probe.send_odom()
    probe.send_goal(5.0, 0.0)
    assert drive(executor, probe, lambda: len(probe.cmds) > 20)
    assert max(v for v, _ in probe.cmds) <= 0.4 + 1e-12


def test_invalid_startup_parameters_are_refused():
    with ros_context() as (context, executor, domain):
        with pytest.raises(ValueError, match='min_linear_velocity'):
            PlannerNode(context=context, parameter_overrides=[
                Parameter('min_linear_velocity', value=0.5),
                Parameter('max_linear_velocity', value=0.3)])
        with pytest.raises(ParameterException, match='particles'):
            PlannerNode(context=context, parameter_overrides=[Parameter('particles', value=0)])


def test_config_files_cover_every_parameter_with_valid_values():
    planner = yaml.safe_load(open(default_params_file('planner.yaml')))
    values = planner['/**/spsoipf_planner']['ros__parameters']
    assert set(values) == set(PARAMETERS) | set(PLANNER_NODE)
    from spsoipf_ros.core.method.config import PlannerConfig
    PlannerConfig(**{k: values[k] for k in PARAMETERS})
    world = yaml.safe_load(open(default_params_file('fake_world.yaml')))
    assert set(world['/**/fake_world']['ros__parameters']) == set(FAKE_WORLD_NODE)


def test_example_parameter_files_start_a_planner():
    # each config/examples file loads onto the node (validated, ranges checked) and sets
    # what it says
    examples = sorted((pathlib.Path(default_params_file('planner.yaml')).parent
                       / 'examples').glob('*.yaml'))
    assert examples
    for path in examples:
        values = yaml.safe_load(path.read_text())['/**/spsoipf_planner']['ros__parameters']
        with ros_context() as (context, executor, _):
            planner = PlannerNode(context=context, parameter_overrides=[
                Parameter(k, value=v) for k, v in values.items()])
            assert all(planner.values[k] == v for k, v in values.items())
            assert planner.cfg.limits.v_max == values.get('max_linear_velocity', 0.8)
            planner.destroy_node()


def test_send_goal_wait_returns_zero_on_reachable_goal(tmp_path):
    scn = tmp_path / 'short.yaml'
    scn.write_text(yaml.safe_dump({'name': 'short', 'robot': {'start': [0, 0, 0],
                                                              'radius': 0.2},
                                   'goal': [9, 9], 'time_limit': 60}))
    with ros_context() as (context, executor, domain):
        world = FakeWorldNode(context=context, parameter_overrides=[
            Parameter('scenario', value=str(scn)), Parameter('lockstep', value=True)])
        planner = PlannerNode(context=context, parameter_overrides=[
            Parameter('use_sim_time', value=True)])
        executor.add_node(world)
        executor.add_node(planner)
        stop = threading.Event()
        spinner = threading.Thread(target=lambda: [executor.spin_once(timeout_sec=0.02)
                                                   for _ in iter(stop.is_set, True)])
        spinner.start()
        try:
            env = dict(os.environ, ROS_DOMAIN_ID=str(domain))
            done = subprocess.run([sys.executable, '-m', 'spsoipf_ros.ros.send_goal', '2.0',
                                   '0.5', '--wait', '--timeout', '60'], env=env, timeout=90,
                                  capture_output=True, text=True)
        finally:
            stop.set()
            spinner.join()
            world.destroy_node()
            planner.destroy_node()
        assert done.returncode == 0, done.stderr
        assert 'reached' in done.stderr


def test_send_goal_waits_for_the_answer_to_its_own_goal(rig):
    # a refused goal is answered at once ('refused', the active goal untouched); an
    # earlier 'blocked' left latched is not taken for the answer to a new goal
    from spsoipf_ros.ros.send_goal import GoalSender
    planner, probe, executor = rig
    probe.send_odom()
    assert spin_until(executor, lambda: planner.odom_frame == 'odom')
    planner.set_status('blocked')
    sender = GoalSender(probe.node)
    assert sender.send(executor, 5.0, 0.0, frame='map')
    assert sender.wait(executor, 30.0) == 'refused'
    assert planner.nav.goal is None and planner.status == 'blocked'
    assert sender.send(executor, 5.0, 0.0)
    assert sender.wait(executor, 1.5) is None        # no odometry since: no answer yet
    assert planner.status == 'stale_input' and list(planner.nav.goal) == [5.0, 0.0]


def test_external_plan_and_map_are_taken_bad_ones_dropped(rig):
    planner, probe, executor = rig
    plan_pub = probe.node.create_publisher(Path, 'plan', 10)
    map_pub = probe.node.create_publisher(
        OccupancyGrid, 'map', QoSProfile(depth=1, durability=QoSDurabilityPolicy.TRANSIENT_LOCAL))
    assert spin_until(executor, lambda: plan_pub.get_subscription_count() > 0
                      and map_pub.get_subscription_count() > 0)
    stamp = probe.node.get_clock().now().to_msg()
    bad = convert.occupancy_grid([[True]], 0.1, (0, 0), 'odom', stamp)
    bad.data = [100, 100]
    map_pub.publish(bad)
    drive(executor, probe, lambda: False, 0.3)
    assert planner.map_field is None                          # dropped, with a warning
    map_pub.publish(convert.occupancy_grid([[True, True]], 0.1, (2.0, 2.0), 'odom', stamp))
    assert drive(executor, probe, lambda: planner.map_field is not None)
    probe.send_odom()
    plan_pub.publish(cdr_writer.path(np.array([[0.0, 0.0], [1.0, 1.0], [3.0, 0.0]]), 'odom',
                                     (stamp.sec, stamp.nanosec)))
    assert drive(executor, probe, lambda: len(probe.cmds) > 3)
    assert planner.nav.goal.tolist() == [3.0, 0.0] and planner.status == 'navigating'
    assert planner.nav.external is not None


def test_under_load_only_the_nearest_tracks_are_updated(rig):
    planner, probe, executor = rig
    planner.set_parameters([Parameter('max_tracks', value=10)])
    pub = probe.node.create_publisher(MarkerArray, 'obstacles', 10)
    assert spin_until(executor, lambda: pub.get_subscription_count() > 0)
    centers = [(3.0 + i, 0.0) for i in range(50)]        # 3 m .. 52 m from the robot
    assert drive(executor, probe, lambda: planner.state is not None)
    pub.publish(convert.circle_markers('load', range(50), centers, [0.2] * 50, 'odom',
                                       probe.node.get_clock().now().to_msg()))
    assert drive(executor, probe, lambda: len(planner.tracks) > 0)
    held = planner.tracks.tracks(planner.now())
    assert len(held) == 10 and held.centers[:, 0].max() == pytest.approx(12.0)


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM])
def test_stopping_the_planner_leaves_the_robot_standing(sig):
    with ros_context() as (context, executor, domain):
        probe = Probe(context, executor)
        env = dict(os.environ, ROS_DOMAIN_ID=str(domain))
        proc = subprocess.Popen([sys.executable, '-c', 'import sys; from spsoipf_ros.ros.'
                                 'planner_node import main; sys.exit(main())'], env=env,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                start_new_session=True)
        try:
            assert spin_until(executor, lambda: probe.goal.get_subscription_count() > 0, 20)
            probe.send_odom()
            probe.send_goal(5.0, 0.0)
            assert drive(executor, probe, lambda: probe.cmds and probe.cmds[-1][0] > 0.1, 10)
            os.killpg(proc.pid, sig)        # to the process group, as a terminal's Ctrl-C
            assert drive(executor, probe, lambda: probe.cmds[-1] == (0.0, 0.0)
                         and proc.poll() is not None, 10)
        finally:
            proc.kill()
            out = proc.communicate(timeout=10)
        assert proc.returncode == 0, out
        assert probe.cmds[-1] == (0.0, 0.0)
        assert 'Traceback' not in out[1] and 'KeyboardInterrupt' not in out[1], out[1]


def test_a_slow_guidance_search_does_not_hold_the_control_loop():
    # the injected search takes 0.6 s: meanwhile the node keeps publishing commands
    # (towards the goal itself), then adopts the path; stopping the node joins the worker
    import guidance_doubles
    with planner_rig(Probe, lambda p: p.odom.get_subscription_count() > 0
                     and p.goal.get_subscription_count() > 0,
                     node_kwargs={'guidance_search': guidance_doubles.slow_search}) as rig:
        planner, probe, executor = rig
        probe.send_odom()
        probe.send_goal(5.0, 0.0)
        assert drive(executor, probe, lambda: planner.nav.guidance.path is not None, 10.0)
        before = len(probe.cmds)
        assert before >= 5 and max(v for v, _ in probe.cmds) > 0
        assert planner.nav.guidance.path[-1].tolist() == [5.0, 0.0]
        assert drive(executor, probe, lambda: len(probe.cmds) > before + 3)
    assert not planner.worker._proc.is_alive()


def test_fake_world_runs_on_after_an_outcome_and_each_goal_is_a_run(tmp_path):
    # driven by hand: no run (and no timeout) before a goal; the first goal's run succeeds
    # and its outcome stays latched while odometry and the clock go on; a second goal is a
    # second run, with its own outcome and trajectory file
    scn = tmp_path / 'open.yaml'
    scn.write_text(yaml.safe_dump({'name': 'open', 'robot': {'start': [0, 0, 0], 'radius': 0.2},
                                   'goal': [9, 9], 'time_limit': 3.0}))
    outcomes = []
    with ros_context() as (context, executor, _):
        world = FakeWorldNode(context=context, parameter_overrides=[
            Parameter('scenario', value=str(scn)),
            Parameter('trajectory_file', value=str(tmp_path / 'run.csv'))])
        planner = PlannerNode(context=context, parameter_overrides=[
            Parameter('use_sim_time', value=True)])
        probe = Node('probe', context=context)
        for n in (world, planner, probe):
            executor.add_node(n)
        probe.create_subscription(String, 'fake_world/outcome', lambda m: outcomes.append(
            yaml.safe_load(m.data)), QoSProfile(depth=10,
                                                durability=QoSDurabilityPolicy.TRANSIENT_LOCAL))
        from spsoipf_ros.ros.send_goal import GoalSender
        sender = GoalSender(probe)
        assert spin_until(executor, lambda: world.world.t > 3.5, 20.0)  # past time_limit
        assert world.world.status == 'idle'
        try:
            for run, goal in ((1, (1.0, 0.0)), (2, (2.0, 0.0))):
                assert sender.send(executor, *goal)
                assert sender.wait(executor, 30.0) == 'reached'
                assert spin_until(executor, lambda: outcomes and outcomes[-1]['run'] == run
                                  and outcomes[-1]['status'] == 'success', 10.0)
                t = world.world.t
                assert spin_until(executor, lambda: world.world.t > t + 0.5, 20.0)
                assert world.world.status == 'success' and outcomes[-1]['run'] == run
                assert (tmp_path / f'run_{run}.csv').exists()
        finally:
            for n in (world, planner, probe):
                n.destroy_node()
    assert outcomes[-1]['time'] < 3.0 < world.world.t     # counted from its goal


def test_delayed_odometry_is_carried_to_now_by_the_commands_sent(rig):
    # odometry stamped 0.3 s ago while the robot has been commanded 0.8 m/s: the tick
    # plans from 0.24 m further on; fresh odometry is taken as it is
    planner, probe, executor = rig
    now = planner.now()
    planner.sent.extend([(now - 0.5, 0.8, 0.0), (now - 0.2, 0.8, 0.0)])
    msg = convert.odometry(1.0, 0.0, 0.0, 0.8, 0.0, 'odom', 'base_link',
                           convert.sec_to_stamp(now - 0.3))
    planner.on_odometry(msg)
    state = planner.current_state(now)
    assert state.x == pytest.approx(1.24) and state.v == 0.8
    planner.on_odometry(convert.odometry(1.0, 0.0, 0.0, 0.8, 0.0, 'odom', 'base_link',
                                         convert.sec_to_stamp(now)))
    assert planner.current_state(now).x == 1.0
