"""Runs as bags: what a bag holds reads back; a replay through the same configuration
reproduces the commands; a bag of only odometry, scans and a goal replays; the animation;
the RViz display config."""
import pathlib

import numpy as np
import pytest
import yaml
from rclpy.serialization import deserialize_message
from ros_fixtures import next_domain, ros_context
from rosbags.rosbag2 import Reader, StoragePlugin, Writer

from spsoipf_ros.core.sim.scenario import load_scenario
from spsoipf_ros.tools.animate import animate, frame_times
from spsoipf_ros.tools.bag import TYPESTORE, bag_topics, message_class, read_bag
from spsoipf_ros.tools.plot import read_trajectory
from spsoipf_ros.tools.replay import compare, replay
from spsoipf_ros.tools.run_scenario import run

ROOT = pathlib.Path(__file__).resolve().parents[1]
INLINE = {'guidance_in_background': False}


@pytest.fixture(scope='module')
def recorded(tmp_path_factory):
    """A lockstep run of crossing_walker recorded as a bag: (bag folder, outcome, csv).
    Its guidance searches inline: a search in the worker process is adopted when it
    arrives, which wall-clock timing decides, so only an inline run is reproduced
    exactly."""
    tmp = tmp_path_factory.mktemp('bag')
    bag, csv = tmp / 'run', tmp / 'crossing_walker.csv'
    out = run(ROOT / 'scenarios' / 'crossing_walker.yaml', INLINE, trajectory_file=csv,
              bag=bag, domain_id=next_domain(), wall_timeout=240)
    return bag, out, csv


def test_a_runs_bag_reads_back_with_its_topics_types_counts_and_times(recorded):
    bag, out, csv = recorded
    assert out['status'] == 'success'
    meta = yaml.safe_load((bag / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert meta['storage_identifier'] == 'mcap'
    assert [p for p in meta['relative_file_paths'] if p.endswith('.mcap')]
    topics = bag_topics(bag)
    for name, kind in (('/odom', 'nav_msgs/msg/Odometry'), ('/cmd_vel', 'geometry_msgs/msg/Twist'),
                       ('/obstacles', 'visualization_msgs/msg/MarkerArray'),
                       ('/clock', 'rosgraph_msgs/msg/Clock'),
                       ('/goal_pose', 'geometry_msgs/msg/PoseStamped'),
                       ('/spsoipf_planner/plan', 'nav_msgs/msg/Path'),
                       ('/spsoipf_planner/status', 'std_msgs/msg/String'),
                       ('/diagnostics', 'diagnostic_msgs/msg/DiagnosticArray'),
                       ('/fake_world/outcome', 'std_msgs/msg/String')):
        assert topics[name][0] == kind and topics[name][1] > 0, name
    assert topics['/goal_pose'][1] == 1
    assert abs(topics['/cmd_vel'][1] - out['ticks']) <= 2          # one command a tick
    assert topics['/odom'][1] >= out['time'] / 0.1 - 2             # one a lockstep step
    messages = read_bag(bag)
    times = [t for _, _, t, _ in messages]
    assert times == sorted(times) and times[-1] * 1e-9 == pytest.approx(out['time'], abs=0.2)
    last = [deserialize_message(raw, message_class(kind)) for topic, kind, _, raw in messages
            if topic == '/fake_world/outcome'][-1]
    assert yaml.safe_load(last.data)['status'] == 'success'
    with Reader(bag) as reader:                     # the latched topics say so in the bag
        qos = {c.topic: c.ext.offered_qos_profiles for c in reader.connections}
    assert qos['/spsoipf_planner/status'][0].durability.name == 'TRANSIENT_LOCAL'
    assert qos['/odom'][0].durability.name == 'VOLATILE'


def test_replay_through_the_same_configuration_reproduces_the_commands(recorded):
    bag, out, _ = recorded
    rec, rep = replay(bag, INLINE, domain_id=next_domain())
    result = compare(rec, rep)
    assert result['matched'] >= len(rec) - 1 and result['lag'] == 0.0
    a = np.array(result['rows'])                 # /diagnostics keeps 3 decimals
    assert np.all(np.abs(a[:, 3:] - a[:, 1:3]) <= 5e-4 + 1e-9), result
    changed = compare(rec, replay(bag, {**INLINE, 'max_linear_velocity': 0.4},
                                  domain_id=next_domain())[1])
    assert changed['v_rms'] > 0.1                  # and a changed one shows its change


def copy_topics(src, dst, topics):
    """A new bag with only ``topics`` of ``src`` (as a robot's own recording would have)."""
    with Reader(src) as reader, Writer(dst, version=9,
                                       storage_plugin=StoragePlugin.MCAP) as writer:
        conns = {c.id: writer.add_connection(c.topic, c.msgtype, typestore=TYPESTORE)
                 for c in reader.connections if c.topic in topics}
        for c, t, raw in reader.messages([c for c in reader.connections if c.id in conns]):
            writer.write(conns[c.id], t, raw)


def test_a_bag_of_only_odometry_scans_and_a_goal_replays(scenario_dir, tmp_path):
    full = tmp_path / 'full'
    run(scenario_dir / 'gnron.yaml', bag=full, domain_id=next_domain(), wall_timeout=240,
        world_params={'perception': 'scan'})
    robot = tmp_path / 'robot'
    copy_topics(full, robot, ('/odom', '/scan', '/goal_pose'))
    assert set(bag_topics(robot)) == {'/odom', '/scan', '/goal_pose'}
    rec, rep = replay(robot, domain_id=next_domain())
    assert rec == [] and len(rep) > 20
    v = np.array([c[1] for c in rep])
    assert np.all(np.isfinite(v)) and v.max() > 0.3 and np.all(v <= 0.8 + 1e-9)


def test_replay_refuses_a_bag_without_a_goal(recorded, tmp_path):
    bag, _, _ = recorded
    copy_topics(bag, tmp_path / 'nogoal', ('/odom',))
    with pytest.raises(ValueError, match='goal_pose'):
        replay(tmp_path / 'nogoal', domain_id=next_domain())


def test_animation_writes_a_gif_with_a_frame_per_fifth_of_a_second(recorded, scenario_dir,
                                                                    tmp_path):
    from PIL import Image
    _, out, csv = recorded
    traj = read_trajectory(csv)
    gif = tmp_path / 'run.gif'
    n = animate(load_scenario(scenario_dir / 'crossing_walker.yaml'), traj, None, gif)
    assert n == len(frame_times(traj)) == int(np.floor(traj[-1, 0] / 0.2 + 1e-9)) + 1
    with Image.open(gif) as im:
        assert im.n_frames == n and im.size[0] > 300


def test_rviz_config_parses_and_shows_topics_the_nodes_publish(scenario_dir):
    from spsoipf_ros.ros.fake_world_node import FakeWorldNode
    from spsoipf_ros.ros.planner_node import PlannerNode
    rviz = yaml.safe_load((ROOT / 'config' / 'spsoipf.rviz').read_text())
    shown = {d['Topic']['Value'] for d in rviz['Visualization Manager']['Displays']
             if 'Topic' in d}
    assert {'/spsoipf_planner/plan', '/spsoipf_planner/tracks', '/scan'} <= shown
    with ros_context() as (context, executor, _):
        from rclpy.parameter import Parameter
        planner = PlannerNode(context=context)
        world = FakeWorldNode(context=context, parameter_overrides=[Parameter(
            'scenario', value=str(scenario_dir / 'map_door.yaml')),
            Parameter('perception', value='both')])
        offered = {p.topic_name for n in (planner, world) for p in n.publishers}
        offered |= {s.topic_name for s in planner.subscriptions}      # goal_pose, from RViz
        planner.destroy_node()
        world.destroy_node()
    assert shown <= offered, shown - offered
    tool = [t for t in rviz['Visualization Manager']['Tools'] if 'SetGoal' in t['Class']]
    assert tool and tool[0]['Topic']['Value'] == '/goal_pose'
