"""Planner and fake world in one executor, lockstep simulated time, judged by the referee."""
import math

import numpy as np
import pytest
from referee import ONE_STEP, referee
from ros_fixtures import next_domain

from spsoipf_ros.tools.metrics import command_accelerations
from spsoipf_ros.tools.run_scenario import run


@pytest.mark.parametrize('name', ['static_circles', 'crossing_walker', 'headon_walker',
                                  'map_door'])
def test_closed_loop_reaches_goal(scenario_dir, tmp_path, name):
    csv = tmp_path / f'{name}__spsoipf__s0.csv'
    out = run(scenario_dir / f'{name}.yaml', seed=0, trajectory_file=csv,
              domain_id=next_domain(), wall_timeout=240)
    assert out['status'] == 'success', out
    assert out['ticks'] > 10
    assert out['speed'] > 1.0          # simulated over wall time: lockstep outruns the clock
    rows = [line.split(',') for line in csv.read_text().splitlines()[1:]]
    assert len(rows) > 10
    v = [float(r[4]) for r in rows]
    w = [float(r[5]) for r in rows]
    rounding = 5e-7                                   # the CSV keeps 6 decimals
    assert all(0.0 <= x <= 0.8 + rounding for x in v)
    assert all(abs(x) <= math.pi / 6 + rounding for x in w)
    acc_v, acc_w = command_accelerations(np.array(rows, dtype=float), 0.1)
    assert acc_v <= 1.0 + 1e-4 and acc_w <= 1.5 + 1e-4       # config/planner.yaml's limits
    res = referee([scenario_dir / f'{name}.yaml'], tmp_path, tmp_path)
    if res is not None:     # the shared referee recomputes the outcome from the CSV alone
        assert len(res) == 1 and res[0]['success'] and not res[0]['collision']
        assert res[0]['time'] == pytest.approx(out['time'], abs=ONE_STEP['time'])
        assert res[0]['path_length'] == pytest.approx(out['path_length'], abs=ONE_STEP['path'])


def test_faults_injected_by_the_fake_world_leave_commands_safe(scenario_dir, tmp_path):
    csv = tmp_path / 'crossing_walker__spsoipf__s0.csv'
    faults = dict(odom_noise=0.02, track_noise=0.05, track_dropout=0.3, message_delay=0.1,
                  cmd_loss=0.2, fault_seed=3)
    out = run(scenario_dir / 'crossing_walker.yaml', seed=0, trajectory_file=csv,
              domain_id=next_domain(), wall_timeout=240, world_params=faults)
    assert out['status'] == 'success', out
    rows = [list(map(float, line.split(','))) for line in csv.read_text().splitlines()[1:]]
    assert len(rows) > 10
    rounding = 5e-7                                   # the CSV keeps 6 decimals
    assert all(0.0 <= r[4] <= 0.8 + rounding and abs(r[5]) <= math.pi / 6 + rounding
               for r in rows)
    assert all(math.isfinite(x) for r in rows for x in r)
