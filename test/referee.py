"""The shared referee (../shared/tools/check_runs.py), run on copies of scenario files."""
import json
import os
import pathlib
import shutil
import subprocess
import sys
import warnings

REFEREE = pathlib.Path(__file__).resolve().parents[2] / 'shared' / 'tools' / 'check_runs.py'

ONE_STEP = dict(time=0.021, path=0.8 * 0.02 + 1e-4)
"""How far the referee's time [s] and path length [m] may be from ours: it reads positions
rounded to 6 decimals and so may see an arrival one physics step (0.02 s) before or after,
at most 0.8 m/s (config/planner.yaml's top speed) of path."""


def referee(scenario_files, trajectory_dir, work_dir):
    """The referee's JSON rows for the trajectories in ``trajectory_dir``; None, with a
    warning that pytest shows, when the referee is not beside this clone (a user's clone);
    in CI, which always has it, its absence fails the test."""
    if not REFEREE.exists():
        assert not os.environ.get('CI'), f'the referee is missing: {REFEREE}'
        warnings.warn(f'not refereed: no {REFEREE}', stacklevel=2)
        return None
    scn = pathlib.Path(work_dir) / 'referee_scenarios'
    scn.mkdir(exist_ok=True)
    for f in scenario_files:
        shutil.copy(f, scn)
    return json.loads(subprocess.run([sys.executable, str(REFEREE), str(scn),
                                      str(trajectory_dir), '--json'], capture_output=True,
                                     text=True, check=True).stdout)
