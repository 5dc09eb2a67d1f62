"""The track table: least-squares velocity over the window, batches, resets, expiry."""
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from spsoipf_ros.core.perception.tracking import HISTORY, TrackTable


def test_constant_velocity_tracks_are_exact_in_one_batch():
    table = TrackTable(timeout=1.0, smoothing=0.5, window=0.5)
    rng = np.random.default_rng(0)
    start, vel = rng.uniform(-10, 10, (500, 2)), rng.uniform(-1, 1, (500, 2))
    keys = [('walker', i) for i in range(500)]
    for k in range(8):
        t = 0.05 * k
        table.update_many(keys, start + t * vel, np.full(500, 0.3), np.full(500, t))
    got = table.tracks(0.45)                          # predicted 0.1 s past the last stamp
    assert got.observed.all()
    np.testing.assert_allclose(got.velocities, vel, atol=1e-9)
    np.testing.assert_allclose(got.centers, start + 0.45 * vel, atol=1e-9)


def test_velocity_is_the_least_squares_slope_over_the_window():
    table = TrackTable(timeout=5.0, smoothing=1.0, window=0.5)
    rng = np.random.default_rng(1)
    stamps = np.cumsum(rng.uniform(0.03, 0.12, 30))
    points = rng.normal(0, 0.2, (30, 2)) + stamps[:, None] * [0.4, -0.2]
    for t, p in zip(stamps, points):
        table.update('noisy', p, 0.2, t)
    inside = stamps >= stamps[-1] - 0.5
    slope_x, at_x = np.polyfit(stamps[inside] - stamps[-1], points[inside, 0], 1)
    slope_y, at_y = np.polyfit(stamps[inside] - stamps[-1], points[inside, 1], 1)
    got = table.tracks(stamps[-1])
    np.testing.assert_allclose(got.velocities[0], [slope_x, slope_y], rtol=1e-9)
    np.testing.assert_allclose(got.centers[0], [at_x, at_y], rtol=1e-9)


def test_sparse_observations_use_the_last_two_and_the_history_is_bounded():
    table = TrackTable(timeout=5.0, smoothing=1.0, window=0.1)
    table.update('a', (0.0, 0.0), 0.2, 0.0)
    assert not table.tracks(0.0).observed[0]              # one sighting: no velocity
    table.update('a', (1.0, 0.0), 0.2, 1.0)               # 1 s later, outside the window
    np.testing.assert_allclose(table.tracks(1.0).velocities[0], [1.0, 0.0])
    fast = TrackTable(timeout=5.0, smoothing=1.0, window=10.0)
    for k in range(3 * HISTORY):                          # more than the ring holds
        fast.update('b', (0.1 * k + (k < 2 * HISTORY) * 5.0, 0.0), 0.2, 0.1 * k)
    np.testing.assert_allclose(fast.tracks(0.1 * (3 * HISTORY - 1)).velocities[0],
                               [1.0, 0.0])                # only the newest HISTORY count


def test_batches_take_each_keys_last_entry_and_equal_single_updates():
    batch, single = TrackTable(), TrackTable()
    for k in range(4):
        t = 0.1 * k
        keys = ['a', 'b', 'a']
        pos = np.array([[0.0, t], [t, 0.0], [5.0, 5.0 + t]])
        batch.update_many(keys, pos, [0.1, 0.2, 0.3], [t, t, t])
        single.update('b', pos[1], 0.2, t)
        single.update('a', pos[2], 0.3, t)
    a, b = batch.tracks(0.3), single.tracks(0.3)
    order = np.argsort(a.radii), np.argsort(b.radii)
    for field in ('centers', 'radii', 'velocities', 'observed'):
        np.testing.assert_allclose(getattr(a, field)[order[0]], getattr(b, field)[order[1]])
    assert len(batch) == 2 and batch.tracks(0.3).radii.max() == 0.3


def test_time_going_back_restarts_the_track_and_expiry_drops_both_ways():
    table = TrackTable(timeout=1.0, smoothing=1.0)
    for k in range(5):
        table.update('a', (0.1 * k, 0.0), 0.2, 10.0 + 0.1 * k)
    table.update('a', (3.0, 0.0), 0.2, 0.5)                 # a simulator reset
    got = table.tracks(0.5)
    assert not got.observed[0] and got.centers[0].tolist() == [3.0, 0.0]
    table.update('b', (0.0, 0.0), 0.2, 0.0)
    assert table.expire(1.2) == 1 and len(table) == 1       # 'b' is 1.2 s old
    assert table.expire(-5.0) == 1 and len(table) == 0      # 'a' is far in the future
    table.update('c', (0.0, 0.0), 0.2, 0.0)
    table.remove(['c', 'unknown'])
    assert len(table) == 0 and len(table.tracks(0.0)) == 0


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.integers(0, 5), st.floats(-1e3, 1e3), st.floats(-1e3, 1e3),
                          st.floats(-2.0, 2.0), st.floats(0, 2)), max_size=60))
def test_any_sequence_gives_finite_tracks(seq):
    """Random keys, positions and stamps (jumping back and forth, steps down to the
    smallest float): every output is finite."""
    table = TrackTable(timeout=1.0, smoothing=0.7, window=0.5)
    now = 0.0
    for key, x, y, dt, radius in seq:
        now += dt
        table.update(key, (x, y), radius, now)
        table.expire(now)
        got = table.tracks(now)
        for field in (got.centers, got.velocities, got.radii):
            assert np.isfinite(field).all()
        assert len(got) <= 6
    if seq:
        assert len(table.tracks(now, still_for=0.0)) <= len(table)


@pytest.mark.parametrize('bad', [{'timeout': 0.0}, {'smoothing': 0.0}, {'smoothing': 1.5},
                                 {'settle_radius': -0.1}, {'settle_time': 0.0}])
def test_bad_settings_are_refused(bad):
    with pytest.raises(ValueError, match=next(iter(bad))):
        TrackTable(**bad)


def test_the_scatter_of_noisy_tracks_gives_their_uncertainty_and_clean_ones_none():
    rng = np.random.default_rng(4)
    m, sigma, dt = 4000, 0.1, 0.1
    start, vel = rng.uniform(-10, 10, (m, 2)), rng.uniform(-1, 1, (m, 2))
    noisy, clean = TrackTable(window=0.95), TrackTable(window=0.95)
    keys = list(range(m))
    for k in range(30):
        t = dt * k
        truth = start + t * vel
        noisy.update_many(keys, truth + rng.normal(0, sigma, (m, 2)), np.full(m, 0.3),
                          np.full(m, t))
        clean.update_many(keys, truth, np.full(m, 0.3), np.full(m, t))
    got, exact = noisy.tracks(2.9), clean.tracks(2.9)
    np.testing.assert_allclose(exact.position_std, 0.0, atol=1e-9)
    np.testing.assert_allclose(exact.velocity_std, 0.0, atol=1e-9)
    # least squares over 10 points 0.1 s apart: the end point's and the slope's deviations
    tc = dt * np.arange(10) - 0.45
    want_p, want_v = sigma * np.sqrt(1 / 10 + 0.45 ** 2 / (tc @ tc)), sigma / np.sqrt(tc @ tc)
    assert np.median(got.position_std) == pytest.approx(want_p, rel=0.1)
    assert np.median(got.velocity_std) == pytest.approx(want_v, rel=0.1)
    err = np.hypot(*(got.centers - (start + 2.9 * vel)).T) / np.sqrt(2)   # per axis
    assert np.sqrt(np.mean(err ** 2)) < 1.5 * want_p       # no worse than the fit promises
    r = got.inflated_radii(np.array([0.0, 1.0]), 2.0)
    assert r.shape == (2, m) and np.all(r[1] > r[0]) and np.all(r[0] > 0.3)


def test_a_track_not_seen_for_a_while_is_less_certain():
    table = TrackTable(timeout=2.0)
    for k in range(5):
        table.update('w', [0.5 * k * 0.1, 0.0], 0.25, k * 0.1)
    fresh = table.tracks(0.4).position_std[0]
    stale = table.tracks(0.9).position_std[0]
    assert stale > fresh + 0.1 and stale > 0.5 * 1.0 * 0.5 ** 2 * 0.99


def shuttle(t, speed=1.0, turn=2.0):
    """A pacer walking +x at ``speed`` and turning back at t = ``turn`` [s]."""
    return speed * np.where(t < turn, t, 2 * turn - t)


def test_a_walker_turning_back_is_followed_within_a_few_observations():
    # a 1 m/s pacer reversing at t = 2 s: the 1 s least-squares fit alone would still
    # say +x at 2.2 s (1.8 m/s of closing speed unseen); with the manoeuvre test the
    # estimate points the new way at the first observation after the turn, its spread
    # grown, while before the turn it was exact
    t = np.round(np.arange(0.0, 3.01, 0.1), 2)
    window = (t > 2.2 - 1.0 - 1e-9) & (t <= 2.2 + 1e-9)
    assert np.polyfit(t[window], shuttle(t[window]), 1)[0] > 0.0
    table = TrackTable(timeout=1.0, smoothing=0.2, window=1.0)
    estimates = {}
    for s in t:
        table.update('pacer', [shuttle(s), 0.0], 0.25, s)
        estimates[s] = (table.tracks(s).velocities[0, 0], table.tracks(s).position_std[0])
    assert estimates[1.9][0] == pytest.approx(1.0, abs=1e-6) and estimates[1.9][1] < 1e-6
    assert estimates[2.1][0] == pytest.approx(-1.0, abs=1e-6)
    assert estimates[2.1][1] > 0.1 > estimates[2.6][1]         # less certain, then less so
    assert estimates[3.0][0] == pytest.approx(-1.0, abs=1e-6)


def test_noise_does_not_pass_for_a_manoeuvre():
    # a straight walker seen with 5 cm of noise: its velocity keeps to the truth (within
    # what the 1 s fit allows), no observation restarting it
    rng = np.random.default_rng(3)
    table = TrackTable(timeout=1.0, smoothing=0.2, window=1.0)
    errors = []
    for t in np.round(np.arange(0.0, 10.01, 0.1), 2):
        table.update('w', [0.5 * t + rng.normal(0, 0.05), rng.normal(0, 0.05)], 0.25, t)
        if t > 2.0:
            errors.append(np.hypot(*(table.tracks(t).velocities[0] - [0.5, 0.0])))
    assert np.percentile(errors, 90) < 0.15


def test_noise_twice_the_margin_does_not_pass_for_a_manoeuvre_either():
    # a straight walker seen with 0.1 m of noise (the fault matrix's worst): noise alone
    # misses the prediction by TURN_SIGMAS about once in 3000 observations, and a fit
    # restarted then from two noisy points was off by up to 5.8 m/s (RMSE 0.37 m/s over
    # these runs); a manoeuvre takes two such misses in a row
    errors = []
    for seed in range(10):
        rng = np.random.default_rng(seed)
        table = TrackTable(timeout=1.0, smoothing=0.2, window=1.0)
        for t in np.round(np.arange(0.0, 30.01, 0.1), 2):
            table.update('w', [0.5 * t + rng.normal(0, 0.1), rng.normal(0, 0.1)], 0.25, t)
            if t > 2.0:
                errors.append(np.hypot(*(table.tracks(t).velocities[0] - [0.5, 0.0])))
    assert np.sqrt(np.mean(np.square(errors))) < 0.1 and max(errors) < 0.4


def test_a_noisy_pillar_settles_and_a_walker_setting_off_from_it_does_not_stay_settled():
    # a pillar seen with 0.1 m of noise: the 1 s fit gives it a velocity of the noise's
    # size, so it is never still by its speed; once its fitted centre has kept within
    # the settle radius for settle_time it stands still, at the mean of what was seen,
    # without a velocity spread. When it walks off at 0.5 m/s it moves again (within
    # 0.9-1.1 s at this noise, 0.6 s without), and a walker passing by never settles.
    rng = np.random.default_rng(5)
    table = TrackTable(timeout=1.0, smoothing=0.2, window=1.0, settle_time=3.0)
    speeds, states = {}, {}
    for t in np.round(np.arange(0.0, 9.01, 0.1), 2):
        pillar = [0.5 * max(t - 6.0, 0.0), 0.0]
        walker = [0.5 * t, 2.0]
        table.update_many(['pillar', 'walker'], np.array([pillar, walker])
                          + rng.normal(0, 0.1, (2, 2)), [0.3, 0.3], [t, t])
        got = table.tracks(t)
        speeds[t] = np.hypot(*got.velocities.T)
        states[t] = (table.standing(t, 0.0), got.velocity_std, got.centers[0])
    assert max(speeds[t][0] for t in np.arange(1.5, 2.95, 0.1).round(2)) > 0.05
    for t in np.arange(3.5, 6.05, 0.1).round(2):
        standing, vel_std, centre = states[t]
        assert speeds[t][0] == 0.0 and standing[0] and vel_std[0] == 0.0
        assert np.hypot(*centre) < 0.1
    assert speeds[7.5][0] > 0.3 and not states[7.5][0][0]
    assert all(not states[t][0][1] for t in states if t > 1.0)


def test_a_track_whose_motion_is_measured_does_not_settle():
    # a robot of a fleet creeping at 0.06 m/s, seen exactly, keeps within the settle
    # radius for 3.3 s; its fitted speed is beyond still_speed by more than its (zero)
    # spread, so it keeps moving instead of being predicted standing (a peer edging
    # forward, settled, drove into the robot beside it)
    table = TrackTable(settle_time=3.0)
    for t in np.round(np.arange(0.0, 3.51, 0.1), 2):
        table.update('peer', [0.06 * t, 0.0], 0.2, t)
        got = table.tracks(t)
        assert not table.standing(t, 0.0)[0]
        if t > 0.0:
            assert got.velocities[0, 0] == pytest.approx(0.06)
