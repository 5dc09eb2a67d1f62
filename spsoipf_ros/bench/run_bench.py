"""The benchmark: planners x scenarios x seeds, each run the planner node driving the fake
world in lockstep, J processes side by side, each in its own ROS domain.

``spsoipf-bench SCENARIO_OR_DIR... [--planner NAME]... [--seeds N] [--jobs J]
[--perception tracks|scan|both] [--realtime] [--bag] [--animate SCENARIO]...
[--fault NAME=L1,L2]... --out DIR``
writes DIR/results.csv (one row per run, per robot in a fleet),
DIR/trajectories/<scenario>__<planner>__s<seed>.csv (``__<robot>`` appended in a fleet),
DIR/summary.md and one figure per scenario, DIR/<scenario>.png. A scenario with several
robots runs the fake world and one planner process per robot (tools.run_fleet); --bag and
--animate are for one-robot scenarios.
"""
import argparse
import multiprocessing
import os
import pathlib
import shutil
import signal
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed

from spsoipf_ros.bench.planners import PLANNERS, control_period, planner_overrides
from spsoipf_ros.cli import INTERRUPTED, console, number
from spsoipf_ros.core.sim.closed_loop import PERCEPTIONS
from spsoipf_ros.core.sim.scenario import load_scenario, load_scenarios

_DOMAIN = {}
FAULTS = ('odom_noise', 'track_noise', 'track_dropout', 'message_delay', 'cmd_loss',
          'scan_noise', 'scan_dropout')


def _init_worker(domains):
    signal.signal(signal.SIGINT, signal.SIG_IGN)   # Ctrl-C is run_all's to handle
    _DOMAIN['id'] = domains.get()
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')


def _run_one(*args):
    """:func:`_run_once` in a worker; an exception comes back as a RuntimeError naming it
    (some of rclpy's cannot be unpickled, which would break the whole pool)."""
    try:
        return _run_once(*args)
    except Exception as exc:
        raise RuntimeError(f'{type(exc).__name__}: {exc}') from None


def _run_once(scenario_path, planner, seed, trajectory_file, wall_timeout, fault, perception,
              realtime, bag, gif):
    from spsoipf_ros.tools.animate import Recording
    from spsoipf_ros.tools.run_scenario import run
    t0 = time.monotonic()
    world = {'perception': perception, 'lockstep_period': control_period(planner)}
    if fault is not None:
        world.update({fault[0]: fault[1], 'fault_seed': seed})
    if load_scenario(scenario_path).fleet:          # a planner process per robot
        from spsoipf_ros.tools.run_fleet import run as run_fleet
        return run_fleet(scenario_path, planner_overrides(planner), seed, trajectory_file,
                         wall_timeout=wall_timeout, domain_id=_DOMAIN.get('id'),
                         world_params=world, realtime=realtime)
    recording = Recording() if gif else None
    out = run(scenario_path, planner_overrides(planner), seed, trajectory_file,
              wall_timeout=wall_timeout, domain_id=_DOMAIN.get('id'), world_params=world,
              realtime=realtime, bag=bag, record=recording)
    if gif:
        recording.write(load_scenario(scenario_path), trajectory_file, gif)
    out['wall_s'] = time.monotonic() - t0
    return out


class Progress:
    """A one-line progress bar on a terminal stream: runs done, running, left."""

    def __init__(self, total, jobs, stream=sys.stderr):
        self.total, self.jobs, self.stream, self.t0 = total, jobs, stream, time.monotonic()
        self.done = 0

    def update(self, done, note=''):
        self.done = done
        running = min(self.jobs, self.total - done)
        width = 30
        fill = int(width * done / max(1, self.total))
        secs = int(time.monotonic() - self.t0)
        self.stream.write(f'\r[{"#" * fill}{"." * (width - fill)}] {done}/{self.total} done, '
                          f'{running} running, {self.total - done - running} left, '
                          f'{secs // 60}m{secs % 60:02d}s {note[:40]:<40}')
        self.stream.flush()

    def close(self):
        self.stream.write('\n')


def label(planner, fault):
    """The run's planner column: the planner, with the fault injected if any
    (``spsoipf+cmd_loss=0.2``)."""
    return planner if fault is None else f'{planner}+{fault[0]}={fault[1]:g}'


def run_all(scenarios, planners, seeds, jobs, out, domain_base, wall_timeout=600.0,
            progress=True, faults=(None,), perception='tracks', realtime=False, bags=False,
            animate=()):
    """Run every (scenario, planner, fault, seed); returns [(Scenario, label, seed,
    outcome)] with :func:`label`.

    scenarios: {path: Scenario}; faults: None (no fault) or (fake-world parameter, level);
    perception: what the fake world tells the planner (core.sim.closed_loop.PERCEPTIONS);
    realtime: the world runs at wall-clock rate instead of in lockstep; bags: record each
    run as a rosbag2 (MCAP) into out/bags/<scenario>__<planner>__s<seed>; animate:
    scenario names whose runs are also written as GIFs, out/<scenario>__<planner>__s<seed>.gif;
    the trajectories go to out/trajectories/. A run that raises is recorded with status
    'error' and the reason. Ctrl-C runs no more: the runs under way end (a second Ctrl-C
    stops them at once) and those done are returned. Returns (results, runs not done)."""
    traj_dir, bag_dir = pathlib.Path(out) / 'trajectories', pathlib.Path(out) / 'bags'
    traj_dir.mkdir(parents=True, exist_ok=True)
    if bags:
        bag_dir.mkdir(exist_ok=True)
    tasks = [(path, scn, planner, fault, seed) for path, scn in scenarios.items()
             for planner in planners for fault in faults for seed in range(seeds)]
    ctx = multiprocessing.get_context('spawn')
    domains = ctx.Queue()
    for i in range(jobs):
        domains.put(domain_base + i)
    bar = Progress(len(tasks), jobs) if progress else None
    results = []
    with ProcessPoolExecutor(jobs, mp_context=ctx, initializer=_init_worker,
                             initargs=(domains,)) as pool:
        futures = {}
        for path, scn, planner, fault, seed in tasks:
            name = f'{scn.name}__{label(planner, fault)}__s{seed}'
            bag = str(bag_dir / name) if bags else None
            if bags and pathlib.Path(bag).exists():
                shutil.rmtree(bag)                  # a bag folder must be new
            gif = str(pathlib.Path(out) / f'{name}.gif') if scn.name in animate else None
            futures[pool.submit(_run_one, str(path), planner, seed,
                                str(traj_dir / f'{name}.csv'), wall_timeout, fault,
                                perception, realtime, bag, gif)] = (scn, label(planner, fault),
                                                                      seed)
        pending, interrupts = set(futures), 0
        while pending:
            try:
                for fut in as_completed(pending):
                    pending.discard(fut)
                    scn, planner, seed = futures[fut]
                    try:
                        outcome = fut.result()
                    except Exception as exc:      # a crashed run is a result, not the end
                        outcome = {'status': 'error',
                                   'reason': f'{type(exc).__name__}: {exc}'}
                    results.append((scn, planner, seed, outcome))
                    if bar:
                        bar.update(len(results), f'{scn.name} {planner} s{seed}: '
                                   f'{outcome["status"]}')
            except KeyboardInterrupt:
                interrupts += 1
                pending = stop(pool, pending, interrupts)
    if bar:
        bar.close()
    order = {(s.name, label(p, f), k): i for i, (_, s, p, f, k) in enumerate(tasks)}
    done = sorted(results, key=lambda r: order[(r[0].name, r[1], r[2])])
    return done, len(tasks) - len(done)


def stop(pool, pending, interrupts):
    """Ctrl-C number ``interrupts`` during the runs: the first cancels those not started
    and lets those under way end; the second ends those at once. Returns what is still to
    wait for."""
    if interrupts > 1:
        for proc in multiprocessing.active_children():
            proc.terminate()
        pool.shutdown(wait=False, cancel_futures=True)
        return set()
    waiting = {f for f in pending if not f.cancel()}
    print(f'\ninterrupted: {len(pending) - len(waiting)} runs not started; waiting for the '
          f'{len(waiting)} under way (Ctrl-C again to stop them)', file=sys.stderr)
    return waiting


@console('spsoipf-bench')
def main(argv=None):
    ap = argparse.ArgumentParser(prog='spsoipf-bench', description=__doc__.splitlines()[0])
    ap.add_argument('scenarios', nargs='+', metavar='SCENARIO_OR_DIR')
    ap.add_argument('--planner', action='append', dest='planners',
                    help=f'planner to run (repeatable; default all: {", ".join(PLANNERS)}); '
                    'NAME:param=value,... runs a variant (spsoipf:control_frequency=20; in '
                    'lockstep the world then steps the variant\'s control period)')
    ap.add_argument('--seeds', type=number(int, 1), default=1, help='seeds 0..N-1 (default 1)')
    ap.add_argument('--jobs', type=number(int, 1), default=os.cpu_count() or 1)
    ap.add_argument('--out', required=True, help='output folder')
    ap.add_argument('--domain-base', type=int, default=int(os.environ.get(
        'SPSOIPF_BENCH_DOMAIN', '210')), help='ROS domain of the first job; job i uses base+i')
    ap.add_argument('--no-progress', action='store_true')
    ap.add_argument('--perception', choices=PERCEPTIONS, default='tracks',
                    help='what the fake world tells the planner: obstacle tracks and the map '
                    '(default), only a simulated laser (scan), or both')
    ap.add_argument('--realtime', action='store_true',
                    help='run the world at wall-clock rate, not in lockstep with the planner '
                    '(a run takes its simulated time; tick lateness then means what it would '
                    'on a robot); use at most one job per core')
    ap.add_argument('--bag', action='store_true', help='record each run as a rosbag2 '
                    '(MCAP) into OUT/bags/<scenario>__<planner>__s<seed>')
    ap.add_argument('--animate', action='append', default=[], metavar='SCENARIO',
                    help='also write the runs of this scenario (by name) as GIFs '
                    '(repeatable)')
    ap.add_argument('--fault', action='append', default=[], metavar='NAME=L1,L2',
                    help='also run with a fake-world fault at these levels (repeatable): '
                    + ', '.join(FAULTS))
    a = ap.parse_args(argv)
    faults = [None]
    for spec in a.fault:
        name, _, levels = spec.partition('=')
        try:
            if name not in FAULTS:
                raise ValueError(f'unknown fault {name!r}')
            faults += [(name, float(v)) for v in levels.split(',')]
        except ValueError as exc:
            ap.error(f'--fault {spec}: {exc} (expected NAME=L1,L2 with NAME one of '
                     f'{", ".join(FAULTS)})')
    planners = a.planners or list(PLANNERS)
    try:
        for p in planners:
            planner_overrides(p)
    except ValueError as exc:
        ap.error(str(exc))
    if not (0 <= a.domain_base and a.domain_base + a.jobs - 1 <= 232):
        ap.error('--domain-base: domains must lie in 0..232')
    scenarios, skipped = load_scenarios(a.scenarios)
    for path, reason in skipped.items():
        print(f'skipped {path}: {reason}', file=sys.stderr)
    if not scenarios:
        raise ValueError('no scenario to run' + (' (each skipped, above)' if skipped else ''))
    from spsoipf_ros.bench.report import write_report
    t0 = time.monotonic()
    results, left = run_all(scenarios, planners, a.seeds, a.jobs, a.out, a.domain_base,
                            progress=not a.no_progress, faults=faults,
                            perception=a.perception, realtime=a.realtime, bags=a.bag,
                            animate=set(a.animate))
    note = f'Interrupted: {left} of {len(results) + left} runs not done.' if left else ''
    summary = write_report(results, skipped, a.out, wall_s=time.monotonic() - t0,
                           jobs=a.jobs, perception=a.perception, note=note)
    print(summary)
    return INTERRUPTED if left else 0


if __name__ == '__main__':
    sys.exit(main())
