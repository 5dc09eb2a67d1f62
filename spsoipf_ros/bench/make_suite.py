"""Generate the seeded scenario families of the public suite.

``spsoipf-make-suite --out scenarios [--count 10] [--seed 0]`` writes
``static_clutter_NN.yaml`` (static discs between start and goal, every field solvable for
the robot disc) and ``crossing_crowd_NN.yaml`` (walkers crossing the straight line to the
goal at staggered times). The same seed gives the same files.
"""
import argparse
import pathlib

import numpy as np
import yaml

from spsoipf_ros.core.static_world import StaticWorld, shortest_path

START, GOAL, ROBOT_RADIUS = (0.0, 0.0, 0.0), (10.0, 0.0), 0.2


def _r(x):
    return [round(float(v), 3) for v in x] if np.ndim(x) else round(float(x), 3)


def _scenario(name, description, obstacles, time_limit):
    return dict(name=name, description=description,
                robot=dict(start=list(START), radius=ROBOT_RADIUS), goal=list(GOAL),
                goal_tolerance=0.2, time_limit=time_limit, obstacles=obstacles)


def static_clutter(rng, name):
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
        if shortest_path(world, START[:2], GOAL, ROBOT_RADIUS + 0.02, resolution=0.1)[0] \
                is not None:
            break
    obstacles = [dict(id=f'rock{i}', center=_r(c), radius=_r(r))
                 for i, (c, r) in enumerate(zip(centers, radii))]
    return _scenario(name, f'{len(obstacles)} static discs between start and goal',
                     obstacles, 60.0)


def crossing_crowd(rng, name):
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


FAMILIES = {'static_clutter': static_clutter, 'crossing_crowd': crossing_crowd}


def main(argv=None):
    ap = argparse.ArgumentParser(prog='spsoipf-make-suite', description=__doc__.splitlines()[0])
    ap.add_argument('--out', required=True, help='folder to write the scenario files into')
    ap.add_argument('--count', type=int, default=10, help='scenarios per family')
    ap.add_argument('--seed', type=int, default=0)
    a = ap.parse_args(argv)
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    for k, (family, make) in enumerate(FAMILIES.items()):
        rng = np.random.default_rng([a.seed, k])
        for i in range(a.count):
            name = f'{family}_{i:02d}'
            text = yaml.safe_dump(make(rng, name), sort_keys=False, default_flow_style=None)
            (out / f'{name}.yaml').write_text(f'# generated: spsoipf-make-suite --seed '
                                              f'{a.seed}\n{text}')
            print(out / f'{name}.yaml')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
