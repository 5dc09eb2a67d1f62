"""Replay a bag's inputs through a planner node and compare its commands with the recorded
ones.

``spsoipf-replay BAG [--params FILE] [-p NAME:=VALUE]... [--remap FROM:=TO]... [--out DIR]``
feeds the bag's odometry, scan, obstacle tracks, map and goals to a planner node on the
bag's simulated time (the bag's own ``/clock`` if it has one, else a clock stepped
through the messages' stamps and the control ticks), each input at its header stamp,
and waits for each control tick before the clock moves on (lockstep, so a slow machine
replays as a fast one). It writes DIR/commands.csv (time, recorded v and w, replayed v
and w), DIR/commands.png (v and w over time) and prints how the commands differ. A bag
with only ``/odom``, ``/scan`` and a goal, as recorded on a robot, is enough.
"""
import argparse
import bisect
import csv
import os
import pathlib
import sys
import time

import numpy as np
import rclpy
import yaml
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.serialization import deserialize_message
from rosgraph_msgs.msg import Clock

from spsoipf_ros.cli import console, one_line, overrides
from spsoipf_ros.ros import convert
from spsoipf_ros.ros.parameters import checked_planner_values, default_params_file, node_section
from spsoipf_ros.ros.planner_node import PlannerNode
from spsoipf_ros.ros.qos import LATCHED
from spsoipf_ros.tools.bag import message_class, read_bag

INPUTS = ('/odom', '/scan', '/obstacles', '/map', '/goal_pose', '/plan')
"""The planner's inputs a replay feeds (after remapping), as topics of its namespace."""
TICK_WAIT = 2.0
"""Wall time [s] a replay waits for a control tick before it moves the clock on."""


def stamp_of(topic, msg, log_time):
    """When an input message happened: (time [ns], 0 for a sensor's header stamp, taken
    before the clock reaches it, or 1 for the time it was logged, after the clock has):
    a goal or a plan counts from its arrival (its stamp is the sender's), as does a
    message without a stamp (or with a zero one, as a latched map's)."""
    header = getattr(msg, 'header', None)
    if header is None and getattr(msg, 'markers', None):
        header = msg.markers[0].header
    ns = 0 if header is None else header.stamp.sec * 10 ** 9 + header.stamp.nanosec
    if topic in ('/goal_pose', '/plan') or not ns:
        return log_time, 1
    return ns, 0


class Player(Node):
    """Publishes the bag's inputs and its clock; records the planner's commands and counts
    its ticks (one /diagnostics each)."""

    def __init__(self, context, types):
        super().__init__('spsoipf_replay', context=context)
        self.pubs = {topic: self.create_publisher(
            message_class(msgtype), topic.lstrip('/'),
            LATCHED if topic == '/map' else 10) for topic, msgtype in types.items()}
        self.clock = self.create_publisher(Clock, '/clock', 10)
        self.commands = []                      # (its tick's stamp [s], v, w)
        self.ticks = 0
        self.now_ns = 0
        self.create_subscription(           # stamped: each command says its tick
            message_class('geometry_msgs/msg/TwistStamped'), 'cmd_vel',
            lambda m: self.commands.append((convert.stamp_to_sec(m.header.stamp),
                                            *convert.twist_command(m.twist))), 100)
        self.create_subscription(message_class('diagnostic_msgs/msg/DiagnosticArray'),
                                 '/diagnostics', self._count, 100)

    def _count(self, _):
        self.ticks += 1

    def tick_clock(self, ns):
        self.now_ns = ns
        self.clock.publish(Clock(clock=convert.sec_to_stamp(ns * 1e-9)))


def timeline(messages, remap):
    """The bag's inputs as [((time [ns], after), topic, type, CDR bytes)] in time order
    (:func:`stamp_of`), the recorded commands [(time [s], v, w)] and the clock values [ns]
    to step through (the bag's /clock). The recorded commands are the planner's own
    account of each tick on /diagnostics (stamped with the tick's time) where the bag has
    it, else /cmd_vel at the time each was logged."""
    inputs, commands, ticks, clock = [], [], [], []
    for topic, msgtype, t, raw in messages:
        topic = remap.get(topic, topic)
        if topic == '/clock':
            c = deserialize_message(raw, Clock).clock
            clock.append(c.sec * 10 ** 9 + c.nanosec)
        elif topic == '/cmd_vel':
            m = deserialize_message(raw, message_class(msgtype))
            m = getattr(m, 'twist', m)
            commands.append((t * 1e-9, m.linear.x, m.angular.z))
        elif topic == '/diagnostics':
            m = deserialize_message(raw, message_class(msgtype))
            for st in m.status:
                kv = {k.key: k.value for k in st.values}
                if st.hardware_id == 'spsoipf_planner' and 'v' in kv:
                    ticks.append((convert.stamp_to_sec(m.header.stamp), float(kv['v']),
                                  float(kv['w'])))
        elif topic in INPUTS:
            msg = deserialize_message(raw, message_class(msgtype))
            inputs.append((stamp_of(topic, msg, t), topic, msgtype, raw))
    inputs.sort(key=lambda e: e[0])
    return inputs, sorted(ticks) or commands, sorted(set(clock))


def steps(inputs, clock, period_ns):
    """Clock values [ns] to step through: the bag's clock, else every input's stamp and
    every control tick between the first and the last."""
    if clock:
        return clock
    if not inputs:
        return []
    first, last = inputs[0][0][0], inputs[-1][0][0]
    ticks = range((first // period_ns + 1) * period_ns, last + period_ns, period_ns)
    return sorted(set([e[0][0] for e in inputs]) | set(ticks))


def replay(bag, params=None, remap=None, domain_id=None):
    """Replay ``bag`` through a planner node with parameter overrides ``params``; bag
    topics renamed by ``remap`` ({bag topic: input topic}). Returns (recorded commands,
    replayed commands), each [(time [s], v, w)]."""
    inputs, recorded, clock = timeline(read_bag(bag), remap or {})
    if not any(topic == '/goal_pose' for _, topic, _, _ in inputs):
        raise ValueError(f'{bag}: no goal_pose in it (nothing to navigate to)')
    context = Context()
    rclpy.init(context=context, domain_id=domain_id)
    nodes = []
    try:
        values = node_section(yaml.safe_load(pathlib.Path(default_params_file(
            'planner.yaml')).read_text()), 'spsoipf_planner')
        values.update(params or {}, use_sim_time=True, stamped=True)
        planner = PlannerNode(context=context, parameter_overrides=[
            Parameter(k, value=v) for k, v in values.items()])
        player = Player(context, {topic: msgtype for _, topic, msgtype, _ in inputs})
        nodes = [planner, player]
        executor = SingleThreadedExecutor(context=context)
        for n in nodes:
            executor.add_node(n)
        deadline = time.monotonic() + 10.0
        while time.monotonic() < deadline and not all(
                pub.get_subscription_count() for pub in player.pubs.values()):
            executor.spin_once(timeout_sec=0.05)
        period = int(round(1e9 * planner.period))
        player.tick_clock(0)
        sent = 0
        for c in steps(inputs, clock, period):
            while sent < len(inputs) and inputs[sent][0] < (c, 1):   # logged: after c
                _, topic, _, raw = inputs[sent]
                player.pubs[topic].publish(raw)
                sent += 1
            for _ in range(3):
                executor.spin_once(timeout_sec=0.0)
            before = player.ticks
            due = c // period > player.now_ns // period
            player.tick_clock(c)
            wait = time.monotonic() + (TICK_WAIT if due else 0.0)
            while True:
                executor.spin_once(timeout_sec=0.005)
                if not due or player.ticks > before or time.monotonic() > wait:
                    break
        for _ in range(10):
            executor.spin_once(timeout_sec=0.01)
        return recorded, player.commands
    finally:
        for n in nodes:
            n.destroy_node()
        rclpy.try_shutdown(context=context)


def compare(recorded, replayed):
    """Each replayed command beside the recorded one in force then: a dict of rows [(t,
    recorded v, w, replayed v, w)], the differences' RMS and largest, for v and w, and the
    lag [s] of the recorded times (a recorder logs a command when it receives it, which
    may be after the clock moved on: of no lag and a control period either way, the one
    the commands agree best at)."""
    times = [r[0] for r in recorded]
    period = float(np.median(np.diff([r[0] for r in replayed]))) if len(replayed) > 1 \
        else 0.0

    def rows_at(lag):
        rows = []
        for t, v, w in replayed:
            i = bisect.bisect_right(times, t + lag + 1e-6) - 1
            if i >= 0:
                rows.append((t, recorded[i][1], recorded[i][2], v, w))
        return np.array(rows).reshape(-1, 5)

    def misfit(a):
        return np.sum((a[:, 3] - a[:, 1]) ** 2 + (a[:, 4] - a[:, 2]) ** 2) / max(len(a), 1)

    lag, a = min(((lag, rows_at(lag)) for lag in (0.0, period, -period)),
                 key=lambda la: (misfit(la[1]) if len(la[1]) else np.inf, abs(la[0])))
    dv, dw = a[:, 3] - a[:, 1], a[:, 4] - a[:, 2]
    rms = (lambda d: float(np.sqrt(np.mean(d ** 2))) if len(d) else float('nan'))  # noqa
    peak = (lambda d: float(np.abs(d).max()) if len(d) else float('nan'))        # noqa
    return dict(rows=[tuple(r) for r in a], matched=len(a), lag=lag, v_rms=rms(dv),
                v_max=peak(dv), w_rms=rms(dw), w_max=peak(dw))


def plot(result, path):
    """v and w over time, recorded and replayed, into ``path`` (PNG)."""
    from spsoipf_ros.tools.plot import plt, save
    a = np.array(result['rows']).reshape(-1, 5)
    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(8, 5))
    for ax, col, name in ((axes[0], 1, 'v [m/s]'), (axes[1], 2, 'w [rad/s]')):
        ax.step(a[:, 0], a[:, col], where='post', label='recorded')
        ax.step(a[:, 0], a[:, col + 2], where='post', label='replayed', linestyle='--')
        ax.set_ylabel(name)
        ax.grid(alpha=0.3)
    axes[0].legend()
    axes[1].set_xlabel('time [s]')
    axes[0].set_title(f'v: rms {result["v_rms"]:.3f} m/s, w: rms {result["w_rms"]:.3f} rad/s')
    save(fig, path, dpi=100)


@console('spsoipf-replay')
def main(argv=None):
    ap = argparse.ArgumentParser(prog='spsoipf-replay', description=__doc__.splitlines()[0])
    ap.add_argument('bag', help='rosbag2 folder (MCAP or sqlite3)')
    ap.add_argument('--params', help='a parameter file (spsoipf_planner: ros__parameters)')
    ap.add_argument('-p', dest='set', action='append', default=[], metavar='NAME:=VALUE',
                    help='planner parameter override')
    ap.add_argument('--remap', action='append', default=[], metavar='FROM:=TO',
                    help='feed bag topic FROM as input TO (e.g. /base_scan:=/scan)')
    ap.add_argument('--out', default='replay', help='folder for commands.csv and .png')
    a = ap.parse_args(argv)
    params = {}
    if a.params:
        try:
            data = yaml.safe_load(pathlib.Path(a.params).read_text())
            params.update(node_section(data, 'spsoipf_planner'))
        except (AttributeError, yaml.YAMLError) as exc:
            raise ValueError(f'--params {a.params}: not a parameter file ({one_line(exc)})')
    params = checked_planner_values({**params, **overrides(a.set)}, '--params, -p ')
    remap = {}
    for pair in a.remap:
        old, sep, new = pair.partition(':=')
        if not sep or not old.startswith('/') or not new.startswith('/'):
            ap.error(f'--remap {pair}: expected /FROM:=/TO')
        remap[old] = new
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    recorded, replayed = replay(a.bag, params, remap)
    result = compare(recorded, replayed)
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / 'commands.csv', 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(['t', 'recorded_v', 'recorded_w', 'replayed_v', 'replayed_w'])
        w.writerows([[f'{x:.4f}' for x in r] for r in result['rows']])
    if result['rows']:
        plot(result, out / 'commands.png')
    print(f'{len(replayed)} commands replayed, {len(recorded)} recorded, '
          f'{result["matched"]} compared: v differs by {result["v_rms"]:.4f} m/s rms '
          f'({result["v_max"]:.4f} at most), w by {result["w_rms"]:.4f} rad/s rms '
          f'({result["w_max"]:.4f} at most), recorded times lagging {result["lag"]:.2f} s; '
          f'{out / "commands.csv"}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
