"""One closed-loop run: the planner node and the fake world in one process, in lockstep
simulated time (or real time). ``run(...)``: the tests, the benchmark and ``spsoipf-run``
call it."""
import json
import time

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from std_msgs.msg import String
from visualization_msgs.msg import MarkerArray

from spsoipf_ros.core.sim.scenario import load_scenario
from spsoipf_ros.ros import convert
from spsoipf_ros.ros.planner_node import PlannerNode
from spsoipf_ros.ros.qos import LATCHED
from spsoipf_ros.ros.send_goal import GoalSender
from spsoipf_ros.tools.bag import Recorder
from spsoipf_ros.tools.harness import benchmark_world, planner_values, ros_parameters
from spsoipf_ros.tools.metrics import tracking_metrics


def run(scenario_path, planner_params=None, seed=0, trajectory_file='', wall_timeout=600.0,
        domain_id=None, world_params=None, realtime=False, bag=None, record=None):
    """Run one scenario to its end; returns the fake world's outcome dict plus the planner's
    tick statistics (``ticks``; ``tick_ms``, ``tick_late_ms``, ``callback_ms``: per tick,
    its time to the command, how late it started against its timer's schedule and the
    whole callback's time [ms]), ``speed`` (simulated time over
    wall time from the goal to the outcome: how much faster than real time the lockstep
    loop runs) and, when the
    world simulates a laser, the tracking quality of the planner's laser tracks against the
    truth (``tracking``: tools.metrics.tracking_metrics).
    world_params: fake-world parameter overrides (the injected faults, ``perception``);
    realtime: the world runs on at wall-clock rate (``REALTIME_RATE``) whatever the
    planner does, as a robot would, instead of waiting for each command (lockstep);
    bag: a folder to record the run into (rosbag2, MCAP: tools.bag.RUN_TOPICS), which must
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
