"""The benchmark's outputs: results.csv, summary.md and the figures, from the runs."""
import csv
import math
import pathlib
import re
from collections import defaultdict

import numpy as np

from spsoipf_ros.bench.cells import fmt
from spsoipf_ros.bench.fleet_report import fleet_table
from spsoipf_ros.bench.planners import control_period
from spsoipf_ros.cli import console
from spsoipf_ros.core.guidance.static_world import StaticWorld, shortest_path
from spsoipf_ros.core.method.config import PARAMETERS
from spsoipf_ros.core.sim.scenario import ObstacleMotion
from spsoipf_ros.tools.metrics import people_metrics, trajectory_metrics
from spsoipf_ros.tools.plot import plot_runs, read_trajectory

TRACKING = ('pos_rmse', 'vel_rmse', 'vel_unknown', 'missed', 'false', 'id_switches')
"""Tracking quality of laser runs (tools.metrics.tracking_metrics), as columns track_*."""
COLUMNS = ('scenario', 'family', 'planner', 'seed', 'robot', 'perception', 'status', 'success',
           'collision', 'timeout', 'time_s', 'path_length_m', 'optimal_length_m',
           'min_clearance_m', 'contact_speed', 'moving_contact', 'min_moving_clearance_m',
           'intimate_s', 'mean_abs_w', 'tv_w', 'jerk', 'acc_v', 'acc_w', 'ticks', 'tick_ms_p50',
           'tick_ms_p99', 'tick_ms_max', 'tick_late_ms_p99', 'callback_ms_p99', 'straight_s',
           'robot_contact', 'stuck', 'wall_s') + tuple(f'track_{k}' for k in TRACKING)


def family(name):
    """A scenario's family: its name without a trailing ``_<number>`` (clutter_07 ->
    clutter)."""
    return re.sub(r'_\d+$', '', name)


def optimal_length(scn, robot=None):
    """Shortest collision-free path length [m] of a robot (a RobotSpec, default the first)
    from its start to its goal tolerance circle among the static obstacles and map cells,
    inflated by its radius (inf if none). The last leg of a shortest path runs straight
    into the goal, so reaching the circle saves exactly the tolerance."""
    r = robot or scn.robots[0]
    _, length = shortest_path(StaticWorld.from_scenario(scn), r.start[:2], r.goal, r.radius)
    return max(0.0, length - r.goal_tolerance) if math.isfinite(length) else math.inf


def straight_time(robot):
    """Time [s] a robot (RobotSpec) needs to its goal tolerance circle in a straight line
    at the default top speed."""
    top = PARAMETERS['max_linear_velocity'].default
    return max(0.0, float(np.hypot(*(robot.goal - robot.start[:2]))) - robot.goal_tolerance) \
        / top


TICK_SERIES = ('tick_ms', 'tick_late_ms', 'callback_ms')
"""Per-tick series [ms] of a run's outcome: the tick's time to the command, how late it
started, the whole callback's time (ros.planner_node.PlannerNode.on_tick)."""


def robot_runs(scn, out):
    """[(RobotSpec or None, its outcome, {series: per-tick values [ms]})] of a run's
    outcome: the one robot's (None), or each of a fleet's (their tick times alone)."""
    if not scn.fleet:
        return [(None, out, {k: out.get(k, []) for k in TICK_SERIES})]
    robots = out.get('robots') or {}
    ticks = out.get('ticks') or {}
    return [(r, robots.get(r.name, {'status': out.get('status', 'error')}),
             {'tick_ms': ticks.get(r.name, [])}) for r in scn.robots]


STUCK_WINDOW, STUCK_DISTANCE = 10.0, 0.3
"""A robot that timed out having moved less than STUCK_DISTANCE [m] in its last
STUCK_WINDOW [s] was stuck (a deadlock, with others)."""


def stuck(traj, status):
    if status != 'timeout' or traj is None or not len(traj):
        return False
    last = traj[traj[:, 0] >= traj[-1, 0] - STUCK_WINDOW]
    return bool(np.sum(np.hypot(*np.diff(last[:, 1:3], axis=0).T)) < STUCK_DISTANCE)


def percentile(values, q):
    return float(np.percentile(values, q)) if len(values) else math.nan


def result_rows(results, trajectory_dir, perception='tracks'):
    """One dict per run with :data:`COLUMNS` (track_* NaN unless a laser was simulated)."""
    optimal = {}
    rows = []
    for scn, planner, seed, whole in results:
        trajs = {}
        for robot, out, ticks in robot_runs(scn, whole):
            key = (scn.name, robot and robot.name)
            if key not in optimal:
                optimal[key] = optimal_length(scn, robot)
            name = f'{scn.name}__{planner}__s{seed}' + (f'__{robot.name}' if robot else '')
            path = pathlib.Path(trajectory_dir) / f'{name}.csv'
            traj = trajs[robot and robot.name] = read_trajectory(path) if path.exists() \
                else None
            rows.append(_row(scn, robot, planner, seed, perception, out, traj, ticks,
                             optimal[key], whole.get('tracking', {})))
            rows[-1]['wall_s'] = float(whole.get('wall_s', math.nan))
        if scn.fleet:
            mark_robot_contacts(scn, rows[-len(scn.robots):], trajs)
    return rows


def _row(scn, robot, planner, seed, perception, out, traj, series, optimal, tracking):
    """One row of results.csv: a robot's (None: the one robot's) run; series: its per-tick
    values (:data:`TICK_SERIES`)."""
    status = out.get('status', 'error')
    ticks = series.get('tick_ms', [])
    metrics = trajectory_metrics(traj, control_period(planner.split('+')[0])) \
        if traj is not None else {}
    if traj is not None:
        metrics.update(people_metrics(scn, traj, status == 'collision',
                                      robot and robot.radius))
    return dict(
        scenario=scn.name, family=family(scn.name), planner=planner,
        perception=perception, seed=seed, robot=robot.name if robot else '',
        status=status, success=status == 'success', collision=status == 'collision',
        timeout=status == 'timeout', time_s=out.get('time', math.nan),
        path_length_m=metrics.get('path_length_m', math.nan),
        optimal_length_m=optimal,
        min_clearance_m=out.get('min_clearance') if out.get('min_clearance') is not None
        else math.inf,
        mean_abs_w=metrics.get('mean_abs_w', math.nan), tv_w=metrics.get('tv_w', math.nan),
        jerk=metrics.get('jerk', math.nan), acc_v=metrics.get('acc_v', math.nan),
        acc_w=metrics.get('acc_w', math.nan), ticks=len(ticks),
        contact_speed=metrics.get('contact_speed', math.nan),
        moving_contact=metrics.get('moving_contact', False),
        min_moving_clearance_m=metrics.get('min_moving_clearance_m', math.nan),
        intimate_s=metrics.get('intimate_s', math.nan),
        tick_ms_p50=percentile(ticks, 50), tick_ms_p99=percentile(ticks, 99),
        tick_ms_max=max(ticks, default=math.nan),
        tick_late_ms_p99=percentile(series.get('tick_late_ms', []), 99),
        callback_ms_p99=percentile(series.get('callback_ms', []), 99),
        straight_s=straight_time(robot or scn.robots[0]), robot_contact=False,
        stuck=stuck(traj, status),
        **{f'track_{k}': float(tracking.get(k, math.nan)) for k in TRACKING})


def mark_robot_contacts(scn, rows, trajs):
    """Set robot_contact on the rows (one per robot of a fleet run, in order) of the robots
    whose collision was with another robot: at its last row another robot's disc, along
    its trajectory (held at its last row after it), touches its own."""
    for robot, row in zip(scn.robots, rows):
        traj = trajs.get(robot.name)
        if not row['collision'] or traj is None or not len(traj):
            continue
        t, p = traj[-1, 0], traj[-1, 1:3]
        for other in scn.robots:
            o = trajs.get(other.name)
            if other is robot or o is None or not len(o):
                continue
            at = np.array([np.interp(t, o[:, 0], o[:, k]) for k in (1, 2)])
            if np.hypot(*(at - p)) - robot.radius - other.radius <= 1e-3:
                row['robot_contact'] = True


def write_csv(rows, path):
    with open(path, 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f'{v:.4f}' if isinstance(v, float) else v) for k, v in r.items()
                        if k in COLUMNS})


def read_csv(path):
    """results.csv -> list of dicts with numbers and booleans parsed."""
    def parse(k, v):
        if k in ('success', 'collision', 'timeout', 'moving_contact', 'robot_contact', 'stuck'):
            return v == 'True'
        if k in ('seed', 'ticks'):
            return int(v)
        if k in ('scenario', 'family', 'planner', 'perception', 'status', 'robot'):
            return v
        return float(v)
    with open(path) as f:
        return [{k: parse(k, v) for k, v in r.items()} for r in csv.DictReader(f)]


def summary_table(rows):
    """Markdown table per planner and family: runs, success, collisions (and those while
    driving, tools.metrics.MOVING_CONTACT), timeouts, path over optimal and time (medians
    over successful runs), time in a moving obstacle's intimate zone, smoothness and tick
    time."""
    groups = defaultdict(list)
    for r in rows:
        groups[(r['planner'], r['family'])].append(r)
        groups[(r['planner'], 'all')].append(r)
    lines = ['| planner | family | runs | success | collisions | moving contacts | timeouts | '
             'length / optimal | time [s] | intimate [s] | tv_w [rad/s] | jerk [m/s^3] | '
             'tick p50 [ms] |',
             '|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|']
    planners = list(dict.fromkeys(r['planner'] for r in rows))
    families = sorted({r['family'] for r in rows}) + ['all']
    for p in planners:
        for fam in families:
            rs = groups.get((p, fam))
            if not rs:
                continue
            ok = [r for r in rs if r['success']]
            ratio = [r['path_length_m'] / r['optimal_length_m'] for r in ok
                     if 0 < r['optimal_length_m'] < math.inf]
            name = f'**{fam}**' if fam == 'all' else fam
            lines.append(
                f'| {p} | {name} | {len(rs)} | {len(ok) / len(rs):.0%} | '
                f'{sum(r["collision"] for r in rs)} | {sum(r["moving_contact"] for r in rs)} | '
                f'{sum(r["timeout"] for r in rs)} | '
                f'{fmt(np.median(ratio) if ratio else None, 3)} | '
                f'{fmt(np.median([r["time_s"] for r in ok]) if ok else None)} | '
                f'{fmt(np.nanmean([r["intimate_s"] for r in rs]))} | '
                f'{fmt(np.mean([r["tv_w"] for r in rs]))} | '
                f'{fmt(np.mean([r["jerk"] for r in rs]))} | '
                f'{fmt(np.nanmedian([r["tick_ms_p50"] for r in rs]))} |')
    return '\n'.join(lines)


def grouped(rows, keep):
    """[(planner, family label, rows)] of the ``rows`` that ``keep(row)`` holds for, per
    planner and family and per planner over all (labelled **all**, last)."""
    groups = defaultdict(list)
    for r in rows:
        if keep(r):
            groups[(r['planner'], r['family'])].append(r)
            groups[(r['planner'], 'all')].append(r)
    order = sorted(groups, key=lambda g: (g[0], g[1] == 'all', g[1]))
    return [(p, '**all**' if fam == 'all' else fam, groups[(p, fam)]) for p, fam in order]


def timing_table(rows):
    """Markdown table per planner and family of the control tick: its time to the command
    (p50 and p99 per run: the median over runs, and the worst run's p99; the longest tick
    of all), how late ticks started against their period (p99 per run: median and worst)
    and the whole callback's time, the views after the command included (p99 per run:
    the median)."""
    groups = grouped(rows, lambda r: r['ticks'])
    lines = ['| planner | family | runs | tick p50 [ms] | tick p99 [ms] | worst run p99 [ms] '
             '| longest [ms] | late p99 [ms] | worst run late p99 [ms] | callback p99 [ms] |',
             '|---|---|---:|---:|---:|---:|---:|---:|---:|---:|']
    for p, fam, rs in groups:
        def col(key):
            return [r[key] for r in rs]
        lines.append(
            f'| {p} | {fam} | {len(rs)} | '
            f'{fmt(np.nanmedian(col("tick_ms_p50")))} | '
            f'{fmt(np.nanmedian(col("tick_ms_p99")))} | {fmt(np.nanmax(col("tick_ms_p99")))} '
            f'| {fmt(np.nanmax(col("tick_ms_max")))} | '
            f'{fmt(np.nanmedian(col("tick_late_ms_p99")))} | '
            f'{fmt(np.nanmax(col("tick_late_ms_p99")))} | '
            f'{fmt(np.nanmedian(col("callback_ms_p99")))} |')
    return '\n'.join(lines) if groups else ''


def tracking_table(rows):
    """Markdown table per planner and family of the laser tracks' quality: position and
    velocity RMSE of matched tracks (medians over runs; the velocity's where it was known),
    the share of matches whose velocity was not yet known, missed and false tracks per
    scan and id switches (means)."""
    groups = grouped(rows, lambda r: math.isfinite(r['track_pos_rmse']))
    lines = ['| planner | family | runs | position RMSE [m] | velocity RMSE [m/s] | '
             'velocity unknown | missed / scan | false / scan | id switches / run |',
             '|---|---|---:|---:|---:|---:|---:|---:|---:|']
    for p, fam, rs in groups:
        lines.append(
            f'| {p} | {fam} | {len(rs)} | '
            f'{fmt(np.nanmedian([r["track_pos_rmse"] for r in rs]), 3)} | '
            f'{fmt(np.nanmedian([r["track_vel_rmse"] for r in rs]), 3)} | '
            f'{fmt(np.nanmean([r["track_vel_unknown"] for r in rs]), 3)} | '
            f'{fmt(np.mean([r["track_missed"] for r in rs]), 3)} | '
            f'{fmt(np.mean([r["track_false"] for r in rs]), 3)} | '
            f'{fmt(np.mean([r["track_id_switches"] for r in rs]), 1)} |')
    return '\n'.join(lines) if groups else ''


def fault_table(rows):
    """Markdown fault matrix: per planner, fault and level (labels ``planner+fault=level``;
    plain labels are the fault-free baseline), runs, success, collisions, timeouts."""
    groups = defaultdict(list)
    for r in rows:
        planner, _, fault = r['planner'].partition('+')
        groups[(planner, fault or 'none')].append(r)
    lines = ['| planner | fault | runs | success | collisions | moving contacts | timeouts | '
             'time [s] |', '|---|---|---:|---:|---:|---:|---:|---:|']
    for (planner, fault), rs in groups.items():
        ok = [r['time_s'] for r in rs if r['success']]
        lines.append(f'| {planner} | {fault} | {len(rs)} | {len(ok) / len(rs):.0%} | '
                     f'{sum(r["collision"] for r in rs)} | '
                     f'{sum(r["moving_contact"] for r in rs)} | {sum(r["timeout"] for r in rs)} | '
                     f'{fmt(np.median(ok) if ok else None)} |')
    return '\n'.join(lines)


def write_figures(results, out):
    """One figure per scenario: every planner's path of seed 0 (without faults) over the
    obstacles; in a fleet, every robot's path, of the first planner."""
    chosen = {}
    for scn, planner, seed, _ in results:
        if '+' in planner or seed != 0 or (scn.fleet and scn.name in chosen):
            continue
        for robot in scn.robots if scn.fleet else [None]:
            name = f'{scn.name}__{planner}__s{seed}' + (f'__{robot.name}' if robot else '')
            path = pathlib.Path(out) / 'trajectories' / f'{name}.csv'
            if path.exists():
                label = f'{planner} {robot.name}' if robot else planner
                chosen.setdefault(scn.name, (scn, {}))[1][label] = read_trajectory(path)
    for name, (scn, trajs) in chosen.items():
        plot_runs(scn, trajs, pathlib.Path(out) / f'{name}.png')


def write_report(results, skipped, out, wall_s, jobs, perception='tracks', note=''):
    """Write results.csv, summary.md and the figures into ``out``; returns the summary
    (``note``, if any, after its first paragraph)."""
    out = pathlib.Path(out)
    rows = result_rows(results, out / 'trajectories', perception)
    write_csv(rows, out / 'results.csv')
    write_figures(results, out)
    errors = [f'- {scn.name} / {planner} / s{seed}: {o.get("status")} {o.get("reason", "")}'
              for scn, planner, seed, o in results
              if o.get('status') not in ('success', 'collision', 'timeout')]
    text = [f'# Benchmark summary\n\n{len(rows)} runs in {wall_s:.0f} s wall with {jobs} '
            f'jobs, perception `{perception}`. Length / optimal and time are medians over '
            'the successful runs; optimal is the shortest path among the static obstacles '
            'to the goal tolerance.\n', *([note + '\n'] if note else []), summary_table(rows)]
    timing = timing_table(rows)
    if timing:
        text.append('\n## Control tick\n' + timing)
    tracking = tracking_table(rows)
    if tracking:
        text.append('\n## Laser tracks against the truth\n' + tracking)
    fleets = fleet_table(rows)
    if fleets:
        text.append('\n## Fleets\nOne row per robot in results.csv; here per fleet run.\n\n'
                    + fleets)
    if any('+' in r['planner'] for r in rows):
        text.append('\n## Fault matrix\n' + fault_table(rows))
    if errors:
        text.append('\n## Runs that did not finish\n' + '\n'.join(errors))
    if skipped:
        text.append('\n## Skipped scenario files\n' + '\n'.join(
            f'- {p}: {why}' for p, why in skipped.items()))
    summary = '\n'.join(text) + '\n'
    (out / 'summary.md').write_text(summary)
    return summary


def arrival_time(scn, traj):
    """Time [s] of the first trajectory row (T, 6) within the goal tolerance, or None if
    there is none or the robot's disc overlaps an obstacle or a map cell before it (rows
    no more than 0.02 s apart, as the oracle writes them)."""
    near = np.hypot(traj[:, 1] - scn.goal[0], traj[:, 2] - scn.goal[1]) \
        <= scn.goal_tolerance + 1e-6
    if not near.any():
        return None
    rows = traj[:int(np.argmax(near)) + 1]
    clear = StaticWorld.from_scenario(scn).clearance(rows[:, 1:3])
    radii = np.array([o.radius for o in scn.obstacles])
    motion = ObstacleMotion(scn.obstacles)
    for t, x, y in rows[:, :3]:
        if scn.obstacles:
            gap = np.hypot(*(motion.at(t) - (x, y)).T) - radii
            clear = np.minimum(clear, gap.min())
    if np.min(clear) < scn.robot_radius - 1e-3:
        return None
    return float(rows[-1, 0])


def oracle_table(rows, scenarios, oracle_dir):
    """Markdown table per planner against the oracle's runs (``oracle_dir``/<scenario>__*.csv,
    a reference planner's runs, named as ours): success on the scenarios the oracle
    solves (a collision-free arrival in time: runs that cross a map cell, which the oracle
    does not model, do not count), and arrival time over the oracle's (median, 90th
    percentile, worst)."""
    best = {}
    for name, scn in scenarios.items():
        times = [t for f in pathlib.Path(oracle_dir).glob(f'{name}__*.csv')
                 if (t := arrival_time(scn, read_trajectory(f))) is not None
                 and t <= scn.time_limit]
        if times:
            best[name] = min(times)
    lines = [f'Oracle solves {len(best)} of {len(scenarios)} scenarios.\n',
             '| planner | runs on oracle-solved | success | time / oracle median | p90 | worst '
             '| runs within 1.25x |', '|---|---:|---:|---:|---:|---:|---:|']
    for p in dict.fromkeys(r['planner'] for r in rows):
        rs = [r for r in rows if r['planner'] == p and r['scenario'] in best]
        ratio = [r['time_s'] / best[r['scenario']] for r in rs if r['success']]
        q = (lambda x: fmt(percentile(ratio, x))) if ratio else (lambda x: '-')
        lines.append(f'| {p} | {len(rs)} | {len(ratio) / max(1, len(rs)):.0%} | {q(50)} | '
                     f'{q(90)} | {q(100)} | {sum(x <= 1.25 for x in ratio)} |')
    return '\n'.join(lines)


@console('spsoipf-bench-vs-oracle')
def main(argv=None):
    """``spsoipf-bench-vs-oracle SCENARIO_DIR RESULTS_DIR ORACLE_DIR``: print the oracle
    comparison of a benchmark's results.csv."""
    import argparse

    from spsoipf_ros.core.sim.scenario import load_scenarios
    ap = argparse.ArgumentParser(prog='spsoipf-bench-vs-oracle',
                                 description=main.__doc__.split('\n')[0])
    ap.add_argument('scenarios')
    ap.add_argument('results', help='output folder of spsoipf-bench')
    ap.add_argument('oracle', help='output folder of oracle.py')
    a = ap.parse_args(argv)
    scenarios = {s.name: s for s in load_scenarios([a.scenarios])[0].values()}
    print(oracle_table(read_csv(pathlib.Path(a.results) / 'results.csv'), scenarios, a.oracle))
    return 0
