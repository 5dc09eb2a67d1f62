"""``spsoipf-run SCENARIO [--seed N] [--out DIR] [--perception tracks|scan|both] [--bag DIR]
[--animate] [--json] [-p name:=value ...]``: the planner node and the fake world in closed
loop (tools.run_scenario; a scenario with several robots: a planner process per robot,
tools.run_fleet). Prints a summary and writes ``DIR/<scenario>.csv`` (one per robot in a
fleet), ``.png`` and ``.json`` (the whole record)."""
import argparse
import json
import os
import pathlib
import sys

from spsoipf_ros.cli import console, number, overrides
from spsoipf_ros.core.sim.closed_loop import PERCEPTIONS
from spsoipf_ros.core.sim.scenario import load_scenario
from spsoipf_ros.ros.parameters import checked_planner_values
from spsoipf_ros.tools.run_scenario import run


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
        from spsoipf_ros.tools.animate import Recording
        recording = Recording()
    result = run(a.scenario, params, a.seed, csv, world_params={'perception': a.perception},
                 bag=a.bag, record=recording)
    result.update(tick_percentiles(result['tick_ms']))
    from spsoipf_ros.tools.plot import plot_runs, read_trajectory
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
    robot (tools.run_fleet); one CSV per robot, one picture of them all; the record."""
    from spsoipf_ros.tools.plot import plot_runs, read_trajectory
    from spsoipf_ros.tools.run_fleet import run as run_fleet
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
