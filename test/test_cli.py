"""Every console script, given bad input, answers with one line saying what is wrong and
where, and exit status 2, never a traceback; long work stops on Ctrl-C with what it has
done written; spsoipf-run speaks to a person and keeps the record in a file."""
import json
import os
import pathlib
import signal
import subprocess
import sys
import time

import pytest
import yaml
from ros_fixtures import next_domain

ROOT = pathlib.Path(__file__).resolve().parents[1]
BIN = pathlib.Path(sys.executable).parent
BAG = ROOT.parent / 'shared' / 'data' / 'real_scans' / 'leg_tracker_demo_stationary_simple.bag'


@pytest.fixture(scope='module')
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp('bad')
    (d / 'broken.yaml').write_text('robot: [1, 2\n')
    (d / 'no_robot.yaml').write_text('name: x\ngoal: [1, 1]\n')
    (d / 'params.yaml').write_text('spsoipf_planner: {ros__parameters: [1, 2\n')
    return d


def mixed():
    return str(ROOT / 'scenarios' / 'mixed.yaml')


CASES = [
    ('spsoipf-run', ['{d}/missing.yaml'], 'missing.yaml'),
    ('spsoipf-run', ['{d}/broken.yaml'], 'broken.yaml: not valid YAML'),
    ('spsoipf-run', ['{d}/no_robot.yaml'], 'robot'),
    ('spsoipf-run', [mixed(), '-p', 'max_linear_velocty:=0.5'], 'max_linear_velocity?'),
    ('spsoipf-run', [mixed(), '-p', 'max_linear_velocity:=fast'], 'expected a number'),
    ('spsoipf-run', [mixed(), '--seed', 'x'], "'x' is not an integer"),
    ('spsoipf-bench', [mixed(), '--planner', 'nosuch', '--out', '{d}/b'], 'nosuch'),
    ('spsoipf-bench', [mixed(), '--seeds', '0', '--out', '{d}/b'], '--seeds'),
    ('spsoipf-bench', ['{d}/missing.yaml', '--out', '{d}/b'], 'no scenario to run'),
    ('spsoipf-bench-vs-oracle', ['{d}', '{d}/missing', '{d}'], 'results.csv'),
    ('spsoipf-scan-bench', ['--bag', '{d}/missing'], 'missing'),
    ('spsoipf-scan-bench', ['--bag', str(BAG), '--topic', '/nope'], 'LaserScan topics: /scan'),
    ('spsoipf-scan-bench', ['--repeats', '-3'], '--repeats'),
    ('spsoipf-replay', ['{d}/missing'], 'missing'),
    ('spsoipf-replay', ['{d}/missing', '--params', '{d}/params.yaml'], 'params.yaml'),
    ('spsoipf-replay', ['{d}/missing', '-p', 'nosuch:=1'], 'nosuch'),
    ('spsoipf-make-suite', ['--out', '{d}/s', '--count', '-1'], '--count'),
    ('spsoipf-make-suite', ['--out', '{d}/s', '--family', 'nosuch'], 'nosuch'),
    ('spsoipf-step-bench', ['--loop', '{d}/missing.yaml'], 'missing.yaml'),
    ('spsoipf-step-bench', ['--particles', '0'], '--particles'),
    ('spsoipf-load-bench', ['--duration', 'soon'], '--duration'),
    ('spsoipf-load-bench', ['-p', 'control_frequency'], 'NAME:=VALUE'),
    ('spsoipf-param-reference', ['--check', '{d}/missing.md'], 'missing.md'),
    ('fake_world', ['--ros-args', '-p', 'scenario:={d}/missing.yaml'], 'missing.yaml'),
    ('fake_world', ['--ros-args', '-p', 'scenario:={d}/broken.yaml'], 'not valid YAML'),
    ('planner', ['--ros-args', '--params-file', '{d}/missing.yaml'], 'missing.yaml'),
    ('planner', ['--ros-args', '-p', 'max_linear_velocity:=-3.0'], 'max_linear_velocity'),
    ('send_goal', ['1', 'north'], "argument y: invalid float value: 'north'"),
    ('send_goal', ['1', '2', '--timeout', '0'], '--timeout'),
]


@pytest.mark.parametrize('script,args,says', CASES,
                         ids=[f'{c[0]}:{i}' for i, c in enumerate(CASES)])
def test_bad_input_gets_one_line_and_exit_status_2(files, script, args, says):
    env = dict(os.environ, ROS_DOMAIN_ID=str(next_domain()),
               ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    env.pop('SPSOIPF_TRACEBACK', None)
    done = subprocess.run([str(BIN / script), *(a.format(d=files) for a in args)], env=env,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 2, (done.stdout, done.stderr)
    assert 'Traceback' not in done.stderr, done.stderr
    last = done.stderr.strip().splitlines()[-1]
    assert last.startswith(f'{script}: error:') and says in last, done.stderr


def open_field(path, name, goal):
    path.write_text(yaml.safe_dump({'name': name, 'robot': {'start': [0, 0, 0], 'radius': 0.2},
                                    'goal': goal, 'time_limit': 30.0}))
    return path


def test_spsoipf_run_prints_a_summary_and_writes_the_record(tmp_path):
    scn = open_field(tmp_path / 'hop.yaml', 'hop', [1.5, 0.0])
    env = dict(os.environ, ROS_DOMAIN_ID=str(next_domain()))
    run = subprocess.run([str(BIN / 'spsoipf-run'), str(scn), '--out', str(tmp_path / 'out')],
                         env=env, capture_output=True, text=True, timeout=180)
    assert run.returncode == 0, run.stderr
    said = run.stdout.splitlines()
    assert said[0].startswith('hop: success after') and len(said) <= 8, run.stdout
    assert any('least clearance' in line for line in said)
    record = json.loads((tmp_path / 'out' / 'hop.json').read_text())
    assert record['status'] == 'success' and len(record['tick_ms']) == record['ticks'] > 0
    assert f'picture: {tmp_path / "out" / "hop.png"}' in run.stdout
    again = subprocess.run([str(BIN / 'spsoipf-run'), str(scn), '--out', str(tmp_path / 'o2'),
                            '--json'], env=env, capture_output=True, text=True, timeout=180)
    line, = again.stdout.splitlines()                            # one machine-readable line
    assert json.loads(line)['status'] == 'success'


def test_ctrl_c_stops_the_bench_with_the_runs_done_written(tmp_path):
    # one job, six runs: Ctrl-C (to the process group, as a terminal sends it) once the
    # first is done lets the one under way end, runs no more, and writes the report
    folder = tmp_path / 'scenarios'
    folder.mkdir()
    for k in range(3):
        open_field(folder / f'hop{k}.yaml', f'hop{k}', [1.0 + k, 0.0])
    out = tmp_path / 'out'
    env = dict(os.environ, SPSOIPF_BENCH_DOMAIN=str(next_domain()))
    bench = subprocess.Popen([str(BIN / 'spsoipf-bench'), str(folder), '--planner', 'spsoipf',
                              '--seeds', '2', '--jobs', '1', '--out', str(out)], env=env,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             start_new_session=True)
    try:
        deadline = time.monotonic() + 180
        trajectories = out / 'trajectories'
        while time.monotonic() < deadline and bench.poll() is None and not (
                trajectories.exists() and any(trajectories.iterdir())):
            time.sleep(0.1)
        assert bench.poll() is None, bench.communicate()
        os.killpg(bench.pid, signal.SIGINT)
        stdout, stderr = bench.communicate(timeout=180)
    finally:
        if bench.poll() is None:
            os.killpg(bench.pid, signal.SIGKILL)
    assert bench.returncode == 130, stderr
    assert 'Traceback' not in stderr and 'interrupted:' in stderr, stderr
    rows = (out / 'results.csv').read_text().splitlines()
    assert 2 <= len(rows) < 7, rows                       # a header and the runs done
    assert 'Interrupted:' in (out / 'summary.md').read_text()
