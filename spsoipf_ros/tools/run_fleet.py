"""A fleet in closed loop: the fake world with several robots and one planner per robot in
its namespace (``/r0/spsoipf_planner``, ...), in lockstep simulated time.

The planners run as processes of their own (``ros2 run spsoipf_ros planner --ros-args -r
__ns:=/r0`` would do the same), or, for tests, as nodes in this process. Goals go to
``/<robot>/goal_pose`` once every planner listens; the run ends at the world's outcome.
"""
import json
import os
import pathlib
import signal
import subprocess
import sys
import tempfile
import time

import rclpy
import yaml
from diagnostic_msgs.msg import DiagnosticArray
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from std_msgs.msg import String

from spsoipf_ros.core.sim.closed_loop import robot_seed
from spsoipf_ros.core.sim.scenario import load_scenario
from spsoipf_ros.ros.planner_node import DIAGNOSTIC_NAME, PlannerNode
from spsoipf_ros.ros.qos import LATCHED
from spsoipf_ros.ros.send_goal import GoalSender
from spsoipf_ros.tools.harness import benchmark_world, planner_values, ros_parameters

PLANNER_MAIN = 'import sys; from spsoipf_ros.ros.planner_node import main; sys.exit(main())'
LOCKSTEP_TIMEOUT = 10.0
"""Wall time [s] the world waits for every running robot's command before advancing
anyway. N planners share the cores: with the fake world's default (0.5 s, for one
planner) the world ran ahead of a slow fleet, its commands held for several periods
(16 robots on 2 cores ticked one period in four and collided, driving)."""
STOP_WAIT = 10.0
"""Wall time [s] a planner process gets to stop after SIGINT before it is killed."""


def _spawn(values, namespace, domain_id, folder):
    """A planner process in ``namespace`` with ``values``; its log goes to folder/."""
    stem = pathlib.Path(folder) / namespace.strip('/')
    path = stem.with_suffix('.yaml')
    path.write_text(yaml.safe_dump({'/**': {'ros__parameters': values}}))
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE=os.environ.get(
        'ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST'))
    if domain_id is not None:
        env['ROS_DOMAIN_ID'] = str(domain_id)
    with open(stem.with_suffix('.log'), 'w') as log:     # the child keeps its own handle
        return subprocess.Popen([sys.executable, '-c', PLANNER_MAIN, '--ros-args', '-r',
                                 f'__ns:={namespace}', '--params-file', str(path)], env=env,
                                stdout=log, stderr=subprocess.STDOUT,
                                start_new_session=True)   # stopped by _stop, not Ctrl-C


def _tail(folder, robot, lines=5):
    """The last lines of a planner process's log."""
    path = pathlib.Path(folder) / f'{robot}.log'
    text = path.read_text(errors='replace').splitlines() if path.exists() else []
    return ' | '.join(text[-lines:])


def _dead(scn, procs):
    """The robots whose planner process has ended."""
    return [r.name for r, p in zip(scn.robots, procs) if p.poll() is not None]


def _stop(procs):
    for p in procs:
        if p.poll() is None:
            p.send_signal(signal.SIGINT)
    for p in procs:
        try:
            p.wait(STOP_WAIT)
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()


def run(scenario_path, planner_params=None, seed=0, trajectory_file='', wall_timeout=900.0,
        domain_id=None, world_params=None, realtime=False, intents=True, processes=True):
    """Run a fleet scenario to its end; returns the fake world's outcome dict (``robots``:
    each robot's) with ``ticks`` {robot: [tick time [ms]]} and ``wall_s``. Robot i's planner
    is seeded core.sim.closed_loop.robot_seed(seed, i); trajectories go to
    ``<trajectory_file stem>__<robot>.csv``. intents: the planners share their intents;
    processes: a planner process per robot (else nodes in this process)."""
    scn = load_scenario(scenario_path)
    t0 = time.monotonic()
    context = Context()
    rclpy.init(context=context, domain_id=domain_id)
    nodes, procs = [], []
    folder = tempfile.TemporaryDirectory(prefix='spsoipf_fleet_')
    try:
        client = Node('spsoipf_fleet', context=context, parameter_overrides=ros_parameters(
            {'use_sim_time': True}))
        nodes.append(client)
        executor = SingleThreadedExecutor(context=context)
        executor.add_node(client)
        values = [planner_values(r, robot_seed(seed, i), planner_params, intents)
                  for i, r in enumerate(scn.robots)]
        for r, v in zip(scn.robots, values):
            if processes:
                procs.append(_spawn(v, f'/{r.name}', domain_id, folder.name))
            else:
                v = {**v, 'guidance_in_background': False}
                nodes.append(PlannerNode(context=context, namespace=f'/{r.name}',
                                         parameter_overrides=ros_parameters(v)))
                executor.add_node(nodes[-1])
        senders = {r.name: GoalSender(client, f'{r.name}/spsoipf_planner/status',
                                      f'{r.name}/goal_pose') for r in scn.robots}
        deadline = time.monotonic() + wall_timeout
        for r in scn.robots:                                  # every planner listens
            while senders[r.name].pub.get_subscription_count() == 0:
                dead = _dead(scn, procs)
                if time.monotonic() > deadline or dead:
                    who = dead[0] if dead else r.name
                    raise RuntimeError(f'the planner of {who} did not come up: '
                                       f'{_tail(folder.name, who)}')
                executor.spin_once(timeout_sec=0.05)
        world = benchmark_world(context, scenario_path, trajectory_file,
                                {'lockstep_timeout': LOCKSTEP_TIMEOUT, **(world_params or {})},
                                realtime)
        nodes.append(world)
        executor.add_node(world)
        ticks = {r.name: [] for r in scn.robots}
        names = {DIAGNOSTIC_NAME.format(f'/{r.name}/spsoipf_planner'): r.name
                 for r in scn.robots}
        client.create_subscription(DiagnosticArray, '/diagnostics', lambda m: [
            ticks[names[st.name]].append(float(kv.value)) for st in m.status
            if st.name in names and st.message == 'navigating' for kv in st.values
            if kv.key == 'tick_ms'], 10)
        outcome = {}
        client.create_subscription(String, 'fake_world/outcome',
                                   lambda m: outcome.update(json.loads(m.data)), LATCHED)
        for r in scn.robots:
            if not senders[r.name].send(executor, *r.goal, frame=world.values['frame_id']):
                raise RuntimeError(f'the planner of {r.name} did not subscribe to goal_pose')
        while outcome.get('status', 'running') == 'running' and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
            dead = _dead(scn, procs)
            if dead:
                raise RuntimeError(f'the planner of {dead[0]} stopped during the run: '
                                   f'{_tail(folder.name, dead[0])}')
            done = [s.status in ('reached', 'blocked') for s in senders.values()]
            running = [b.status == 'running' for b in world.world.bodies]
            for r, d, on in zip(scn.robots, done, running):
                if d and on:
                    world.release(r.name)          # its planner stopped commanding
            if not any(r and not d for r, d in zip(running, done)):
                world.stand_still_to_the_end()     # no command will come
        if outcome.get('status', 'running') == 'running':
            outcome['status'] = 'wall_timeout'
        outcome.update(ticks=ticks, wall_s=time.monotonic() - t0)
        return outcome
    finally:
        _stop(procs)
        for n in nodes:
            n.destroy_node()
        rclpy.try_shutdown(context=context)
        folder.cleanup()
