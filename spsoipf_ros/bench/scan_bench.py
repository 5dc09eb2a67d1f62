"""Time the laser perception per scan, on simulated scans and on a recorded bag.

``spsoipf-scan-bench [--repeats N] [--bag BAG --out DIR]``. Simulated: a Hokuyo-like scan
(720 beams over 270 deg, 1 cm noise) from the middle of a 16 m square room, with 0, 10 or
50 walkers of 0.25 m in view (at 1-7 m, 0.5 m/s), the perception (segmentation, circles,
tracker) with and without the occupancy grid update: median and p99 per scan. ``--bag``: a
recorded ROS 1 or ROS 2 bag holding sensor_msgs/LaserScan on ``--topic`` (the laser taken
as standing still at the origin): time per real scan, how many track ids were used, how
long confirmed tracks lived, how fast the moving ones moved, and a figure of the tracks over
the occupancy grid in DIR/real_scans.png. ``--against CHECKOUT`` (another version of this
repository) times that version's perception and this one's on the simulated scans in
turn, round by round in one process, so that a noisy machine slows both alike.
"""
import argparse
import pathlib
import time
from types import SimpleNamespace

import numpy as np

from spsoipf_ros.bench.step_timing import ROUNDS, load_core, side_by_side
from spsoipf_ros.cli import console, number
from spsoipf_ros.core.perception import laser
from spsoipf_ros.core.perception import pipeline as perception
from spsoipf_ros.core.perception.laser import Scan
from spsoipf_ros.core.perception.pipeline import Perception

THIS = SimpleNamespace(laser=laser, perception=perception)
"""This version's laser and perception modules (what is timed by default)."""

ROOM = np.array([[-8.0, -8.0, 8.0, -7.8], [-8.0, 7.8, 8.0, 8.0], [-8.0, -8.0, -7.8, 8.0],
                 [7.8, -8.0, 8.0, 8.0]])


def time_simulated(walkers, grid, repeats, seed=0, core=THIS):
    """(median, p99) [ms] of ``core``'s Perception.process, mean circles per scan and the
    times (repeats,) [ms]."""
    rng = np.random.default_rng(seed)
    spec = core.laser.LaserSpec()
    bearing = rng.uniform(-2.2, 2.2, walkers)
    start = rng.uniform(1.0, 7.0, walkers)[:, None] * np.column_stack(
        [np.cos(bearing), np.sin(bearing)])
    heading = rng.uniform(-np.pi, np.pi, walkers)
    vel = 0.5 * np.column_stack([np.cos(heading), np.sin(heading)])
    p = core.perception.Perception(grid=grid)
    times, found = [], []
    for k in range(repeats + 10):
        t = 0.1 * k
        centers = start + vel * (0.1 * (k % 20))          # back and forth within 1 m
        scan, _ = spec.read((0.0, 0.0, 0.0), centers, np.full(walkers, 0.25), ROOM, rng, t)
        t0 = time.perf_counter()
        r = p.process(scan, (0.0, 0.0, 0.0))
        if k >= 10:
            times.append(time.perf_counter() - t0)
            found.append(len(r.radii))
    ms = np.array(times) * 1e3
    return float(np.median(ms)), float(np.percentile(ms, 99)), float(np.mean(found)), ms


def compare(repeats, other):
    """Print median and p99 [ms] per scan of ``other``'s perception (modules) and of this
    version's, each taking ROUNDS turns of ``repeats / ROUNDS`` scans, alternately."""
    print('| walkers in view | grid | against: median / p99 [ms] | this: median / p99 [ms] '
          '| this / against (median) |')
    print('|---:|---|---:|---:|---:|')
    per = max(1, repeats // ROUNDS)
    for walkers in (0, 10, 50):
        for grid in (True, False):
            (ma, pa), (mt, pt) = side_by_side(
                lambda core, r: time_simulated(walkers, grid, per, seed=r, core=core)[-1],
                other, THIS)
            print(f'| {walkers} | {"yes" if grid else "no"} | {ma:.2f} / {pa:.2f} | '
                  f'{mt:.2f} / {pt:.2f} | {mt / ma:.2f} |', flush=True)


def read_scans(path, topic='/scan'):
    """The sensor_msgs/LaserScan messages of a bag (ROS 1 or rosbag2, by the ``rosbags``
    package) on ``topic``, as core.perception.laser.Scan, in order."""
    from rosbags.highlevel import AnyReader
    with AnyReader([pathlib.Path(path)]) as reader:
        conns = [c for c in reader.connections if c.topic == topic]
        scans = sorted({c.topic for c in reader.connections
                        if c.msgtype == 'sensor_msgs/msg/LaserScan'})
        if not conns or conns[0].msgtype != 'sensor_msgs/msg/LaserScan':
            raise ValueError(f'{path}: no LaserScan topic {topic}; its LaserScan topics: '
                             f'{", ".join(scans) or "none"} (--topic)')
        for conn, _, raw in reader.messages(connections=conns):
            m = reader.deserialize(raw, conn.msgtype)
            yield Scan(np.asarray(m.ranges, dtype=float), m.angle_min, m.angle_increment,
                       m.range_min, m.range_max, m.header.stamp.sec + m.header.stamp.nanosec
                       * 1e-9)


def track_real(scans, perception=None):
    """Run the perception over ``scans`` from a laser standing at the origin. Returns
    (Perception, per-scan times [s], {id: [(stamp, centre, velocity, moving)]}) for the
    confirmed tracks."""
    p = perception or Perception()
    times, tracks = [], {}
    for s in scans:
        t0 = time.perf_counter()
        p.process(s, (0.0, 0.0, 0.0))
        times.append(time.perf_counter() - t0)
        shown = p.tracker.tracks(s.stamp, confirmed_only=True)
        moving = shown.observed & (np.hypot(*shown.velocities.T) > 0)
        for i, c, u, m in zip(p.tracker.track_ids(s.stamp, confirmed_only=True),
                              shown.centers, shown.velocities, moving):
            tracks.setdefault(int(i), []).append((s.stamp, c, u, bool(m)))
    return p, np.array(times), tracks


def track_stats(p, tracks):
    """Facts about real tracks: ids used, confirmed, lifetimes [s] of confirmed ones, the
    median speed [m/s] of each track that moved, and the share of the moving tracks' time
    spent inside the walls the grid holds."""
    life = np.array([v[-1][0] - v[0][0] for v in tracks.values()])
    speed = [np.median([np.hypot(*x[2]) for x in v if x[3]]) for v in tracks.values()
             if any(x[3] for x in v) and v[-1][0] - v[0][0] >= 2.0]
    walls = p.map.certain()
    inside = [p.map.lookup(walls, np.array([x[1] for x in v if x[3]])).mean()
              for v in tracks.values() if any(x[3] for x in v)]
    return dict(ids=p.tracker.next_id, confirmed=len(tracks), life=life,
                speeds=np.array(speed), in_walls=np.array(inside))


def plot_real(p, tracks, path):
    from spsoipf_ros.tools.plot import plt, save
    fig, ax = plt.subplots(figsize=(7, 6))
    m = p.map
    n = m.cells * m.cfg.resolution
    ax.imshow(m.occupancy(), origin='lower', cmap='Greys', extent=(
        m.origin[0], m.origin[0] + n, m.origin[1], m.origin[1] + n), alpha=0.8)
    for i, v in tracks.items():
        c = np.array([x[1] for x in v])
        if v[-1][0] - v[0][0] >= 2.0 and any(x[3] for x in v):
            ax.plot(c[:, 0], c[:, 1], lw=1.0)
    ax.plot(0, 0, 'k^', ms=10, label='laser')
    ax.set_aspect('equal')
    ax.set_xlabel('x [m] (laser frame)')
    ax.set_ylabel('y [m]')
    ax.set_title('confirmed moving tracks living 2 s or more, over the local grid')
    ax.legend(loc='upper right')
    save(fig, path)


@console('spsoipf-scan-bench')
def main(argv=None):
    ap = argparse.ArgumentParser(prog='spsoipf-scan-bench', description=__doc__.splitlines()[0])
    ap.add_argument('--repeats', type=number(int, 1), default=300)
    ap.add_argument('--bag', help='a recorded bag with LaserScan messages')
    ap.add_argument('--topic', default='/scan')
    ap.add_argument('--out', default='.', help='folder for the real-scan figure')
    ap.add_argument('--against', metavar='CHECKOUT',
                    help="another checkout of this repository: time its perception beside "
                         "this one's")
    a = ap.parse_args(argv)
    if a.against:
        compare(a.repeats, load_core(a.against, ('laser', 'perception')))
        return
    scans = list(read_scans(a.bag, a.topic)) if a.bag else None   # a bad bag: at once
    print('| walkers in view | grid | circles / scan | median [ms] | p99 [ms] |')
    print('|---:|---|---:|---:|---:|')
    for walkers in (0, 10, 50):
        for grid in (True, False):
            med, p99, found, _ = time_simulated(walkers, grid, a.repeats)
            print(f'| {walkers} | {"yes" if grid else "no"} | {found:.1f} | {med:.2f} | '
                  f'{p99:.2f} |', flush=True)
    if a.bag:
        p, times, tracks = track_real(scans)
        s = track_stats(p, tracks)
        ms = times * 1e3
        print(f'\n{len(times)} real scans: median {np.median(ms):.2f} ms, p99 '
              f'{np.percentile(ms, 99):.2f} ms per scan')
        print(f'track ids used {s["ids"]}, confirmed {s["confirmed"]}; confirmed lifetimes '
              f'median {np.median(s["life"]):.1f} s, p90 {np.percentile(s["life"], 90):.1f} s, '
              f'longest {s["life"].max():.1f} s; {np.sum(s["life"] >= 5)} lived 5 s or more, '
              f'holding {s["life"][s["life"] >= 5].sum() / s["life"].sum():.0%} of the '
              'track time')
        sp = s['speeds']
        print(f'moving tracks living 2 s or more: {len(sp)}, median speeds p10 '
              f'{np.percentile(sp, 10):.2f}, p50 {np.median(sp):.2f}, p90 '
              f'{np.percentile(sp, 90):.2f} m/s; moving tracks mostly inside walls: '
              f'{int(np.sum(s["in_walls"] > 0.5))}')
        out = pathlib.Path(a.out)
        out.mkdir(parents=True, exist_ok=True)
        plot_real(p, tracks, out / 'real_scans.png')
        print(f'figure: {out / "real_scans.png"}')


if __name__ == '__main__':
    main()
