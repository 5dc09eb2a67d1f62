"""Time one planning step over particles x obstacles and print median and p99 [us].

Obstacles are spread uniformly over a square of ``--area`` metres around the robot, moving
at up to 0.5 m/s, so the broad phase keeps the ones that can matter within the horizon;
the table reports how many that was, and how many the narrow phase then kept on average
(those within reach of the rollouts' bounding boxes). Usage: ``spsoipf-step-bench [--repeats N]``.
With ``--beside-search``, a guidance search (400 still discs over 20 m, across it) runs
over and over in a thread of the same process meanwhile: what the tick would suffer if
the guidance ran in a thread rather than in its worker process. With ``--loop SCENARIO...``
it times the pure closed loop instead (``core.sim.closed_loop.run``, the planner of
config/planner.yaml, the guidance inline): simulated over wall time per scenario, after
one run to warm up, with its outcome; ``--start-delay S...`` runs each with the robot
standing S seconds first (the crowds' outcomes hang on when it sets off), ``--seeds N``
with seeds 0..N-1, ``--perception scan`` through the simulated laser alone. With
``--against CHECKOUT`` (another version of this repository) it times that version's core
and this one in turn, round by round in one process, so that a noisy machine slows both
alike: a before-and-after of a change.
"""
import argparse
import contextlib
import importlib
import itertools
import shutil
import sys
import tempfile
import threading
import time
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from spsoipf_ros.cli import console, number
from spsoipf_ros.core.base import types
from spsoipf_ros.core.method import config, planner
from spsoipf_ros.core.method.config import PlannerConfig

THIS = SimpleNamespace(config=config, planner=planner, types=types)
"""This version's core modules (what the steps are timed with by default)."""
ROUNDS = 10
"""Rounds of ``repeats / ROUNDS`` steps each version takes in turn with ``--against``."""


LAYOUT = {'config': 'method.config', 'planner': 'method.planner', 'types': 'base.types',
          'laser': 'perception.laser', 'perception': 'perception.pipeline'}
"""Where the modules ``load_core`` is asked for live in core (in a checkout from before
core was split by concern, each is ``core.<name>``)."""


def load_core(checkout, modules=('config', 'planner', 'types')):
    """The core of another checkout of this repository, imported as the package
    ``spsoipf_against`` (a copy in a temporary folder: its modules import each other
    relatively) -> a namespace of its ``modules`` (keys of LAYOUT)."""
    root = Path(tempfile.mkdtemp(prefix='spsoipf_against_'))
    shutil.copytree(Path(checkout) / 'spsoipf_ros' / 'core', root / 'spsoipf_against' / 'core')
    (root / 'spsoipf_against' / '__init__.py').touch()
    sys.path.insert(0, str(root))

    def module(name):
        try:
            return importlib.import_module(f'spsoipf_against.core.{LAYOUT[name]}')
        except ModuleNotFoundError:                  # a checkout of the flat layout
            return importlib.import_module(f'spsoipf_against.core.{name}')
    return SimpleNamespace(**{name: module(name) for name in modules})


def time_step(particles, obstacles, repeats, area, seed=0, core=THIS):
    """(median [us], p99 [us], tracks considered, mean near) of ``repeats`` planning steps
    of ``core``'s planner (after 5 to warm up), the robot among ``obstacles`` moving discs
    spread over ``area`` x ``area`` m."""
    rng = np.random.default_rng(seed)
    cfg = core.config.PlannerConfig(particles=particles)
    centers = rng.uniform(-area / 2, area / 2, (obstacles, 2))
    centers = centers[np.linalg.norm(centers, axis=1) > 1.0][:obstacles]
    while len(centers) < obstacles:
        extra = rng.uniform(-area / 2, area / 2, (obstacles, 2))
        centers = np.vstack([centers, extra[np.linalg.norm(extra, axis=1) > 1.0]])[:obstacles]
    tracks = core.types.Tracks(centers, rng.uniform(0.1, 0.4, obstacles),
                               rng.uniform(-0.5, 0.5, (obstacles, 2)))
    state = core.types.RobotState(0.0, 0.0, 0.0, 0.5, 0.0)
    swarm, times, near = None, [], []
    for i in range(repeats + 5):
        t0 = time.perf_counter()
        step = core.planner.plan(state, [20.0, 5.0], tracks, cfg, rng, swarm)
        dt = time.perf_counter() - t0
        swarm = step.swarm
        if i >= 5:
            times.append(dt)
            near.append(step.info['tracks_near'])
    t = np.array(times) * 1e6
    return np.median(t), np.percentile(t, 99), step.info['tracks_considered'], np.mean(near), t


@contextlib.contextmanager
def search_beside():
    """A guidance search looping in a thread while the block runs."""
    from spsoipf_ros.core.guidance.static_world import StaticWorld, route
    rng = np.random.default_rng(1)
    world = StaticWorld(rng.uniform(-10, 10, (400, 2)), rng.uniform(0.1, 0.3, 400),
                        np.zeros((0, 4)))
    stop = threading.Event()

    def loop():
        while not stop.is_set():
            route(world, (-9.5, -9.5), (9.5, 9.5), 0.25, 0.05, iterations=30, window=20.0,
                  prefer=0.3)
    thread = threading.Thread(target=loop, daemon=True)
    thread.start()
    try:
        yield
    finally:
        stop.set()
        thread.join()


@console('spsoipf-step-bench')
def main(argv=None):
    ap = argparse.ArgumentParser(prog='spsoipf-step-bench', description=__doc__.splitlines()[0])
    ap.add_argument('--repeats', type=number(int, 1), default=200)
    ap.add_argument('--area', type=number(float, 0.1), default=20.0,
                    help='side of the obstacle square [m]')
    ap.add_argument('--particles', type=number(int, 1), nargs='+', default=[16, 64, 256])
    ap.add_argument('--obstacles', type=number(int, 0), nargs='+', default=[10, 100, 1000])
    ap.add_argument('--beside-search', action='store_true',
                    help='time the steps while a guidance search loops in a thread')
    ap.add_argument('--loop', nargs='+', metavar='SCENARIO',
                    help='time the pure closed loop on these scenario files instead')
    ap.add_argument('--start-delay', type=number(float, 0.0), nargs='+', default=[0.0],
                    metavar='S',
                    help='with --loop: run each scenario with the robot starting S s late')
    ap.add_argument('--perception', choices=('tracks', 'scan', 'both'), default='tracks',
                    help='with --loop: what the planner perceives (core.sim.closed_loop)')
    ap.add_argument('--seeds', type=number(int, 1), default=1,
                    help='with --loop: seeds 0..N-1 each')
    ap.add_argument('--against', metavar='CHECKOUT',
                    help='time the step of this other checkout and of this one in turn')
    a = ap.parse_args(argv)
    if a.loop:
        return time_loop(a.loop, a.start_delay, a.perception, a.seeds)
    if a.against:
        return compare(a, load_core(a.against))
    with search_beside() if a.beside_search else contextlib.nullcontext():
        table(a)


def time_loop(paths, delays=(0.0,), perception='tracks', seeds=1):
    """Print simulated over wall time of core.sim.closed_loop.run on each scenario file, the
    run's outcome and the command speed at its end (at a collision: the contact's), for
    each start delay [s] (the robot standing while the walkers walk) and each seed below
    ``seeds``, the planner perceiving by ``perception``; then the outcomes per delay."""
    from spsoipf_ros.core.method.config import PARAMETERS
    from spsoipf_ros.core.sim.closed_loop import run
    from spsoipf_ros.core.sim.scenario import load_scenario
    from spsoipf_ros.ros.parameters import node_file_parameters
    from spsoipf_ros.tools.metrics import MOVING_CONTACT
    values = node_file_parameters('planner.yaml', 'spsoipf_planner')
    cfg = PlannerConfig(**{k: v for k, v in values.items() if k in PARAMETERS})
    print('| scenario | seed | start delay [s] | status | speed at the end [m/s] | '
          'simulated [s] | wall [s] | ms / tick | x real time |')
    print('|---|---:|---:|---|---:|---:|---:|---:|---:|')
    outcomes = {d: {} for d in delays}
    for path in paths:
        scn = load_scenario(path)
        run(scn, cfg, perception=perception)
        for delay, seed in itertools.product(delays, range(seeds)):
            t0 = time.perf_counter()
            world, decisions = run(scn, cfg, seed=seed, perception=perception,
                                   start_delay=delay)
            wall = time.perf_counter() - t0
            speed = abs(world.bodies[0].v)
            status = world.status + (' while driving' if world.status == 'collision'
                                     and speed > MOVING_CONTACT else '')
            outcomes[delay][status] = outcomes[delay].get(status, 0) + 1
            print(f'| {scn.name} | {seed} | {delay:g} | {world.status} | {speed:.2f} | '
                  f'{world.t:.1f} | {wall:.3f} | {1e3 * wall / max(len(decisions), 1):.2f} | '
                  f'{world.t / wall:.1f} |', flush=True)
    print('\n| start delay [s] | outcomes |\n|---:|---|')
    for delay, counts in outcomes.items():
        print(f'| {delay:g} | ' + ', '.join(f'{k} {v}' for k, v in sorted(counts.items()))
              + ' |')


def table(a):
    print('| particles | obstacles | considered | near (mean) | median [us] | p99 [us] |')
    print('|---:|---:|---:|---:|---:|---:|')
    for p in a.particles:
        for m in a.obstacles:
            med, p99, used, near, _ = time_step(p, m, a.repeats, a.area)
            print(f'| {p} | {m} | {used} | {near:.1f} | {med:.0f} | {p99:.0f} |', flush=True)



def side_by_side(times, other, this=THIS):
    """Median and p99 of ``times(core, round)`` (an array of times) for ``other`` and for
    ``this`` (modules), each taking ROUNDS turns, alternately (a noisy machine slows both
    alike): ((median, p99) of other, (median, p99) of this)."""
    runs = {'against': [], 'this': []}
    for r in range(ROUNDS):
        for name in ('against', 'this') if r % 2 == 0 else ('this', 'against'):
            runs[name].append(times(other if name == 'against' else this, r))
    return tuple((np.median(t), np.percentile(t, 99)) for t in
                 (np.concatenate(runs[k]) for k in ('against', 'this')))


def compare(a, other):
    """Print median and p99 [us] of the step of ``other`` (modules) and of this version,
    each taking ROUNDS turns of ``repeats / ROUNDS`` steps, alternately."""
    print('| particles | obstacles | against: median / p99 [us] | this: median / p99 [us] '
          '| this / against (median) |')
    print('|---:|---:|---:|---:|---:|')
    per = max(1, a.repeats // ROUNDS)
    for p in a.particles:
        for m in a.obstacles:
            (ma, pa), (mt, pt) = side_by_side(
                lambda core, r: time_step(p, m, per, a.area, core=core)[-1], other)
            print(f'| {p} | {m} | {ma:.0f} / {pa:.0f} | {mt:.0f} / {pt:.0f} | '
                  f'{mt / ma:.2f} |', flush=True)


if __name__ == '__main__':
    main()
