"""Generate the seeded scenario families of the public suite.

``spsoipf-make-suite --out DIR [--family NAME]... [--count 10] [--seed 0]`` writes
``<family>_NN.yaml``: ``static_clutter`` (static discs between start and goal, every
field solvable for the robot disc), ``crossing_crowd`` (walkers crossing the straight line
to the goal at staggered times), ``barn`` (BARN-like cluttered maps, 5-25 % filled) and
``dense_crowd`` (14-24 walkers up to 1 m/s, crossing and pacing, some turning).
Families of several robots: see bench.fleet_families. The default is the first two; the
same seed gives the same files.
"""
import argparse
import pathlib

import numpy as np
import yaml
from scipy.ndimage import gaussian_filter

from spsoipf_ros.bench import fleet_families
from spsoipf_ros.cli import console, number
from spsoipf_ros.core.base.geometry import cell_boxes
from spsoipf_ros.core.guidance.static_world import StaticWorld, shortest_path

START, GOAL, ROBOT_RADIUS = (0.0, 0.0, 0.0), (10.0, 0.0), 0.2
PASSAGE_MARGIN = 0.1
"""Clearance [m] a BARN field keeps for the robot disc along some path: twice the planner's
default safety margin, so a field is passable without grazing."""


def _r(x):
    return [_r(v) for v in x] if np.ndim(x) else round(float(x), 3)


def _scenario(name, description, obstacles, time_limit):
    return dict(name=name, description=description,
                robot=dict(start=list(START), radius=ROBOT_RADIUS), goal=list(GOAL),
                goal_tolerance=0.2, time_limit=time_limit, obstacles=obstacles)


def static_clutter(rng, name, index=0, count=1):
    """12-16 static discs of radius 0.2-0.5 m in x in [1.5, 8.5], |y| <= 2.5 m, none within
    1 m of start or goal; redrawn until the robot has a path."""
    while True:
        n = int(rng.integers(12, 17))
        centers = np.column_stack([rng.uniform(1.5, 8.5, n), rng.uniform(-2.5, 2.5, n)])
        radii = rng.uniform(0.2, 0.5, n)
        far = (np.hypot(*(centers - START[:2]).T) - radii > 1.0) \
            & (np.hypot(*(centers - GOAL).T) - radii > 1.0)
        centers, radii = centers[far], radii[far]
        world = StaticWorld(centers, radii, np.zeros((0, 4)))
        if shortest_path(world, START[:2], GOAL, ROBOT_RADIUS + 0.02, resolution=0.1,
                         iterations=0)[0] is not None:
            break
    obstacles = [dict(id=f'rock{i}', center=_r(c), radius=_r(r))
                 for i, (c, r) in enumerate(zip(centers, radii))]
    return _scenario(name, f'{len(obstacles)} static discs between start and goal',
                     obstacles, 60.0)


def crossing_crowd(rng, name, index=0, count=1):
    """5-8 walkers (radius 0.25 m, 0.3-0.7 m/s) crossing y = 0 at x in [2, 8] m at times
    2-12 s, from either side."""
    n = int(rng.integers(5, 9))
    obstacles = []
    for i in range(n):
        x, t, speed = rng.uniform(2.0, 8.0), rng.uniform(2.0, 12.0), rng.uniform(0.3, 0.7)
        side = rng.choice([-1.0, 1.0])
        obstacles.append(dict(id=f'walker{i}', center=_r([x, side * speed * t]), radius=0.25,
                              velocity=_r([0.0, -side * speed])))
    return _scenario(name, f'{n} walkers crossing the line to the goal', obstacles, 60.0)


def dense_crowd(rng, name, index=0, count=1):
    """14-24 walkers (radius 0.25 m) at 0.3-1.0 m/s, some faster than the robot: a third
    pace back and forth across the corridor (|y| <= 3 m) at x in [2, 8] m, half
    of them turning (their beat bends at the line to the goal), the rest cross y = 0 at x
    in [2, 8] m at times 1-14 s, from either side, a quarter of them at an angle."""
    n = int(rng.integers(14, 25))
    obstacles = []
    for i in range(n):
        x, speed = rng.uniform(2.0, 8.0), rng.uniform(0.3, 1.0)
        side = rng.choice([-1.0, 1.0])
        if i < n // 3:
            bend = rng.uniform(-1.5, 1.5) if rng.uniform() < 0.5 else 0.0
            beat = [[x - bend, -side * 3.0], [x, 0.0], [x + bend, side * 3.0]] if bend \
                else [[x, -side * 3.0], [x, side * 3.0]]
            obstacles.append(dict(id=f'pacer{i}', radius=0.25, waypoints=_r(beat),
                                  speed=_r(speed)))
            continue
        t, angle = rng.uniform(1.0, 14.0), rng.uniform(-0.6, 0.6) if rng.uniform() < 0.25 \
            else 0.0
        u = speed * np.array([np.sin(angle), -side * np.cos(angle)])
        obstacles.append(dict(id=f'walker{i}', center=_r(np.array([x, 0.0]) - u * t),
                              radius=0.25, velocity=_r(u)))
    return _scenario(name, f'{n} walkers crossing and pacing across the line to the goal, '
                     'up to 1 m/s', obstacles, 60.0)


BLOB_SIGMA = 1.5
"""Smoothing [cells] of the noise a BARN field is thresholded from: obstacles come in
clusters, as the cellular automaton of BARN (Perille et al. 2020) makes them."""


def barn(rng, name, index=0, count=1):
    """A BARN-like field (after Perille et al. 2020): 4.5 m x 4.5 m of 0.15 m cells, of
    which 5-25 % (the entry wall included; spread evenly over the family: field ``index``
    of ``count``) is occupied in clusters (Gaussian-smoothed noise above its fill
    quantile), entered
    through a 1.05 m corridor in a wall across its front, inside a closed lane from 2.5 m
    before it to 4 m after it; start 2 m before the field, goal 3.5 m after it; redrawn
    until the robot has a path keeping ``PASSAGE_MARGIN``."""
    res, n, before, after = 0.15, 30, 17, 27             # cells
    origin = (-before * res, -2.25 - res)
    fill = 0.025 + 0.20 * (index + rng.uniform()) / count     # + ~2.5 % of entry wall
    while True:
        noise = gaussian_filter(rng.normal(size=(n, n)), BLOB_SIGMA, mode='wrap')
        occ = np.zeros((n + 2, before + n + after), dtype=bool)   # row 0 at the bottom
        occ[0, :] = occ[-1, :] = occ[:, 0] = occ[:, -1] = True     # a closed lane
        occ[1:-1, before:before + n] = noise > np.quantile(noise, 1.0 - fill)
        occ[1:-1, before] = True                                   # the entry wall ...
        occ[n // 2 - 2:n // 2 + 5, before:before + 3] = False      # ... and its corridor
        world = StaticWorld(np.zeros((0, 2)), np.zeros(0), cell_boxes(occ, res, origin))
        if shortest_path(world, (-2.0, 0.0), (8.0, 0.0), ROBOT_RADIUS + PASSAGE_MARGIN,
                         resolution=0.05, iterations=0)[0] is not None:
            break
    field = occ[1:-1, before:before + n]
    rows = [''.join('#' if c else '.' for c in row) for row in occ[::-1]]
    return dict(name=name, description=f'BARN-like field, {field.mean():.0%} of its cells '
                'occupied', robot=dict(start=[-2.0, 0.0, 0.0], radius=ROBOT_RADIUS),
                goal=[8.0, 0.0], goal_tolerance=0.2, time_limit=60.0,
                map=dict(resolution=res, origin=[round(v, 3) for v in origin], rows=rows))


FAMILIES = {'static_clutter': static_clutter, 'crossing_crowd': crossing_crowd, 'barn': barn,
            'dense_crowd': dense_crowd, **fleet_families.FAMILIES}
DEFAULT_FAMILIES = ('static_clutter', 'crossing_crowd')


@console('spsoipf-make-suite')
def main(argv=None):
    ap = argparse.ArgumentParser(prog='spsoipf-make-suite', description=__doc__.splitlines()[0])
    ap.add_argument('--out', required=True, help='folder to write the scenario files into')
    ap.add_argument('--count', type=number(int, 1), default=10, help='scenarios per family')
    ap.add_argument('--seed', type=number(int, 0), default=0)
    ap.add_argument('--family', action='append', choices=sorted(FAMILIES),
                    help='family to write (repeatable; default: ' + ', '.join(DEFAULT_FAMILIES)
                    + ')')
    a = ap.parse_args(argv)
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    families = a.family or DEFAULT_FAMILIES
    total, done = len(families) * a.count, 0
    for family in families:
        k, make = list(FAMILIES).index(family), FAMILIES[family]
        rng = np.random.default_rng([a.seed, k])
        for i in range(a.count):
            name = f'{family}_{i:02d}'
            text = yaml.safe_dump(make(rng, name, i, a.count), sort_keys=False,
                                  default_flow_style=None)
            path, part = out / f'{name}.yaml', out / f'.{name}.yaml.part'
            part.write_text(f'# generated: spsoipf-make-suite --family {family} --seed '
                            f'{a.seed}\n{text}')
            part.replace(path)               # whole or not at all, whenever Ctrl-C comes
            done += 1
            print(f'[{done}/{total}] {path}', flush=True)
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
