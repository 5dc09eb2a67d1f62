"""Planner and fake world in closed loop, in one process, in lockstep simulated time.

``spsoipf-run SCENARIO [--seed N] [--out DIR] [--perception tracks|scan|both]
[-p name:=value ...]`` prints the outcome (JSON) and writes ``DIR/<scenario>.csv``
(trajectory) and ``DIR/<scenario>.png``; a scenario with several robots runs a planner
process per robot (ros.run_fleet) and writes ``DIR/<scenario>__<robot>.csv`` each.
``run(...)`` is the same from Python: the tests and the benchmark call it.
"""
import argparse
import json
import os
import pathlib
import sys
import time

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from std_msgs.msg import String
from visualization_msgs.msg import MarkerArray

from spsoipf_ros.bench.metrics import tracking_metrics
from spsoipf_ros.cli import console, number, overrides
from spsoipf_ros.core.closed_loop import PERCEPTIONS
from spsoipf_ros.core.scenario import load_scenario
from spsoipf_ros.ros import convert
from spsoipf_ros.ros.bag import Recorder
from spsoipf_ros.ros.fake_world_node import FakeWorldNode
from spsoipf_ros.ros.parameters import checked_planner_values, node_file_parameters
from spsoipf_ros.ros.planner_node import PlannerNode
from spsoipf_ros.ros.qos import LATCHED
from spsoipf_ros.ros.send_goal import GoalSender


def ros_parameters(values):
    """{name: value} -> [rclpy Parameter]."""
    return [Parameter(k, value=v) for k, v in values.items()]


REALTIME_RATE = 100.0
"""Rate [Hz] of the fake world's clock, odometry and obstacles in real time (not
lockstep): the planner's timer runs on that clock, so it is the tick timing's grain."""


def planner_values(robot, seed, planner_params=None, intents=True):
    """The parameters of a benchmark run's planner for ``robot`` (a RobotSpec) seeded
    ``seed``: config/planner.yaml, the robot's radius and goal tolerance, simulated time,
    then ``planner_params``."""
    params = node_file_parameters('planner.yaml', 'spsoipf_planner')
    params.update(goal_tolerance=robot.goal_tolerance, robot_radius=robot.radius,
                  seed=seed, use_sim_time=True, share_intents=intents)
    params.update(planner_params or {})
    return params


def benchmark_world(context, scenario_path, trajectory_file, world_params=None,
                    realtime=False):
    """The fake world of a benchmark run: one run to the scenario's goals, in lockstep (or
    real time), ``world_params`` over config/fake_world.yaml."""
    values = node_file_parameters('fake_world.yaml', 'fake_world')
    values.update(world_params or {})
    values.update(scenario=str(scenario_path), lockstep=not realtime,
                  trajectory_file=str(trajectory_file), per_goal_runs=False)
    if realtime:
        values.update(publish_rate=REALTIME_RATE)
    return FakeWorldNode(context=context, parameter_overrides=ros_parameters(values))


def run(scenario_path, planner_params=None, seed=0, trajectory_file='', wall_timeout=600.0,
        domain_id=None, world_params=None, realtime=False, bag=None, record=None):
    """Run one scenario to its end; returns the fake world's outcome dict plus the planner's
    tick statistics (``ticks``; ``tick_ms``, ``tick_late_ms``, ``callback_ms``: per tick,
    its time to the command, how late it started against its timer's schedule and the
    whole callback's time [ms]), ``speed`` (simulated time over
    wall time from the goal to the outcome: how much faster than real time the lockstep
    loop runs) and, when the
    world simulates a laser, the tracking quality of the planner's laser tracks against the
    truth (``tracking``: bench.metrics.tracking_metrics).
    world_params: fake-world parameter overrides (the injected faults, ``perception``);
    realtime: the world runs on at wall-clock rate (``REALTIME_RATE``) whatever the
    planner does, as a robot would, instead of waiting for each command (lockstep);
    bag: a folder to record the run into (rosbag2, MCAP: ros.bag.RUN_TOPICS), which must
    not exist; record: a callable given the harness node before the run starts (to
    subscribe to what it wants kept, as the animation does)."""
    scn = load_scenario(scenario_path)
    context = Context()
    rclpy.init(context=context, domain_id=domain_id)
    nodes = []
    try:
        world = benchmark_world(context, scenario_path, trajectory_file, world_params,
                                realtime)
        planner = PlannerNode(context=context, parameter_overrides=ros_parameters(
            planner_values(scn.robots[0], seed, planner_params)))
        client = Node('spsoipf_run', context=context, parameter_overrides=ros_parameters(
            {'use_sim_time': True}))
        nodes = [world, planner, client]
        recorder = Recorder(client, bag) if bag else None
        if record is not None:
            record(client)
        executor = SingleThreadedExecutor(context=context)
        for n in nodes:
            executor.add_node(n)
        ticks = {'tick_ms': [], 'tick_late_ms': [], 'callback_ms': []}
        client.create_subscription(
            DiagnosticArray, '/diagnostics', lambda m: [
                ticks[kv.key].append(float(kv.value)) for st in m.status
                if st.message == 'navigating' for kv in st.values if kv.key in ticks],
            10)
        outcome = {}
        client.create_subscription(
            String, 'fake_world/outcome', lambda m: outcome.update(json.loads(m.data)),
            LATCHED)
        frames = []
        if world.scan_out:
            client.create_subscription(MarkerArray, 'spsoipf_planner/tracks', lambda m: (
                frames.append((convert.stamp_to_sec(m.markers[0].header.stamp),
                               convert.tracks_from_markers(m))) if m.markers else None), 10)
        sender = GoalSender(client)
        deadline = time.monotonic() + wall_timeout
        while planner.state is None and time.monotonic() < deadline:   # odometry first
            executor.spin_once(timeout_sec=0.05)
        if not sender.send(executor, *scn.goal, frame=world.values['frame_id']):
            raise RuntimeError('the planner did not subscribe to goal_pose')
        started = time.monotonic()
        while outcome.get('status', 'running') == 'running' and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
            if planner.status in ('blocked', 'reached'):   # it stopped: no command will come
                world.stand_still_to_the_end()     # (reached on noisy odometry may be short)
        if outcome.get('status', 'running') == 'running':
            outcome['status'] = 'wall_timeout'
        elif 'time' in outcome:                # simulated over wall time, goal to outcome
            outcome['speed'] = round(outcome['time'] / max(time.monotonic() - started,
                                                           1e-9), 2)
        if recorder is not None:                 # the last messages (the outcome) in too
            for _ in range(20):
                executor.spin_once(timeout_sec=0.01)
            recorder.close()
            outcome['bag'] = str(bag)
        outcome.update(ticks=len(ticks['tick_ms']), **ticks)
        if world.scan_out:
            outcome['tracking'] = tracking_metrics(
                frames, scn, np.array(world.world.rows), world.laser,
                planner.values['max_circle_diameter'])
        return outcome
    finally:
        for n in nodes:
            n.destroy_node()
        rclpy.try_shutdown(context=context)


@console('spsoipf-run')
def main(args=None):
    argv = sys.argv[1:] if args is None else args
    ap = argparse.ArgumentParser(prog='spsoipf-run', description=__doc__.splitlines()[0])
    ap.add_argument('scenario', help='scenario file')
    ap.add_argument('--seed', type=number(int, 0), default=0)
    ap.add_argument('--out', default='out', help='folder for the CSV, PNG and JSON record')
    ap.add_argument('-p', dest='params', action='append', default=[],
                    metavar='NAME:=VALUE', help='planner parameter override')
    ap.add_argument('--bag', metavar='DIR', help='record the run as a rosbag2 (MCAP) into '
                    'this folder (it must not exist)')
    ap.add_argument('--animate', action='store_true', help='also write the run as a GIF '
                    '(OUT/<scenario>.gif)')
    ap.add_argument('--perception', choices=PERCEPTIONS, default='tracks',
                    help='what the world tells the planner: obstacle tracks and the map '
                    '(default), only a simulated laser, or both')
    ap.add_argument('--json', action='store_true', help='print the whole record as one JSON '
                    'line instead of the summary')
    a = ap.parse_args(argv)
    params = checked_planner_values(overrides(a.params), '-p ')
    scn = load_scenario(a.scenario)
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    csv = out / f'{scn.name}.csv'
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    if scn.fleet:
        if a.bag or a.animate:
            ap.error('--bag, --animate: for a scenario with one robot')
        result = run_fleet_main(a, scn, params, csv)
    else:
        if a.bag and pathlib.Path(a.bag).exists():
            ap.error(f'--bag {a.bag}: already exists')
        result = run_one_main(a, scn, params, csv)
    record = out / f'{scn.name}.json'
    result['record'] = str(record)
    record.write_text(json.dumps(result, indent=2) + '\n')
    print(json.dumps(result) if a.json else summary(scn, result))
    return 0 if result['status'] == 'success' else 1


def run_one_main(a, scn, params, csv):
    """spsoipf-run on a scenario with one robot: the record, with its picture (and GIF)."""
    recording = None
    if a.animate:
        from spsoipf_ros.bench.animate import Recording
        recording = Recording()
    result = run(a.scenario, params, a.seed, csv, world_params={'perception': a.perception},
                 bag=a.bag, record=recording)
    result.update(tick_percentiles(result['tick_ms']))
    from spsoipf_ros.bench.plot import plot_runs, read_trajectory
    png = csv.with_suffix('.png')
    plot_runs(scn, {'spsoipf': read_trajectory(csv)}, png)
    result.update(trajectory=str(csv), picture=str(png))
    if recording is not None:
        gif = csv.with_suffix('.gif')
        result['frames'] = recording.write(scn, csv, gif)
        result['animation'] = str(gif)
    return result


def summary(scn, result):
    """A few lines for a person: the outcome, time, path, least clearance, the tick times
    and where the picture and the data went."""
    def metres(v):
        return '-' if v is None else f'{v:.2f} m'
    lines = [f'{scn.name}: {result["status"]} after {result.get("time", 0.0):.2f} s '
             f'(limit {scn.time_limit:g} s)']
    robots = result.get('robots') or {'': result}
    for name, r in robots.items():
        lines.append(f'  {name + ": " + r["status"] + ", " if name else ""}path '
                     f'{metres(r.get("path_length"))}, least clearance '
                     f'{metres(r.get("min_clearance"))}')
    if 'tick_ms_p50' in result:
        lines.append(f'  planner tick {result["tick_ms_p50"]:.2f} ms p50, '
                     f'{result["tick_ms_p99"]:.2f} ms p99 over {result["ticks_timed"]} ticks')
    files = [('picture', result.get('picture')), ('animation', result.get('animation')),
             ('bag', result.get('bag')), ('record', result['record'])]
    files += [('trajectory', t) for t in result.get('trajectories', [result.get('trajectory')])]
    lines += [f'  {what}: {where}' for what, where in files if where]
    return '\n'.join(lines)


def tick_percentiles(ticks):
    """{'tick_ms_p50', 'tick_ms_p99', 'ticks_timed'} of tick times [ms] (none without
    ticks)."""
    ticks = sorted(ticks)
    if not ticks:
        return {}
    return {'tick_ms_p50': round(ticks[len(ticks) // 2], 3),
            'tick_ms_p99': round(ticks[min(len(ticks) - 1, int(0.99 * len(ticks)))], 3),
            'ticks_timed': len(ticks)}


def run_fleet_main(a, scn, params, csv):
    """spsoipf-run on a scenario with several robots: the world here, a planner process per
    robot (ros.run_fleet); one CSV per robot, one picture of them all; the record."""
    from spsoipf_ros.bench.plot import plot_runs, read_trajectory
    from spsoipf_ros.ros.run_fleet import run as run_fleet
    result = run_fleet(a.scenario, params, a.seed, csv,
                       world_params={'perception': a.perception})
    result.update(tick_percentiles([t for robot in result['ticks'].values()
                                    for t in robot]))
    files = {r.name: csv.with_name(f'{csv.stem}__{r.name}.csv') for r in scn.robots}
    png = csv.with_suffix('.png')
    plot_runs(scn, {name: read_trajectory(f) for name, f in files.items() if f.exists()}, png)
    result.update(trajectories=[str(f) for f in files.values()], picture=str(png))
    return result


if __name__ == '__main__':
    sys.exit(main())
