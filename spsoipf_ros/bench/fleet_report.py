"""The benchmark's summary of runs with several robots: per planner and family, fleet
success, collisions between robots and others, makespan and arrival against the
straight-line times, path lengths against the straight lines, deadlocks."""
from collections import defaultdict

import numpy as np

from spsoipf_ros.bench.cells import fmt
from spsoipf_ros.core.method.config import PARAMETERS


def fleet_runs(rows):
    """{(planner, family, scenario, seed): [rows of its robots]} of the fleet rows."""
    runs = defaultdict(list)
    for r in rows:
        if r['robot']:
            runs[(r['planner'], r['family'], r['scenario'], r['seed'])].append(r)
    return runs


def fleet_table(rows):
    """Markdown table per planner and family of fleet runs: runs, fleet success (every
    robot arrived), robots in robot-robot collisions, in other collisions, of them while
    driving, makespan (the last arrival) over the longest straight-line time and mean
    arrival over each robot's straight-line time (medians over successful runs; the
    worst), the sum of path lengths over the sum of straight lines, deadlocks (runs with
    a robot stuck, bench.report.stuck) and the tick time (median p50). Straight lines end
    at the goal tolerance, at the default top speed."""
    groups = defaultdict(list)
    for (planner, fam, _, _), robots in fleet_runs(rows).items():
        groups[(planner, fam)].append(robots)
    if not groups:
        return ''
    top = PARAMETERS['max_linear_velocity'].default
    lines = ['| planner | family | runs | fleet success | robot-robot collisions | other '
             'collisions | moving contacts | makespan / straight | worst | mean arrival / '
             'straight | path / straight | deadlocks | tick p50 [ms] |',
             '|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|']
    for (planner, fam), runs in sorted(groups.items()):
        ok = [rs for rs in runs if all(r['success'] for r in rs)]
        makespan = [max(r['time_s'] for r in rs) / max(r['straight_s'] for r in rs)
                    for rs in ok]
        arrival = [np.mean([r['time_s'] / r['straight_s'] for r in rs]) for rs in ok]
        path = [sum(r['path_length_m'] for r in rs) / (top * sum(r['straight_s'] for r in rs))
                for rs in ok]
        robots = [r for rs in runs for r in rs]
        lines.append(
            f'| {planner} | {fam} | {len(runs)} | {len(ok)}/{len(runs)} | '
            f'{sum(r["robot_contact"] for r in robots)} | '
            f'{sum(r["collision"] and not r["robot_contact"] for r in robots)} | '
            f'{sum(r["moving_contact"] for r in robots)} | '
            f'{fmt(np.median(makespan) if ok else None)} | '
            f'{fmt(max(makespan) if ok else None)} | '
            f'{fmt(np.median(arrival) if ok else None)} | '
            f'{fmt(np.median(path) if ok else None)} | '
            f'{sum(any(r["stuck"] for r in rs) for rs in runs)} | '
            f'{fmt(np.nanmedian([r["tick_ms_p50"] for r in robots]))} |')
    return '\n'.join(lines)
