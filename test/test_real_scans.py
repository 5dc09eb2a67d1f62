"""The perception on a real laser recording (../shared/data/real_scans: people walking round
a standing laser): walls never become moving tracks, people's tracks move at walking speed
and live long."""
import itertools
import pathlib

import numpy as np
import pytest

from spsoipf_ros.bench.scan_bench import read_scans, track_real, track_stats

BAG = pathlib.Path(__file__).resolve().parents[2] / 'shared' / 'data' / 'real_scans' / \
    'leg_tracker_demo_stationary_simple.bag'


@pytest.fixture(scope='module')
def stretch():
    if not BAG.exists():
        pytest.skip(f'{BAG} is not on this machine')
    scans = list(itertools.islice(read_scans(BAG), 450))        # the first 45 s
    return scans, track_real(scans)


def test_the_recording_is_read_as_scans(stretch):
    scans, _ = stretch
    assert len(scans) == 450 and all(len(s.ranges) == 512 for s in scans)
    stamps = np.array([s.stamp for s in scans])
    assert np.all(np.diff(stamps) > 0) and np.median(np.diff(stamps)) == pytest.approx(0.1,
                                                                                     abs=0.01)


def test_walls_do_not_become_moving_tracks(stretch):
    _, (p, _, tracks) = stretch
    s = track_stats(p, tracks)
    assert p.map.occupancy().sum() > 50                 # the walls are in the grid
    assert len(s['in_walls']) and np.all(s['in_walls'] <= 0.5)


def test_people_move_at_walking_speed_on_long_lived_tracks(stretch):
    scans, (p, _, tracks) = stretch
    s = track_stats(p, tracks)
    speeds = s['speeds']
    assert len(speeds) >= 10
    assert 0.3 <= np.median(speeds) <= 1.5
    assert np.mean((speeds >= 0.2) & (speeds <= 1.6)) >= 0.8
    assert np.sum(s['life'] >= 5.0) >= 5                # tracks live long ...
    assert s['ids'] / (scans[-1].stamp - scans[0].stamp) < 5.0    # ... not re-born all the time
