"""spsoipf-bench end to end: runs through the nodes in two processes, outputs, skipped files,
and its numbers against the shared referee."""
import csv
import os

import numpy as np
import pytest
from referee import ONE_STEP, referee

from spsoipf_ros.bench.report import read_csv
from spsoipf_ros.bench.run_bench import main


def test_bench_writes_results_figures_and_matches_the_referee(scenario_dir, tmp_path, capsys):
    bad = tmp_path / 'broken.yaml'
    bad.write_text('name: broken\nrobot: {start: [0, 0, 0], radius: 0.2}\ngoal: [1, 0]\n'
                   'colour: red\n')
    worker = os.environ.get('PYTEST_XDIST_WORKER', 'gw0')[2:] or '0'
    out = tmp_path / 'out'
    files = [scenario_dir / 'gnron.yaml', scenario_dir / 'crossing_walker.yaml']
    assert main([*map(str, files), str(bad), '--planner', 'spsoipf', '--planner', 'pso', '--bag',
                 '--animate', 'gnron',
                 '--jobs', '2', '--out', str(out), '--no-progress',
                 '--domain-base', str(201 + 2 * int(worker))]) == 0
    err = capsys.readouterr().err
    assert 'broken.yaml' in err and 'colour' in err        # skipped, with the reason
    rows = read_csv(out / 'results.csv')
    assert {(r['scenario'], r['planner']) for r in rows} == {
        (s, p) for s in ('gnron', 'crossing_walker') for p in ('spsoipf', 'pso')}
    with open(out / 'results.csv') as f:
        assert csv.DictReader(f).fieldnames[:4] == ['scenario', 'family', 'planner', 'seed']
    for r in rows:
        assert r['success'], r
        assert 1.0 <= r['path_length_m'] / r['optimal_length_m'] < 1.2
        assert r['ticks'] > 10 and r['tick_ms_p50'] > 0
        assert r['callback_ms_p99'] >= r['tick_ms_p50']       # the views after the command
    assert (out / 'gnron.png').stat().st_size > 10000
    assert (out / 'bags' / 'gnron__pso__s0' / 'metadata.yaml').exists()
    assert (out / 'gnron__spsoipf__s0.gif').stat().st_size > 10000
    assert not (out / 'crossing_walker__spsoipf__s0.gif').exists()
    summary = (out / 'summary.md').read_text()
    assert 'broken.yaml' in summary
    for planner in ('spsoipf', 'pso'):           # the summary's numbers are the rows'
        mine = [r for r in rows if r['planner'] == planner]
        cells = summary_cells(summary, planner, '**all**')
        assert int(cells['runs']) == len(mine)
        assert float(cells['success'].rstrip('%')) == pytest.approx(
            100 * sum(r['success'] for r in mine) / len(mine))
        assert float(cells['time [s]']) == pytest.approx(
            np.median([r['time_s'] for r in mine if r['success']]), abs=0.01)
    judged = referee(files, out / 'trajectories', tmp_path)
    if judged is None:
        pytest.skip('the shared referee is not on this machine')
    assert len(judged) == len(rows)
    ours = {(r['scenario'], r['planner']): r for r in rows}
    for j in judged:
        r = ours[(j['scenario'], j['planner'])]
        assert j['success'] == r['success'] and j['collision'] == r['collision']
        assert j['time'] == pytest.approx(r['time_s'], abs=ONE_STEP['time'])
        assert j['path_length'] == pytest.approx(r['path_length_m'], abs=ONE_STEP['path'])
        assert j['tv_w'] == pytest.approx(r['tv_w'], rel=1e-3, abs=1e-4)
        assert j['mean_abs_w'] == pytest.approx(r['mean_abs_w'], rel=1e-3, abs=1e-4)


def summary_cells(summary, planner, family):
    """{column: cell} of the first summary.md table row for ``planner`` and ``family``."""
    lines = summary.splitlines()
    for i, line in enumerate(lines):
        cells = [c.strip() for c in line.strip('|').split('|')]
        if cells[:2] == [planner, family]:
            header = next(lines[j] for j in range(i, -1, -1) if lines[j].startswith(
                '| planner |'))
            return dict(zip([c.strip() for c in header.strip('|').split('|')], cells))
    raise AssertionError(f'no summary row for {planner} / {family}')


def test_oracle_table_reads_arrival_times_and_ratios(scenario_dir, tmp_path):
    from spsoipf_ros.bench.report import oracle_table
    from spsoipf_ros.core.sim.scenario import load_scenario
    scn = load_scenario(scenario_dir / 'gnron.yaml')
    t = [0.0, 5.0, 10.0]
    xs = [scn.start[0], scn.goal[0] - 1.0, scn.goal[0]]
    (tmp_path / 'gnron__oracleacc__s0.csv').write_text(
        't,x,y,yaw,v,w\n' + ''.join(f'{a},{b},{scn.goal[1]},0,0.8,0\n' for a, b in zip(t, xs)))
    rows = [dict(planner='mine', scenario='gnron', success=True, time_s=12.0),
            dict(planner='mine', scenario='gnron', success=False, time_s=60.0)]
    table = oracle_table(rows, {'gnron': scn, 'other': scn}, tmp_path)
    assert 'Oracle solves 1 of 2' in table
    assert '| mine | 2 | 50% | 1.20 | 1.20 | 1.20 | 1 |' in table


def test_an_oracle_run_through_an_obstacle_does_not_count():
    from spsoipf_ros.bench.report import arrival_time
    from spsoipf_ros.core.sim.scenario import parse_scenario
    scn = parse_scenario({'name': 'rock', 'robot': {'start': [0, 0, 0], 'radius': 0.2},
                          'goal': [4.0, 0.0],
                          'obstacles': [{'id': 'r', 'center': [2.0, 0.0], 'radius': 0.5}]})
    t = np.arange(0, 5.02, 0.02)
    straight = np.column_stack([t, 0.8 * t, np.zeros_like(t), np.zeros((len(t), 3))])
    assert arrival_time(scn, straight) is None
    around = straight.copy()
    around[:, 2] = 1.0                       # 1 m to the side: clear
    around[-1, 1:3] = scn.goal
    assert arrival_time(scn, around) == pytest.approx(t[-1])


def test_people_metrics_contact_speed_and_intimate_time_match_the_referee(tmp_path):
    # a walker passes a standing robot 0.30 m edge to edge (in its intimate zone for
    # 2 * sqrt(0.9^2 - 0.75^2) / 1 m/s = 0.995 s); then the robot drives into a rock at
    # 0.5 m/s: a moving contact, as the referee reads it too

    from spsoipf_ros.core.sim.scenario import parse_scenario
    from spsoipf_ros.tools.metrics import people_metrics
    data = {'name': 'passing', 'robot': {'start': [0, 0, 0], 'radius': 0.2},
            'goal': [5.0, 0.0], 'obstacles': [
                {'id': 'walker', 'center': [-3.0, 0.75], 'radius': 0.25, 'velocity': [1.0, 0]},
                {'id': 'rock', 'center': [1.0, 0.0], 'radius': 0.3}]}
    scn = parse_scenario(data)
    t = np.round(np.arange(0, 7.5, 0.02), 2)
    x = np.where(t < 6.0, 0.0, 0.5 * (t - 6.0))
    v = np.where(t < 6.0, 0.0, 0.5)
    traj = np.column_stack([t, x, np.zeros_like(t), np.zeros_like(t), v, np.zeros_like(t)])
    traj = traj[:int(np.argmax(x > 1.0 - 0.5)) + 1]           # ends at the contact
    m = people_metrics(scn, traj, collided=True)
    assert m['contact_speed'] == pytest.approx(0.5) and m['moving_contact']
    assert m['min_moving_clearance_m'] == pytest.approx(0.30, abs=1e-3)
    assert m['intimate_s'] == pytest.approx(0.995, abs=0.03)
    assert people_metrics(scn, traj[:100], collided=False)['moving_contact'] is False
    import yaml
    (tmp_path / 'passing.yaml').write_text(yaml.safe_dump(data))
    runs = tmp_path / 'runs'
    runs.mkdir()
    np.savetxt(runs / 'passing__mine__s0.csv', traj, delimiter=',', header='t,x,y,yaw,v,w',
               comments='', fmt='%.6f')
    judged = referee([tmp_path / 'passing.yaml'], runs, tmp_path)
    if judged is None:
        pytest.skip('the shared referee is not on this machine')
    assert judged[0]['collision'] and judged[0]['moving_contact']
    assert judged[0]['contact_speed'] == pytest.approx(m['contact_speed'], abs=1e-6)


def test_command_accelerations_read_the_strictest_rate_from_the_rows():
    from spsoipf_ros.tools.metrics import command_accelerations
    t = np.round(np.arange(0, 1.0001, 0.02), 6)          # rows every physics step
    v = np.zeros_like(t)
    w = np.zeros_like(t)
    v[t > 0.1 + 1e-9] = 0.05                               # +0.05 m/s after 0.1 s: 0.5 m/s^2
    v[t > 0.2 + 1e-9] = 0.10
    v[t > 0.6 + 1e-9] = 0.25                               # held 0.4 s, then +0.15 in a tick
    w[t > 0.4 + 1e-9] = -0.3                               # 0.3 rad/s after 0.4 s at rest
    traj = np.column_stack([t, np.zeros((len(t), 3)), v, w])
    acc_v, acc_w = command_accelerations(traj, 0.1)
    assert acc_v == pytest.approx(1.5)                     # 0.15 over one period, not 0.4 s
    assert acc_w == pytest.approx(3.0)
    # with a long period, over the time since the last change of either component (0.2 s)
    assert command_accelerations(traj, 0.5) == pytest.approx((0.75, 1.5))


def test_a_planner_variant_sets_parameters_and_names_a_bad_one():
    from spsoipf_ros.bench.planners import control_period, planner_overrides
    base = planner_overrides('spsoipf')
    variant = planner_overrides('spsoipf:control_frequency=20,particles=32')
    assert variant == {**base, 'control_frequency': 20.0, 'particles': 32}
    assert type(variant['control_frequency']) is float       # as the node declares it
    assert control_period('spsoipf:control_frequency=20') == pytest.approx(0.05)
    assert control_period('spsoipf') == pytest.approx(0.1)
    with pytest.raises(ValueError, match='teleport'):
        planner_overrides('spsoipf:teleport=1')
    with pytest.raises(ValueError, match='control_frequency.*outside'):
        planner_overrides('spsoipf:control_frequency=1000')
    with pytest.raises(ValueError, match='particles'):
        planner_overrides('spsoipf:particles=0')
    with pytest.raises(ValueError, match='not param=value'):
        planner_overrides('spsoipf:control_frequency')


def test_step_bench_times_the_pure_loop_on_scenario_files(scenario_dir, capsys):
    from spsoipf_ros.bench.step_timing import main as step_bench
    step_bench(['--loop', str(scenario_dir / 'gnron.yaml'), '--start-delay', '0', '2'])
    lines = capsys.readouterr().out.splitlines()
    rows = [[c.strip() for c in line.strip('|').split('|')] for line in lines
            if line.startswith('| gnron')]
    assert [r[1:3] for r in rows] == [['0', '0'], ['0', '2']]
    for name, seed, delay, status, end_speed, simulated, wall, per_tick, speed in rows:
        assert status == 'success'
        # the printed figures are rounded: the ratio lies within their half last digits
        lo = (float(simulated) - 0.05) / (float(wall) + 0.0005)
        hi = (float(simulated) + 0.05) / (float(wall) - 0.0005)
        assert lo - 0.05 <= float(speed) <= hi + 0.05
        assert float(per_tick) > 0
    assert float(rows[1][5]) == pytest.approx(float(rows[0][5]) + 2.0, abs=0.15)  # stood 2 s
    assert lines[-1] == '| 2 | success 1 |'


def test_step_bench_loop_takes_seeds_and_the_laser(scenario_dir, capsys):
    from spsoipf_ros.bench.step_timing import main as step_bench
    step_bench(['--loop', str(scenario_dir / 'gnron.yaml'), '--seeds', '2',
                '--perception', 'scan'])
    rows = [[c.strip() for c in line.strip('|').split('|')] for line in
            capsys.readouterr().out.splitlines() if line.startswith('| gnron')]
    assert [(r[1], r[3]) for r in rows] == [('0', 'success'), ('1', 'success')]


def test_step_bench_against_another_checkout_loads_its_own_core():
    """--against imports the other checkout's core as a package of its own (here this
    repository's, so both plan alike), not this version's modules again."""
    import pathlib

    from spsoipf_ros.bench.step_timing import THIS, load_core, time_step
    other = load_core(pathlib.Path(__file__).resolve().parents[1])
    assert other.planner.__name__ == 'spsoipf_against.core.method.planner'
    assert other.planner is not THIS.planner
    mine, theirs = (time_step(16, 20, 3, 20.0, core=c) for c in (THIS, other))
    assert mine[2:4] == theirs[2:4] and len(mine[-1]) == len(theirs[-1]) == 3


def test_scan_bench_against_another_checkout_times_its_own_perception(capsys):
    """--against times the other checkout's perception modules (here this repository's
    again, imported as a package of their own) beside this one's, on the same scans."""
    import pathlib

    from spsoipf_ros.bench.scan_bench import THIS, compare, time_simulated
    from spsoipf_ros.bench.step_timing import load_core
    other = load_core(pathlib.Path(__file__).resolve().parents[1], ('laser', 'perception'))
    assert other.perception.__name__ == 'spsoipf_against.core.perception.pipeline'
    assert other.perception.Perception is not THIS.perception.Perception
    mine, theirs = (time_simulated(10, True, 4, core=c) for c in (THIS, other))
    assert mine[2] == theirs[2] > 5 and len(mine[-1]) == len(theirs[-1]) == 4
    compare(20, other)
    rows = [r for r in capsys.readouterr().out.splitlines() if r.startswith('| ') and
            r.split('|')[1].strip().isdigit()]
    assert len(rows) == 6
