"""Every console script, given bad input, answers with one line saying what is wrong and
where, and exit status 2, never a traceback; long work stops on Ctrl-C with what it has
done written; spsoipf-run speaks to a person and keeps the record in a file."""
import importlib
import json
import os
import pathlib
import signal
import subprocess
import sys
import time

import pytest
import yaml
from rclpy.serialization import serialize_message
from ros_fixtures import next_domain
from sensor_msgs.msg import LaserScan
from std_msgs.msg import String

ROOT = pathlib.Path(__file__).resolve().parents[1]
BIN = pathlib.Path(sys.executable).parent


@pytest.fixture(scope='module')
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp('bad')
    (d / 'broken.yaml').write_text('robot: [1, 2\n')
    (d / 'no_robot.yaml').write_text('name: x\ngoal: [1, 1]\n')
    (d / 'params.yaml').write_text('spsoipf_planner: {ros__parameters: [1, 2\n')
    write_bag(d / 'laser_bag', {'/base_scan': LaserScan(), '/chatter': String(data='hi')})
    return d


def write_bag(path, messages):
    """A rosbag2 (MCAP) folder with one message on each topic of ``messages``."""
    from rosbags.rosbag2 import StoragePlugin, Writer

    from spsoipf_ros.tools.bag import TYPESTORE
    with Writer(path, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        for topic, msg in messages.items():
            kind = type(msg)
            msgtype = f'{kind.__module__.split(".")[0]}/msg/{kind.__name__}'
            conn = writer.add_connection(topic, msgtype, typestore=TYPESTORE)
            writer.write(conn, 1, bytes(serialize_message(msg)))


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
    ('spsoipf-scan-bench', ['--bag', '{d}/laser_bag', '--topic', '/chatter'],
     'LaserScan topics: /base_scan'),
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


IN_PROCESS = {
    'spsoipf-run': 'spsoipf_ros.tools.spsoipf_run',
    'spsoipf-bench': 'spsoipf_ros.bench.run_bench',
    'spsoipf-bench-vs-oracle': 'spsoipf_ros.bench.report',
    'spsoipf-scan-bench': 'spsoipf_ros.bench.scan_bench',
    'spsoipf-replay': 'spsoipf_ros.tools.replay',
    'spsoipf-make-suite': 'spsoipf_ros.bench.make_suite',
    'spsoipf-step-bench': 'spsoipf_ros.bench.step_timing',
    'spsoipf-load-bench': 'spsoipf_ros.bench.load',
    'spsoipf-param-reference': 'spsoipf_ros.tools.parameter_reference'}
"""The tools whose main() is called here (argparse exits, the rest returns): the nodes and
send_goal, which start ROS from their command line, run as the installed scripts."""


def answer(script, args, capsys):
    """(exit status, stderr) of ``script`` given ``args``."""
    if script in IN_PROCESS:
        main = importlib.import_module(IN_PROCESS[script]).main
        try:
            code = main(args)
        except SystemExit as exc:
            code = exc.code
        return code, capsys.readouterr().err
    env = dict(os.environ, ROS_DOMAIN_ID=str(next_domain()),
               ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    done = subprocess.run([str(BIN / script), *args], env=env, capture_output=True, text=True,
                          timeout=120)
    return done.returncode, done.stderr


@pytest.mark.parametrize('script,args,says', CASES,
                         ids=[f'{c[0]}:{i}' for i, c in enumerate(CASES)])
def test_bad_input_gets_one_line_and_exit_status_2(files, script, args, says, capsys,
                                                   monkeypatch):
    monkeypatch.delenv('SPSOIPF_TRACEBACK', raising=False)
    code, err = answer(script, [a.format(d=files) for a in args], capsys)
    assert code == 2, err
    assert 'Traceback' not in err, err
    last = err.strip().splitlines()[-1]
    assert last.startswith(f'{script}: error:') and says in last, err


def open_field(path, name, goal):
    path.write_text(yaml.safe_dump({'name': name, 'robot': {'start': [0, 0, 0], 'radius': 0.2},
                                    'goal': goal, 'time_limit': 30.0}))
    return path


def test_spsoipf_run_prints_a_summary_and_writes_the_record(tmp_path):
    from spsoipf_ros.core.sim.scenario import load_scenario
    from spsoipf_ros.tools.spsoipf_run import summary
    scn = open_field(tmp_path / 'hop.yaml', 'hop', [1.5, 0.0])
    env = dict(os.environ, ROS_DOMAIN_ID=str(next_domain()))
    run = subprocess.run([str(BIN / 'spsoipf-run'), str(scn), '--out', str(tmp_path / 'out'),
                          '--json'], env=env, capture_output=True, text=True, timeout=180)
    assert run.returncode == 0, run.stderr
    line, = run.stdout.splitlines()                             # one machine-readable line
    record = json.loads(line)
    assert record == json.loads((tmp_path / 'out' / 'hop.json').read_text())
    assert record['status'] == 'success' and len(record['tick_ms']) == record['ticks'] > 0
    said = summary(load_scenario(scn), record).splitlines()      # what a person is shown
    assert said[0] == f'hop: success after {record["time"]:.2f} s (limit 30 s)'
    assert len(said) <= 8 and any('least clearance' in s for s in said)
    assert f'  picture: {tmp_path / "out" / "hop.png"}' in said


def test_ctrl_c_stops_the_bench_with_the_runs_done_written(tmp_path):
    # one job, six runs in real time (each takes its simulated seconds: in lockstep a
    # loaded machine saw all six done before the signal came): Ctrl-C (to the process
    # group, as a terminal sends it) once the first is done lets the ones under way end,
    # runs no more, and writes the report
    folder = tmp_path / 'scenarios'
    folder.mkdir()
    for k in range(3):
        open_field(folder / f'hop{k}.yaml', f'hop{k}', [1.0 + k, 0.0])
    out = tmp_path / 'out'
    env = dict(os.environ, SPSOIPF_BENCH_DOMAIN=str(next_domain()))
    bench = subprocess.Popen([str(BIN / 'spsoipf-bench'), str(folder), '--planner', 'spsoipf',
                              '--seeds', '2', '--jobs', '1', '--realtime', '--out', str(out)],
                             env=env,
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
