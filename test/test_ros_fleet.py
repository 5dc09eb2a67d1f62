"""Fleets through ROS: planners in namespaces, the fake world's per-robot topics, intents
on the wire, a refereed head-on swap of two planner nodes, send_goal --ns."""
import json
import os
import subprocess
import sys
import time

import numpy as np
import yaml
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from rclpy.node import Node
from rclpy.parameter import Parameter
from referee import referee
from ros_fixtures import next_domain, ros_context, spin_until
from std_msgs.msg import String
from trajectory_msgs.msg import MultiDOFJointTrajectory
from visualization_msgs.msg import MarkerArray

from spsoipf_ros.ros import convert
from spsoipf_ros.ros.fake_world_node import FakeWorldNode
from spsoipf_ros.ros.goals import goal_id, status_text, subscribe_goals
from spsoipf_ros.ros.planner_node import PlannerNode
from spsoipf_ros.ros.qos import STATUS
from spsoipf_ros.tools.run_fleet import run


def names(node):
    return {n for n, _ in node.get_topic_names_and_types()}


def test_a_planner_in_a_namespace_keeps_its_topics_there(tmp_path):
    params = tmp_path / 'p.yaml'      # a file keyed the way ours are applies in a namespace
    params.write_text(yaml.safe_dump({'/**/spsoipf_planner': {'ros__parameters': {
        'particles': 19}}}))
    import rclpy
    from rclpy.context import Context
    context = Context()
    rclpy.init(context=context, domain_id=next_domain(),
               args=['planner', '--ros-args', '--params-file', str(params)])
    try:
        planner = PlannerNode(context=context, namespace='/r0', parameter_overrides=[
            Parameter('guidance_in_background', value=False)])
        assert planner.get_parameter('particles').value == 19
        pubs = {n for n, _ in planner.get_publisher_names_and_types_by_node(
            'spsoipf_planner', '/r0')}
        subs = {n for n, _ in planner.get_subscriber_names_and_types_by_node(
            'spsoipf_planner', '/r0')}
        assert {'/r0/cmd_vel', '/r0/spsoipf_planner/status', '/r0/spsoipf_planner/plan',
                '/fleet/intents', '/diagnostics'} <= pubs
        assert {'/r0/odom', '/r0/goal_pose', '/r0/obstacles', '/r0/scan', '/r0/map',
                '/r0/plan', '/fleet/intents'} <= subs
        assert planner.robot_id == 'r0'
        planner.destroy_node()
    finally:
        rclpy.try_shutdown(context=context)


def test_the_fake_world_gives_each_robot_its_topics_and_the_others_as_obstacles(
        scenario_dir):
    with ros_context() as (context, executor, _):
        world = FakeWorldNode(context=context, parameter_overrides=[
            Parameter('scenario', value=str(scenario_dir / 'fleet' / 'door_00.yaml')),
            Parameter('per_goal_runs', value=False)])
        probe = Node('probe', context=context)
        executor.add_node(world)
        executor.add_node(probe)
        seen = {}
        for robot in ('r0', 'r1'):
            probe.create_subscription(MarkerArray, f'/{robot}/obstacles',
                                      lambda m, r=robot: seen.__setitem__(r, m), 10)
        assert spin_until(executor, lambda: {'/r0/odom', '/r1/odom', '/r0/map',
                                             '/r1/cmd_vel'} <= names(probe))
        assert 'odom' not in {n.rsplit('/', 1)[-1] for n in names(probe)
                              if n.count('/') == 1}          # nothing in the root
        world.publish_state()
        assert spin_until(executor, lambda: len(seen) == 2)
        for robot, other in (('r0', 1), ('r1', 0)):
            u, _ = convert.marker_updates(seen[robot], 0.0)
            assert len(u.keys) == 1                          # the other robot, not itself
            body = world.world.bodies[other]
            assert np.allclose(u.positions[0], [body.x, body.y])
            assert np.isclose(u.radii[0], 0.2)
        world.destroy_node()
        probe.destroy_node()


def test_planners_publish_intents_and_use_the_peers(tmp_path):
    with ros_context() as (context, executor, _):
        planner = PlannerNode(context=context, namespace='/r0', parameter_overrides=[
            Parameter('guidance_in_background', value=False)])
        probe = Node('probe', context=context)
        executor.add_node(planner)
        executor.add_node(probe)
        odom = probe.create_publisher(Odometry, '/r0/odom', 10)
        goal = probe.create_publisher(PoseStamped, '/r0/goal_pose', 10)
        obstacles = probe.create_publisher(MarkerArray, '/r0/obstacles', 10)
        peer = probe.create_publisher(MultiDOFJointTrajectory, '/fleet/intents', 10)
        said, used = [], []
        probe.create_subscription(MultiDOFJointTrajectory, '/fleet/intents',
                                  lambda m: said.append(m), 10)
        probe.create_subscription(DiagnosticArray, '/diagnostics', lambda m: used.extend(
            int(kv.value) for st in m.status for kv in st.values if kv.key == 'intents_used'),
            10)
        assert spin_until(executor, lambda: goal.get_subscription_count() > 0
                          and peer.get_subscription_count() > 1)

        fed = [-1.0]

        def feed():
            # at 20 Hz, as a peer would: fed at every spin, r1's intents flooded the
            # probe's queue (depth 10) and pushed r0's out before they were taken
            now = time.monotonic()
            if now - fed[0] >= 0.05:
                fed[0] = now
                stamp = planner.get_clock().now().to_msg()
                odom.publish(convert.odometry(0.0, 0.0, 0.0, 0.0, 0.0, 'odom', 'base_link',
                                              stamp))
                obstacles.publish(convert.circle_markers('obstacles', [7], [[3.0, 0.0]],
                                                         [0.2], 'odom', stamp))
                poses = np.column_stack([3.0 - 0.08 * np.arange(20), np.zeros(20),
                                         np.full(20, np.pi)])
                peer.publish(convert.intent_message('r1', poses, 0.1 * np.arange(20), 'odom',
                                                    stamp))
            return any(m.joint_names == ['r0'] for m in said) and any(used)
        feed()
        target = PoseStamped()
        target.header.frame_id, target.header.stamp = 'odom', planner.get_clock().now().to_msg()
        target.pose.position.x, target.pose.orientation.w = 5.0, 1.0
        goal.publish(target)
        assert spin_until(executor, feed, 10)
        own = [m for m in said if m.joint_names == ['r0']]
        assert own and own[-1].header.frame_id == 'odom' and len(own[-1].points) > 5
        intent, _ = convert.intent_from_message(own[-1])
        assert np.all(np.diff(intent.times) > 0)
        assert max(used) == 1                          # r1's intent matched to its track
        planner.destroy_node()
        probe.destroy_node()


def test_two_planners_in_namespaces_swap_head_on_refereed(scenario_dir, tmp_path):
    scn = scenario_dir / 'fleet' / 'swap_2.yaml'
    traj = tmp_path / 'traj'
    traj.mkdir()
    out = run(scn, seed=0, trajectory_file=str(traj / 'swap_2__spsoipf__s0.csv'),
              domain_id=next_domain(), processes=False)
    assert out['status'] == 'success', json.dumps(out)
    assert set(out['robots']) == {'r0', 'r1'} and all(
        r['status'] == 'success' and r['min_clearance'] > 0 for r in out['robots'].values())
    assert all(len(t) > 10 for t in out['ticks'].values())      # both planners ticked
    files = sorted(p.name for p in traj.iterdir())
    assert files == ['swap_2__spsoipf__s0__r0.csv', 'swap_2__spsoipf__s0__r1.csv']
    rows = referee([scn], traj, tmp_path)
    if rows is not None:
        assert len(rows) == 2 and all(r['success'] and not r['collision'] for r in rows)
        assert {r['robot'] for r in rows} == {'r0', 'r1'}


def test_send_goal_takes_a_namespace():
    with ros_context() as (context, executor, domain):
        probe = Node('probe', context=context)
        executor.add_node(probe)
        got = []
        answer = probe.create_publisher(String, '/r3/spsoipf_planner/status', STATUS)

        def take(msg):                   # the planner's part: take it, say so
            got.append(msg)
            answer.publish(String(data=status_text('navigating', goal_id(msg.header.stamp))))
        subscribe_goals(probe, '/r3/goal_pose', take)
        env = dict(os.environ, ROS_DOMAIN_ID=str(domain))
        proc = subprocess.Popen([sys.executable, '-m', 'spsoipf_ros.ros.send_goal', '1.5',
                                 '-2', '--ns', 'r3'], env=env, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)
        assert spin_until(executor, lambda: got and proc.poll() is not None, 30)
        assert proc.returncode == 0
        assert (got[0].pose.position.x, got[0].pose.position.y) == (1.5, -2.0)
        bad = subprocess.run([sys.executable, '-m', 'spsoipf_ros.ros.send_goal', '1', '2',
                              '--ns', 'r 3'], env=env, capture_output=True, text=True)
        assert bad.returncode == 2 and '--ns' in bad.stderr
        probe.destroy_node()


def test_spsoipf_run_drives_a_fleet_with_a_planner_process_per_robot(
        scenario_dir, tmp_path, capsys, monkeypatch):
    from spsoipf_ros.tools.spsoipf_run import main
    monkeypatch.setenv('ROS_DOMAIN_ID', str(next_domain()))
    assert main([str(scenario_dir / 'fleet' / 'swap_2.yaml'), '--out', str(tmp_path)]) == 0
    said = capsys.readouterr().out.splitlines()        # a summary for a person
    assert said[0].startswith('swap_2: success after') and len(said) < 12
    assert any(line.strip().startswith('r1: success, path') for line in said)
    out = json.loads((tmp_path / 'swap_2.json').read_text())      # the whole record
    assert out['status'] == 'success' and out['tick_ms_p50'] > 0
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        'swap_2.json', 'swap_2.png', 'swap_2__r0.csv', 'swap_2__r1.csv']


def test_lockstep_waits_for_every_running_robot_but_not_a_released_one(scenario_dir):
    from geometry_msgs.msg import Twist
    with ros_context() as (context, executor, _):
        world = FakeWorldNode(context=context, parameter_overrides=[
            Parameter('scenario', value=str(scenario_dir / 'fleet' / 'swap_2.yaml')),
            Parameter('per_goal_runs', value=False), Parameter('lockstep', value=True),
            Parameter('lockstep_timeout', value=30.0)])
        probe = Node('probe', context=context)
        executor.add_node(world)
        executor.add_node(probe)
        r0 = probe.create_publisher(Twist, '/r0/cmd_vel', 10)
        assert spin_until(executor, lambda: r0.get_subscription_count() > 0)
        msg = Twist()
        msg.linear.x = 0.5
        r0.publish(msg)
        spin_until(executor, lambda: False, 0.5)
        assert world.world.t == 0.0                  # r1 has not answered: no step
        world.release('r1')
        r0.publish(msg)
        assert spin_until(executor, lambda: world.world.t > 0.0, 5)
        assert world.world.bodies[0].x > -3.0 and world.world.bodies[1].x == 3.0
        world.destroy_node()
        probe.destroy_node()
