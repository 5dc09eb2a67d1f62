"""`colcon build` installs the layout `ros2 run` expects (checked with ament_index_python)."""
import os
import pathlib
import shutil
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
EXECUTABLES = ['planner', 'fake_world', 'send_goal', 'spsoipf-run', 'spsoipf-replay',
               'spsoipf-param-reference', 'spsoipf-bench', 'spsoipf-bench-vs-oracle',
               'spsoipf-make-suite', 'spsoipf-step-bench', 'spsoipf-scan-bench',
               'spsoipf-load-bench']


@pytest.fixture(scope='module')
def install(tmp_path_factory):
    colcon = shutil.which('colcon') or str(pathlib.Path(sys.executable).parent / 'colcon')
    if not pathlib.Path(colcon).exists():
        pytest.fail('colcon is not installed (colcon-common-extensions is in requirements.txt)')
    ws = tmp_path_factory.mktemp('ws')
    src = ws / 'src' / 'spsoipf_ros'
    shutil.copytree(ROOT, src, ignore=shutil.ignore_patterns(
        '.git', '.venv', 'build', 'install', 'log', 'out', '*.egg-info', '__pycache__',
        '.*cache'))
    subprocess.run([colcon, 'build', '--base-paths', 'src'], cwd=ws, check=True,
                   capture_output=True, text=True, timeout=300)
    return ws / 'install' / 'spsoipf_ros'


def env_for(prefix):
    site = next(prefix.glob('lib/python3*/site-packages'))
    return dict(os.environ, AMENT_PREFIX_PATH=str(prefix), PYTHONPATH=str(site))


def test_executables_where_ros2_run_looks(install):
    installed = sorted(p.name for p in (install / 'lib' / 'spsoipf_ros').iterdir())
    assert installed == sorted(EXECUTABLES)               # one name each, no other
    for name in EXECUTABLES:
        exe = install / 'lib' / 'spsoipf_ros' / name
        assert exe.is_file() and os.access(exe, os.X_OK), exe


def test_ament_index_and_share(install):
    code = ('from ament_index_python.packages import get_package_share_directory, '
            'get_package_prefix; import pathlib; '
            'share = pathlib.Path(get_package_share_directory("spsoipf_ros")); '
            'print(get_package_prefix("spsoipf_ros")); '
            'assert (share / "package.xml").is_file(); '
            'assert (share / "config" / "planner.yaml").is_file(); '
            'assert (share / "config" / "fake_world.yaml").is_file(); '
            'assert list((share / "scenarios").glob("*.yaml")); '
            'assert (share / "scenarios" / "fleet" / "swap_2.yaml").is_file(); '
            'assert (share / "config" / "planners" / "spsoipf_no_intents.yaml").is_file(); '
            'from spsoipf_ros.ros.parameters import default_params_file; '
            'print(default_params_file("planner.yaml"))')
    out = subprocess.run([sys.executable, '-c', code], env=env_for(install), cwd='/',
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    prefix, params = out.stdout.split()
    assert pathlib.Path(prefix) == install
    assert params.startswith(str(install))            # the installed config, not the source


def test_installed_script_runs(install):
    out = subprocess.run([str(install / 'lib' / 'spsoipf_ros' / 'send_goal'), '--help'],
                         env=env_for(install), cwd='/', capture_output=True, text=True)
    assert out.returncode == 0 and '--wait' in out.stdout, out.stderr
