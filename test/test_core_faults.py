"""The fake world's injected faults: seeded, at the asked rates, delays in order."""
import numpy as np
import pytest

from spsoipf_ros.core.sim.faults import Faults


def test_no_fault_passes_everything_through_at_once():
    f = Faults(np.random.default_rng(0))
    assert f.odometry(1.0, 2.0, 0.5) == (1.0, 2.0, 0.5)
    c, kept = f.tracks(np.ones((3, 2)))
    assert np.array_equal(c, np.ones((3, 2))) and kept.all()
    assert not f.command_lost() and f.send(0.0, 'm') == ['m']


def test_rates_and_noise_are_as_asked_and_seeded():
    def draw(seed):
        f = Faults(np.random.default_rng(seed), odom_noise=0.1, track_noise=0.05,
                   track_dropout=0.3, cmd_loss=0.2)
        poses = np.array([f.odometry(0.0, 0.0, 0.0) for _ in range(2000)])
        kept = np.concatenate([f.tracks(np.zeros((10, 2)))[1] for _ in range(500)])
        lost = [f.command_lost() for _ in range(4000)]
        return poses, kept, lost
    poses, kept, lost = draw(1)
    assert poses.std(axis=0) == pytest.approx([0.1] * 3, rel=0.1)
    assert kept.mean() == pytest.approx(0.7, abs=0.03)
    assert np.mean(lost) == pytest.approx(0.2, abs=0.02)
    assert np.array_equal(draw(1)[0], poses)            # the same seed, the same faults


def test_delayed_messages_come_out_late_and_in_order():
    f = Faults(np.random.default_rng(0), delay=0.25)
    out = [f.send(0.1 * k, k) for k in range(6)]
    assert out[:2] == [[], []] and out[2] == []           # 0.0 is due at 0.25
    assert out[3] == [0] and out[4] == [1] and out[5] == [2]
