"""Laser perception in the core: ray casting, scans, segments and circles, the Kalman
tracker, the pose at a scan's stamp, the rolling occupancy grid."""
import itertools
import math

import numpy as np
import pytest

from spsoipf_ros.core.perception.kalman_tracker import KalmanTracker, TrackerConfig, duplicates
from spsoipf_ros.core.perception.laser import LaserPose, LaserSpec, Scan, cast
from spsoipf_ros.core.perception.local_map import LocalMap, LocalMapConfig, pass_beams
from spsoipf_ros.core.perception.pipeline import Perception
from spsoipf_ros.core.perception.pose_history import PoseHistory
from spsoipf_ros.core.perception.segmentation import (
    SegmentationConfig,
    circles,
    median_ranges,
    split_at_peaks,
    visible_chord,
)

NO_BOXES = np.zeros((0, 4))
LASER = LaserSpec(noise=0.0)


def take(spec, centers, radii, boxes=NO_BOXES, pose=(0.0, 0.0, 0.0), stamp=0.0, seed=0):
    scan, _ = spec.read(pose, np.asarray(centers, float).reshape(-1, 2),
                        np.asarray(radii, float), boxes, np.random.default_rng(seed), stamp)
    return scan


def measure(scan, pose=(0.0, 0.0, 0.0), cfg=SegmentationConfig()):
    points, beams = scan.points(pose)
    return circles(points, beams, scan, np.asarray(pose[:2]), cfg)


def test_cast_hits_the_nearest_surface_and_misses_give_inf():
    angles = np.array([0.0, np.pi / 2, np.pi, -np.pi / 2])
    centers, radii = np.array([[3.0, 0.0], [6.0, 0.0]]), np.array([0.5, 0.5])
    boxes = np.array([[-1.0, 2.0, 1.0, 2.5]])
    r, hit = cast(np.zeros(2), angles, centers, radii, boxes, 30.0)
    assert r[0] == pytest.approx(2.5)                 # the nearer disc hides the farther
    assert hit[0] == 0
    assert r[1] == pytest.approx(2.0) and hit[1] == -1        # the box's lower face
    assert np.isinf(r[2]) and np.isinf(r[3])
    r, _ = cast(np.array([3.0, 0.2]), angles, centers, radii, NO_BOXES, 30.0)
    assert r[0] == 0.0                                # inside a disc: range 0


@pytest.mark.parametrize('bad, field', [
    (dict(angle_increment=0.0), 'angle_increment'),
    (dict(angle_increment=-0.01), 'angle_increment'),
    (dict(range_min=5.0, range_max=1.0), 'range_min'),
    (dict(angle_min=math.nan), 'angle_min'),
    (dict(ranges=np.zeros((0,))), 'ranges'),
])
def test_bad_scans_are_refused_naming_the_field(bad, field):
    args = dict(ranges=np.ones(10), angle_min=0.0, angle_increment=0.01, range_min=0.1,
                range_max=10.0, stamp=0.0)
    args.update(bad)
    with pytest.raises(ValueError, match=field):
        Scan(**args)


def test_returns_exclude_nan_inf_and_out_of_range():
    s = Scan(np.array([1.0, np.nan, np.inf, -np.inf, 0.05, 50.0, 2.0]), 0.0, 0.1, 0.1, 30.0,
             0.0)
    assert s.returns.tolist() == [True, False, False, False, False, False, True]
    assert s.clear.tolist() == [False, False, True, False, False, True, False]


def test_a_disc_is_measured_exactly_from_an_exact_scan():
    c = measure(take(LASER, [[3.0, 0.5]], [0.25]))
    assert len(c.radii) == 1
    assert np.allclose(c.centers[0], [3.0, 0.5], atol=2e-3)
    assert c.radii[0] == pytest.approx(0.25, abs=2e-3)
    assert not c.occluded[0]


def test_noisy_discs_are_measured_within_centimetres():
    spec = LaserSpec(noise=0.01)
    errors = [np.hypot(*(measure(take(spec, [[d, 0.3]], [0.25], seed=s)).centers[0]
                         - [d, 0.3])) for d in (1.5, 3.0, 6.0) for s in range(10)]
    assert np.mean(errors) < 0.02 and np.max(errors) < 0.05


@pytest.mark.parametrize('distance', [0.9, 1.1, 1.5, 2.5, 4.0])
def test_a_disc_as_large_as_the_largest_circle_is_measured_where_it_is(distance):
    """Half its fits came out above max_radius by noise and were refused, and near the
    laser its group was narrower than its tangents' chord (the beams meeting its edges at
    under the grazing angle break off): either way the spanning circle replaced the fit,
    its centre 0.2-0.3 m off, so that a pillar's track jumped and never stood still."""
    cfg = SegmentationConfig()
    spec = LaserSpec(noise=0.01)
    truth = distance * np.array([np.cos(0.3), np.sin(0.3)])
    for s in range(20):
        c = measure(take(spec, [truth], [cfg.max_radius], seed=s), cfg=cfg)
        assert len(c.radii) == 1, s
        assert np.hypot(*(c.centers[0] - truth)) < 0.03, (s, c.centers[0])
        assert c.radii[0] == pytest.approx(cfg.max_radius, abs=0.03)


def test_a_pillar_as_large_as_the_largest_circle_stands_still_as_the_robot_drives_by():
    """Its fits jumping between the fit and the spanning circle, such a pillar (in
    fig7_complex) never stood still as the robot passed it, its motion unknown, and the
    braking check took the filter's guess of it for a charge and stopped the robot."""
    cfg = SegmentationConfig()
    pillar, spec, p = np.array([[3.5, -1.2]]), LaserSpec(noise=0.01), Perception()
    standing = []
    for k in range(40):
        t, pose = k * 0.1, (0.8 * k * 0.1, 0.0, 0.0)
        p.process(take(spec, pillar, [cfg.max_radius], pose=pose, stamp=t, seed=k), pose)
        tracks = p.tracks(t)
        near = np.hypot(*(tracks.centers - pillar).T) < 0.5
        assert near.sum() == 1 and not np.any(tracks.velocities[near]), k
        standing.append(bool(tracks.still_for[near][0] > 0))
    assert np.mean(standing[10:]) > 0.9


def test_the_visible_chord_ends_where_the_beams_meet_the_disc_at_the_grazing_angle():
    r, d = np.array([0.3, 0.6, 0.6]), np.array([1.0, 0.8, 5.0])
    assert np.allclose(visible_chord(r, d, 0.0), 2 * r * np.sqrt(1 - (r / d) ** 2))
    lam = np.radians(10.0)
    half = visible_chord(r, d, lam) / 2
    beta = np.arcsin(half / r)                     # central angle of the chord's end
    end = np.column_stack([d - r * np.cos(beta), r * np.sin(beta)])   # laser at 0
    normal = np.column_stack([-np.cos(beta), np.sin(beta)])   # centre at (d, 0)
    incidence = np.arcsin(np.einsum('ij,ij->i', -end, normal) / np.hypot(*end.T))
    assert np.allclose(incidence, lam)


def test_a_near_walker_at_three_centimetres_of_noise_is_one_circle():
    """At 0.6-1.5 m a walker spans 60-120 beams; cut on the raw ranges, 3 cm of noise
    split it into two or more circles in 30-70 % of the scans, centres 0.2 m off."""
    spec = LaserSpec(noise=0.03)
    for d in (0.6, 0.8, 1.0, 1.5):
        for s in range(20):
            c = measure(take(spec, [[d, 0.0]], [0.3], seed=s))
            assert len(c.radii) == 1, (d, s)
            assert np.hypot(*(c.centers[0] - [d, 0.0])) < 0.08, (d, s)


def test_the_levels_groups_are_cut_at_are_medians_that_keep_edges():
    """core.perception.segmentation.median_ranges (compiled and not) against np.median over the
    returns within the arc, on ranges with steps and missing beams."""
    rng = np.random.default_rng(3)
    beams = np.sort(rng.choice(400, 300, replace=False))
    ranges = np.repeat(rng.uniform(0.3, 6.0, 10), 30) + rng.normal(0.0, 0.03, 300)
    inc, arc = np.radians(0.375), 0.05
    expect = []
    for i in range(300):
        h = min(3, int(arc / (2 * ranges[i] * inc)))
        expect.append(np.median(ranges[np.abs(beams - beams[i]) <= h]))
    for run in (median_ranges, getattr(median_ranges, 'py_func', median_ranges)):
        assert np.allclose(run(ranges, beams, inc, arc, 3), expect)
    step = np.r_[np.full(20, 1.0), np.full(20, 1.5)]
    level = median_ranges(step, np.arange(40), inc, arc, 3)
    assert np.array_equal(level, step)


def test_two_touching_discs_are_two_circles_and_a_wall_is_none():
    c = measure(take(LASER, [[3.0, -0.26], [3.2, 0.26]], [0.25, 0.25]))
    assert len(c.radii) == 2
    for truth in ([3.0, -0.26], [3.2, 0.26]):
        assert np.min(np.hypot(*(c.centers - truth).T)) < 0.03
    wall = np.array([[2.0, -3.0, 2.1, 3.0]])
    c = measure(take(LASER, [], [], wall))
    assert len(c.radii) == 0 and np.all(c.member == -1)


def cut_at_peaks(r, s, e, shortest, prominence):
    """The splitting rule written out recursively: [(start, end), ...] of ranges r[s..e]."""
    if e - s + 1 >= shortest:
        seg = r[s:e + 1]
        peak = [seg[i] - max(seg[:i].min(), seg[i + 1:].min()) for i in range(1, len(seg) - 1)]
        i = int(np.argmax(peak)) + 1
        if peak[i - 1] > prominence:
            return cut_at_peaks(r, s, s + i - 1, shortest, prominence) + \
                cut_at_peaks(r, s + i, e, shortest, prominence)
    return [(s, e)]


def test_groups_are_cut_at_every_peak_between_two_objects():
    """core.perception.segmentation.split_at_peaks (compiled, and uncompiled) against the rule
    written out recursively, on random ranges of one to four valleys (objects) per group."""
    rng, cuts = np.random.default_rng(5), 0
    for _ in range(200):
        r = np.concatenate([2.0 + rng.uniform(0.0, 0.3) * np.linspace(-1, 1, n) ** 2
                            + rng.normal(0.0, 0.01, n) for n in rng.integers(2, 15, 4)])
        starts = np.unique(np.concatenate([[0], rng.integers(1, len(r), 2)]))
        ends = np.append(starts[1:], len(r)) - 1
        expect = [p for s, e in zip(starts, ends) for p in cut_at_peaks(r, s, e, 6, 0.05)]
        cuts += len(expect) - len(starts)
        for run in (split_at_peaks, getattr(split_at_peaks, 'py_func', split_at_peaks)):
            got = run(r, starts, ends, 6, 0.05)
            assert list(zip(*got)) == expect
    assert cuts > 100


def test_a_block_s_straight_face_is_structure_and_a_walker_s_arc_a_circle():
    """The face of a box 0.6 m wide seen straight on (with noise) is no circle, its returns
    structure; the front of a walker of 0.3 m as wide, and part of one, stay circles."""
    noisy = LaserSpec(noise=0.01)
    box = np.array([[2.0, -0.3, 2.6, 0.3]])
    c = measure(take(noisy, np.zeros((0, 2)), np.zeros(0), box))
    assert len(c.radii) == 0 and c.wide.sum() >= 20
    walker = measure(take(noisy, [[2.3, 0.0]], [0.3]))
    assert len(walker.radii) == 1 and walker.centers[0] == pytest.approx([2.3, 0.0], abs=0.06)
    hidden = take(noisy, [[2.3, 0.0], [1.2, 0.12]], [0.3, 0.05])      # a pole before it
    part = measure(hidden)
    assert any(np.hypot(*(part.centers - [2.3, 0.0]).T) < 0.15)


def test_a_person_s_two_legs_are_one_circle():
    c = measure(take(LASER, [[2.0, -0.12], [2.0, 0.12]], [0.06, 0.06]))
    assert len(c.radii) == 1
    assert np.allclose(c.centers[0], [2.05, 0.0], atol=0.06)


def test_a_small_square_is_measured_no_wider_than_it_is():
    spec, radii = LaserSpec(noise=0.01), []
    for d, a, seed in itertools.product((0.6, 1.0, 2.0), np.radians([5, 15, 25, 35]),
                                        range(3)):
        c = d * np.array([np.cos(a), np.sin(a)])          # a face and a corner in view
        box = np.array([[c[0] - 0.075, c[1] - 0.075, c[0] + 0.075, c[1] + 0.075]])
        radii.append(measure(take(spec, [], [], box, seed=seed)).radii.max())
    assert max(radii) <= 0.075 * math.sqrt(2) + 0.01   # fitted freely: up to 0.27 m


def test_a_disc_partly_hidden_is_flagged_occluded():
    c = measure(take(LASER, [[2.0, 0.0], [4.0, 0.3]], [0.2, 0.4]))
    far = np.argmax(c.centers[:, 0])
    assert c.occluded[far] and not c.occluded[1 - far]
    edge = 2.0 * np.array([math.cos(LASER.fov / 2), math.sin(LASER.fov / 2)])
    c = measure(take(LASER, [edge], [0.3]))            # half outside the field of view
    assert c.occluded.tolist() == [True]


def test_a_far_disc_s_sliver_past_a_wall_s_end_is_flagged_occluded():
    """The wall's returns (a wide group, no circle) lie beside the sliver in beam order:
    the sliver's nearest return was once taken over them too, so the wall, nearer than
    its neighbouring beam, hid nothing."""
    c = measure(take(LASER, [[4.4, 1.3]], [0.4], boxes=np.array([[1.0, 0.45, 2.0, 1.5]])))
    assert len(c.radii) == 1 and c.radii[0] < 0.1
    assert c.occluded.tolist() == [True]


def walk(tracker, truth, steps, noise=0.01, dt=0.1, seed=0, hidden=None):
    """Feed centres truth(t) -> (M, 2) with noise; hidden(t) -> (M,) bool leaves some out."""
    rng = np.random.default_rng(seed)
    ids = []
    for k in range(steps):
        t = k * dt
        c = truth(t)
        keep = np.ones(len(c), bool) if hidden is None else ~hidden(t)
        z = c[keep] + rng.normal(0.0, noise, c[keep].shape)
        got = tracker.update(t, z, np.full(len(z), 0.25))
        full = np.full(len(c), -1)
        full[keep] = got
        ids.append(full)
    return np.array(ids)


def test_the_filter_converges_to_a_walker_s_velocity():
    tr = KalmanTracker()
    walk(tr, lambda t: np.array([[1.0 + 0.5 * t, 2.0]]), 30)
    tracks = tr.tracks(2.9)
    assert len(tracks) == 1 and tracks.observed[0]
    assert np.hypot(*(tracks.velocities[0] - [0.5, 0.0])) < 0.1
    assert tracks.velocity_std[0] > 0 and tracks.position_std[0] < 0.05


def test_moving_ids_name_the_tracks_that_move():
    tr = KalmanTracker()
    ids = walk(tr, lambda t: np.array([[1.0 + 0.5 * t, 2.0], [3.0, -1.0]]), 30)
    walker, pillar = ids[-1]
    assert tr.moving_ids([walker, pillar, -1, tr.next_id]).tolist() == [True, False, False,
                                                                        False]
    assert KalmanTracker().moving_ids([0, -1]).tolist() == [False, False]


def test_a_track_inside_a_better_one_is_a_duplicate_unless_both_pass_each_other():
    """core.perception.kalman_tracker.duplicates (compiled, and uncompiled) against the rule
    written out with numpy over all pairs, on random tracks crowded in a 2 m square."""
    rng, found, passed = np.random.default_rng(4), 0, 0
    for _ in range(200):
        n = int(rng.integers(0, 12))
        x = np.column_stack([rng.uniform(0, 2, (n, 2)), rng.uniform(-1, 1, (n, 2))])
        radius, spread = rng.uniform(0.05, 0.4, n), rng.uniform(0.0, 0.6, n)
        astir = rng.uniform(size=n) < 0.8
        moving = astir & (rng.uniform(size=n) < 0.5)
        hits, ids = rng.integers(1, 4, n), rng.permutation(n)
        inside = np.hypot(*(x[:, None, :2] - x[None, :, :2]).transpose(2, 0, 1)) \
            < np.maximum(radius[:, None], radius[None])
        apart = np.hypot(*(x[:, None, 2:] - x[None, :, 2:]).transpose(2, 0, 1))
        both = moving[:, None] & moving[None]
        known = both | (apart ** 2 > spread[:, None] ** 2 + spread[None] ** 2)
        passing = (moving[:, None] | moving[None]) & astir[:, None] & astir[None] \
            & (apart > 0.3) & known
        better = (hits[None] > hits[:, None]) | ((hits[None] == hits[:, None])
                                                 & (ids[None] < ids[:, None]))
        expect = (inside & ~passing & better).any(axis=1)
        found += expect.sum()
        passed += (inside & passing & better & ~both).any(axis=1).sum()
        for run in (duplicates, getattr(duplicates, 'py_func', duplicates)):
            assert run(x, radius, moving, astir, spread, hits, ids,
                       0.3).tolist() == expect.tolist()
    assert found > 50 and passed > 10


def test_a_walker_not_yet_known_to_move_is_kept_as_a_moving_one_passes_it():
    """A walker heading north, seen partly hidden for its first scans (so its motion is
    not yet evident when the two meet), is passed 0.15 m off by a walker tracked heading
    west for 2 s: its track is no duplicate of the other's, and keeps its id through the
    pass."""
    tr, rng = KalmanTracker(), np.random.default_rng(1)
    west = lambda t: np.array([1.5 - 0.5 * t, 0.0])                    # noqa: E731
    north = lambda t: np.array([0.15, -1.5 + 0.5 * t])                 # noqa: E731
    given, met = [], []
    for k in range(45):
        t = 0.1 * k
        centers = np.array([west(t), north(t)]) if t >= 2.0 else west(t)[None]
        partial = np.array([False, t < 2.6])[:len(centers)]
        ids = tr.update(t, centers + rng.normal(0.0, 0.01, centers.shape),
                        np.full(len(centers), 0.3), partial=partial)
        if t >= 2.2:
            given.append(ids)
        if t >= 2.0 and np.hypot(*(north(t) - west(t))) < 0.3 and not met:
            met = tr.moving_ids(ids).tolist()          # as the two discs first overlap
    assert met == [True, False]
    given = np.array(given)
    assert np.all(given[:, 1] == given[0, 1]) and np.all(given[:, 0] == given[0, 0])
    north_track = tr.tracks(4.4).velocities[tr.track_ids(4.4) == given[0, 1]]
    assert np.hypot(*(north_track[0] - [0.0, 0.5])) < 0.15


def test_two_crossing_walkers_keep_their_ids():
    tr = KalmanTracker()
    truth = lambda t: np.array([[-2.0 + 0.8 * t, -2.0 + 0.8 * t],    # noqa: E731
                                [2.0 - 0.8 * t, -1.4 + 0.8 * t]])     # 0.6 m apart at best
    ids = walk(tr, truth, 50, noise=0.02)
    assert np.all(ids[:, 0] == ids[0, 0]) and np.all(ids[:, 1] == ids[0, 1])
    assert ids[0, 0] != ids[0, 1]


def test_two_walkers_passing_in_line_with_the_laser_keep_ids_and_headings():
    """One hides the other, then both are one group: neither track is dropped as a
    duplicate nor pulled onto the other's path."""
    p, rng = Perception(), np.random.default_rng(0)
    truth = lambda t: np.array([[2.65, -0.5 + 0.6 * t], [2.76, 2.5 - 0.43 * t]])  # noqa
    for k in range(60):
        t = 0.1 * k
        scan, _ = LaserSpec(noise=0.01).read((0.0, 0.0, 0.0), truth(t), np.full(2, 0.25),
                                             NO_BOXES, rng, t)
        p.process(scan, (0.0, 0.0, 0.0))
        tracks, ids = p.tracks(t), p.tracker.track_ids(t)
        near = np.hypot(*(tracks.centers[:, None] - truth(t)[None]).transpose(2, 0, 1))
        if k == 15:
            first = ids[near.argmin(axis=0)]
        if k >= 15:
            got = near.argmin(axis=0)
            assert np.all(near[got, [0, 1]] < 0.3) and np.all(ids[got] == first), t
            assert tracks.velocities[got[0], 1] > 0.3 and tracks.velocities[got[1], 1] < -0.2


def test_a_measurement_whose_track_is_dropped_in_the_same_scan_is_given_no_other_s_id():
    # a track that comes inside a better one's disc is dropped as a duplicate in the very
    # update that gave it its measurement; that measurement was returned with the id of
    # the track before it in the table (here the pillar's), as if the pillar had taken it
    tr = KalmanTracker()
    for k in range(5):                                      # a pillar, seen alone first
        tr.update(0.1 * k, [[0.0, 0.0]], [0.5])
    pillar = tr.ids[0]
    given = []
    for k in range(5, 15):                                  # a small thing coming at it
        got = tr.update(0.1 * k, [[0.0, 0.0], [1.3 - 0.1 * (k - 5), 0.0]], [0.5, 0.2])
        given.append((got[1], tr.ids.tolist()))
    assert any(g not in ids for g, ids in given)          # dropped at some scan ...
    assert all(g != pillar for g, _ in given)               # ... never given as the pillar


def test_a_walker_coasts_through_an_occlusion():
    tr = KalmanTracker(TrackerConfig(timeout=1.0))
    ids = walk(tr, lambda t: np.array([[0.5 * t, 0.0]]), 40,
               hidden=lambda t: np.array([1.5 <= t < 2.2]))
    seen = ids[ids[:, 0] >= 0, 0]
    assert len(set(seen.tolist())) == 1                # the same id after the gap
    tracks = tr.tracks(3.9)
    assert np.hypot(*(tracks.centers[0] - [1.95, 0.0])) < 0.1


def test_a_walker_lost_behind_a_pillar_is_found_again_with_its_velocity():
    """Hidden for 2 s, its predicted spread outgrows max_position_std within about one:
    lost, it is given out no more, and it takes the walker's first measurement when the
    walker comes out, moving at once (re-born, it was unknown for another second)."""
    cfg = TrackerConfig(max_position_std=0.5, hidden_timeout=3.0)
    tr, rng = KalmanTracker(cfg), np.random.default_rng(0)
    hidden = lambda c, r: np.zeros(len(c), bool)               # noqa: E731
    ids, given = [], []
    for k in range(45):
        t = 0.1 * k
        z = np.array([[0.5 * t, 1.0]]) + rng.normal(0.0, 0.01, (1, 2))
        z = z[:0] if 2.0 <= t < 4.0 else z
        out = tr.update(t, z, np.full(len(z), 0.25), hidden)
        ids += out.tolist()
        given.append(len(tr.tracks(t, confirmed_only=True)))
    assert len(set(ids)) == 1
    assert given[25] == 1 and given[35] == 0                 # coasting, then lost
    tracks = tr.tracks(4.0)
    assert tracks.observed.tolist() == [True]
    assert np.hypot(*(tracks.velocities[0] - [0.5, 0.0])) < 0.15
    assert tr.track_ids(4.0).tolist() == ids[:1]


def test_a_pillar_s_track_does_not_take_a_walker_coming_out_from_behind_it():
    """Hidden for a second, the pillar's gate has grown to a metre; standing, its track
    takes only a centre within its disc, and the walker 0.9 m off starts its own."""
    tr, rng = KalmanTracker(), np.random.default_rng(1)
    hidden = lambda c, r: np.zeros(len(c), bool)               # noqa: E731
    for k in range(40):
        t = 0.1 * k
        z = np.array([[3.0, 0.0]]) + rng.normal(0.0, 0.01, (1, 2))
        z = z[:0] if t >= 3.0 else z
        tr.update(t, z, np.full(len(z), 0.5), hidden)
    pillar = tr.ids[0]
    assert tr.standing(3.9, 1.0).tolist() == [True]
    walker = tr.update(4.0, np.array([[3.9, 0.2]]), np.array([0.25]), hidden)
    assert walker[0] != pillar and pillar in tr.track_ids(4.0)
    stand = tr.tracks(4.0).centers[tr.track_ids(4.0) == pillar][0]
    assert np.hypot(*(stand - [3.0, 0.0])) < 0.05


def test_a_walker_turning_back_keeps_a_known_velocity_through_the_turn():
    """Neither model fits the turn for a few scans; released at the first of them, the
    track's velocity went unknown for about half a second as it came back."""
    def known(cfg):
        tr, rng, out = KalmanTracker(cfg), np.random.default_rng(2), []
        for k in range(50):
            t = 0.1 * k
            x = 0.5 * t if t < 3.0 else 1.5 - 0.5 * (t - 3.0)
            tr.update(t, np.array([[x, 1.0]]) + rng.normal(0.0, 0.01, (1, 2)), [0.25])
            out.append(bool(tr.tracks(t).observed[0]) if k >= 10 else True)
        return np.array(out), tr.tracks(4.9).velocities[0]
    held, u = known(TrackerConfig())
    assert held.all() and u[0] < -0.3
    released, _ = known(TrackerConfig(release_time=0.0))
    assert not released[30:].all()


def test_a_circle_sliding_to_and_fro_is_not_held_moving_between_its_runs_of_evidence():
    """A circle fitted to a block's corner slides to and fro as the view turns: a run of
    a few scans passes for motion, and held for release_time after each such run, as a
    walker's long run is, it stayed moving (its disc swept ahead of the robot) through
    nearly all of 8 s."""
    tr, rng, moving = KalmanTracker(TrackerConfig()), np.random.default_rng(1), []
    for k in range(80):
        t = 0.1 * k
        x = 1.0 + 0.2 * np.sin(2 * np.pi * t / 1.5)
        tr.update(t, np.array([[x, 1.0]]) + rng.normal(0.0, 0.02, (1, 2)), [0.2])
        moving.append(bool(tr.moving()[0]))
    assert any(moving) and np.mean(moving[12:]) < 0.4


def test_a_standing_disc_stands_still_and_a_hidden_track_outlives_the_timeout():
    tr = KalmanTracker(TrackerConfig(timeout=0.5, hidden_timeout=3.0))
    walk(tr, lambda t: np.array([[3.0, 1.0]]), 20)
    still = tr.tracks(1.9, still_for=0.5)
    assert len(still) == 1 and np.all(still.velocities == 0) and still.observed[0]
    for k in range(20, 30):                            # out of view for a second
        tr.update(k * 0.1, np.zeros((0, 2)), np.zeros(0), lambda c, r: np.zeros(len(c), bool))
    assert len(tr) == 1
    for k in range(30, 40):                            # in view, not there: dropped
        tr.update(k * 0.1, np.zeros((0, 2)), np.zeros(0))
    assert len(tr) == 0


def test_a_centre_that_shifts_with_the_view_but_stays_put_settles_and_a_walker_does_not():
    """A circle fitted to a block's corner slides back and forth as the view of it turns:
    no motion, but the constant-velocity model explains a slide as well as standing does;
    kept within settle_radius for settle_time it stands still. A slow walker strays from
    wherever it was and never does."""
    corner = lambda t: np.array([[3.0 + 0.15 * np.sin(1.5 * t), 1.0]])  # noqa: E731
    for cfg, settles in ((TrackerConfig(), True), (TrackerConfig(settle_time=np.inf), False)):
        tr = KalmanTracker(cfg)
        walk(tr, corner, 60, noise=0.0)
        assert (len(tr.tracks(5.9, still_for=1.0)) == 1) is settles
        assert not tr.moving().any()
    tr = KalmanTracker()
    walk(tr, lambda t: np.array([[1.0 + 0.15 * t, 2.0]]), 60, noise=0.03)
    assert len(tr.tracks(5.9, still_for=0.0)) == 0


def test_a_walker_seen_partly_hidden_for_a_second_keeps_moving():
    """Partial views do not weigh in the evidence: counted as scans that told nothing,
    five of them faded a walker's evidence below ``moving_evidence``."""
    tr = KalmanTracker()
    walk(tr, lambda t: np.array([[1.0 + 0.4 * t, 2.0]]), 50)
    rng = np.random.default_rng(1)
    for k in range(50, 60):
        t = k * 0.1
        centre = np.array([[1.0 + 0.4 * t, 2.0]]) + rng.normal(0.0, 0.02, (1, 2))
        tr.update(t, centre, np.full(1, 0.25), partial=np.ones(1, bool))
        tracks = tr.tracks(t)
        assert tracks.observed[0] and np.hypot(*(tracks.velocities[0] - [0.4, 0.0])) < 0.1


def test_new_tracks_have_no_velocity_until_they_move():
    tr = KalmanTracker()
    walk(tr, lambda t: np.array([[2.0, 0.0]]), 4, noise=0.03)
    t = tr.tracks(0.3)
    assert not t.observed[0] and np.all(t.velocities == 0)


def test_the_braking_check_takes_an_undecided_walker_where_the_filter_sends_it():
    """A confirmed track whose motion is not yet evident: the objective assumes it
    standing (unknown speed), the braking check's best guess (Tracks.path) follows the
    filter."""
    tr = KalmanTracker()
    walk(tr, lambda t: np.array([[2.0 + 0.8 * t, 0.0]]), 5, noise=0.005)
    t = tr.tracks(0.4)
    assert not t.observed[0] and np.all(t.velocities == 0)
    assert np.allclose(t.predicted(np.array([1.0]), assumed=True)[0], t.centers)
    guess = t.predicted(np.array([0.0, 1.0]))[:, 0]
    assert np.hypot(*(guess[0] - [2.32, 0.0])) < 0.05         # where it is now
    assert 0.4 < guess[1, 0] - guess[0, 0] < 1.2 and abs(guess[1, 1] - guess[0, 1]) < 0.2


def test_pose_at_a_stamp_is_interpolated_on_a_rotating_robot():
    h = PoseHistory()
    w = 0.5
    for k in range(11):                               # turning on the spot, odometry at 100 Hz
        h.add(k * 0.01, 0.0, 0.0, w * k * 0.01, 0.0, w)
    pose = h.at(0.055)
    assert pose[2] == pytest.approx(w * 0.055, abs=1e-9)
    assert h.at(0.1 + 0.05)[2] == pytest.approx(w * 0.15, abs=1e-9)     # extrapolated
    assert h.at(-1.0) is None and h.at(5.0) is None
    # a point 5 m ahead, seen at the stamp's pose, lands where it is; at the newest pose
    # it would be 50 ms x 0.5 rad/s x 5 m = 12 cm off
    scan = Scan(np.array([5.0]), 0.0, 0.01, 0.1, 30.0, 0.05)
    truth = 5.0 * np.array([np.cos(w * 0.05), np.sin(w * 0.05)])
    at_stamp = scan.points(h.at(scan.stamp))[0][0]
    newest = scan.points(h.at(0.1))[0][0]
    assert np.hypot(*(at_stamp - truth)) < 1e-6
    assert np.hypot(*(newest - truth)) > 0.1


def test_laser_mounting_pose():
    pose = LaserPose(0.1, 0.0, np.pi).in_world(1.0, 2.0, np.pi / 2)
    assert np.allclose(pose, (1.0, 2.1, 1.5 * np.pi))


@pytest.mark.parametrize('inc, x0, y0', [(4.0 / 90, -3.02, -2.97), (3.0 / 90, -3.02, -2.97),
                                         (2 * np.pi / 90, -3.02, -2.97),
                                         (4.0 / 90, -2.95, -3.0)])
def test_the_free_space_pass_lowers_the_cells_each_one_s_nearest_beam_passed(inc, x0, y0):
    """core.perception.local_map.pass_beams (compiled, with its own atan2, walking along the rows)
    against the rule written out with numpy in float64, for lasers with a blind side
    narrower and wider than half a turn, one that sees all round and a grid whose middle
    row runs through the laser; cells within 1e-6 beams of a tie are left out."""
    rng, n, res, n_beams = np.random.default_rng(3), 60, 0.1, 90
    ranges = rng.uniform(0.5, 4.0, n_beams)
    ranges[::9], ranges[5] = np.inf, 0.0                  # saw nothing; no reading
    reach = ranges - res
    reach2 = np.where(reach > 0, reach * reach, -1.0)
    a_min = -2.0
    hit = rng.uniform(size=(n, n)) < 0.05
    before = rng.uniform(-2.0, 3.5, (2, n, n)).astype(np.float32)
    row, col = np.mgrid[0:n, 0:n]
    x, y = x0 + col * res, y0 + row * res
    b = ((np.arctan2(y, x) - a_min) % (2 * np.pi)) / inc
    beam = np.floor(b + 0.5).astype(int)
    beam[b >= 2 * np.pi / inc - 0.5] = 0              # the first beam's half before it
    tie = (np.abs(b - np.floor(b) - 0.5) < 1e-6) | (np.abs(b - 2 * np.pi / inc + 0.5) < 1e-6)
    passed = (beam < n_beams) & (x * x + y * y < reach2[np.minimum(beam, n_beams - 1)]) & ~hit
    expect = np.where(passed, np.maximum(before - np.float32(0.4), -2.0), before)
    assert 200 < passed.sum() < n * n - 200
    for run in (pass_beams, getattr(pass_beams, 'py_func', pass_beams)):   # and uncompiled
        layers = before.copy()
        run(layers, hit, x0, y0, res, a_min, inc, reach2, np.float32(-0.4), np.float32(-2.0))
        np.testing.assert_allclose(layers[:, ~tie], expect[:, ~tie], atol=1e-6)


def see(grid, scan, walls):
    """Integrate ``scan``, taken at the origin, into the LocalMap ``grid``, its returns
    structure if ``walls``, else passing beams only."""
    grid.integrate(np.zeros(2), scan.angle_min, scan.angle_increment,
                   np.where(scan.clear, np.inf, scan.ranges), np.full(len(scan.ranges), walls))


def test_the_local_map_marks_walls_clears_free_space_and_follows_the_robot():
    m = LocalMap(LocalMapConfig(size=8.0, resolution=0.1))
    wall = np.array([[2.0, -1.0, 2.1, 1.0]])
    spec = LaserSpec(noise=0.0, fov=np.pi / 2, beams=91)
    for k in range(3):
        s = take(spec, [], [], wall)
        see(m, s, True)
    assert m.lookup(m.certain(), np.array([[2.02, 0.0]]))[0]
    assert not m.lookup(m.certain(), np.array([[1.0, 0.0]]))[0]
    for k in range(5):                                 # the wall is gone: beams pass through
        s = take(spec, [], [])
        see(m, s, False)
    assert not m.occupancy().any()
    m.integrate(np.zeros(2), np.pi, 0.01, np.array([1.0]), np.array([True]))   # behind
    m.follow(np.array([2.5, 0.0]))                     # near the edge: the grid re-centres
    assert m.origin[0] == pytest.approx(-1.5)
    assert m.occupancy().sum() == 1
    assert m.field().clearance(np.array([-1.5, 0.0])) == pytest.approx(0.45, abs=0.06)


def test_the_local_map_places_a_wall_within_half_a_cell_on_either_side():
    spec, errors = LaserSpec(noise=0.0, fov=np.pi / 2, beams=91), []
    for face in 2.0 + 0.01 * np.arange(10):            # across one cell of 0.1 m
        m = LocalMap(LocalMapConfig(size=8.0, resolution=0.1))
        s = take(spec, [], [], np.array([[face, -1.0, face + 0.3, 1.0]]))
        see(m, s, True)
        errors.append(m.field().clearance(np.array([1.0, 0.0])) - (face - 1.0))
    assert np.max(np.abs(errors)) <= 0.05 + 1e-9       # half a cell
    assert abs(np.mean(errors)) < 0.01                 # the end point's own cell: -0.045


def watch_walker(p, still=np.zeros((0, 2)), radii=(), boxes=NO_BOXES):
    """Feed the Perception ``p`` 3 s of noisy scans from the origin of a 0.25 m walker
    crossing at 0.6 m/s from (3, -1.5), beside discs ``still`` (S, 2) of ``radii`` (S,)
    and ``boxes``; it is at (3, 0.24) at the last scan (t = 2.9 s)."""
    spec = LaserSpec(noise=0.01)
    for k in range(30):
        t = k * 0.1
        centers = np.vstack([[[3.0, -1.5 + 0.6 * t]], still])
        p.process(take(spec, centers, np.concatenate([[0.25], radii]), boxes, stamp=t,
                       seed=k), (0.0, 0.0, 0.0))


def test_perception_keeps_walkers_out_of_the_grid_and_walls_in_it():
    p = Perception()
    watch_walker(p, boxes=np.array([[5.0, -3.0, 5.2, 3.0]]))   # a wall inside the grid
    field = p.walls()
    assert field is not None and abs(field.clearance(np.array([4.9, 0.0])) - 0.1) < 0.04
    assert field.clearance(np.array([3.0, -1.0])) > 0.8         # the walker left no wall
    assert field.clearance(np.array([2.75, 0.24])) < 0.1        # where it is now: seen
    tracks = p.tracks(2.9)
    moving = tracks.observed & (np.hypot(*tracks.velocities.T) > 0.3)
    assert moving.sum() == 1
    assert np.hypot(*(tracks.centers[moving][0] - [3.0, 0.24])) < 0.1


@pytest.mark.parametrize('grid', [True, False])
def test_a_standing_pillar_leaves_the_obstacles_to_the_grid_that_holds_it(grid):
    p = Perception(grid=grid)
    watch_walker(p, np.array([[2.0, 1.5]]), [0.2])
    assert len(p.tracks(2.9, 0.3)) == 1                 # the pillar stands still
    obstacles, still = p.seen(2.9, 0.3)
    assert len(still) == (0 if grid else 1)             # a disc for the static world
    assert len(obstacles) == (1 if grid else 2)
    assert np.hypot(*(obstacles.centers[0] - [3.0, 0.24])) < 0.1
    if grid:                                            # the pillar's near side, as seen
        near = np.array([2.0, 1.5]) * (1 - 0.2 / np.hypot(2.0, 1.5))
        assert p.walls().clearance(near) < 0.05


def test_a_walker_brushing_past_a_pillar_leaves_the_pillar_s_track_where_it_is():
    """A walker passing so close that its disc touches a pillar's (one group in the scan,
    no gap between them): the pillar's track stays within 5 cm of the pillar throughout,
    and the walker keeps one id from when it is first known to move."""
    p, rng = Perception(), np.random.default_rng(0)
    pillar = np.array([3.0, 0.0])
    walker = lambda t: np.array([1.0 + 0.5 * t, 0.7])                # noqa: E731
    drift, ids = [], set()
    for k in range(100):
        t = 0.1 * k
        scan, _ = LaserSpec(noise=0.01).read((0.0, 0.0, 0.0), np.array([pillar, walker(t)]),
                                             np.array([0.4, 0.3]), NO_BOXES, rng, t)
        p.process(scan, (0.0, 0.0, 0.0))
        if t >= 2.0:
            tr = p.tracker
            drift.append(np.hypot(*(tr.x[:, :2] - pillar).T).min())
            near = np.hypot(*(tr.x[:, :2] - walker(t)).T) < 0.2
            ids |= set(tr.ids[near & tr.moving()].tolist())
    assert max(drift) < 0.05
    assert len(ids) == 1
