"""Seeded families of scenarios with several robots (the format's ``robots:``), written by
``spsoipf-make-suite --family NAME``: every robot radius 0.2 m, named r0, r1, ...

- ``circle_swap``: 4, 8, 12 and 16 robots (by index, cycling) on a circle of radius 4 m,
  each to the antipodal point (the RVO2 benchmark's antipodal circle), the circle turned
  by a random angle.
- ``crossing_four``: four robots from the four sides of a square through its centre,
  each 4-5 m out.
- ``swap_walkers``: two robots swapping head-on 8 m apart while 3-5 walkers cross.
- ``door``: a wall with a 0.8 m door (one robot at a time with margins) between two
  robots going opposite ways; ``door_alone``: the same with only r0, the yardstick.
- ``convoy``: three robots in a line overtaking a walker ahead going their way at
  0.3 m/s.
- ``parked_goal``: three robots in a 2 m lane, each one's goal the start of another,
  so every goal is occupied until its robot has left: r0 and r1 move up one place, r2
  goes back past them both to r0's start.
"""
import numpy as np

RADIUS = 0.2
SIZES = (4, 8, 12, 16)


def _r(x):
    return [_r(v) for v in x] if np.ndim(x) else round(float(x), 3)


def _robot(i, start, goal):
    yaw = np.arctan2(goal[1] - start[1], goal[0] - start[0])
    return dict(name=f'r{i}', start=_r([start[0], start[1], yaw]), goal=_r(goal),
                radius=RADIUS)


def _fleet(name, description, robots, obstacles=(), time_limit=60.0, **extra):
    return dict(name=name, description=description, robots=robots, goal_tolerance=0.2,
                time_limit=time_limit, obstacles=list(obstacles), **extra)


def circle_swap(rng, name, index=0, count=1):
    n, turn = SIZES[index % len(SIZES)], rng.uniform(0, 2 * np.pi)
    a = turn + 2 * np.pi * np.arange(n) / n
    p = 4.0 * np.column_stack([np.cos(a), np.sin(a)])
    return _fleet(name, f'{n} robots on a 4 m circle swapping to the antipodes',
                  [_robot(i, p[i], -p[i]) for i in range(n)])


def crossing_four(rng, name, index=0, count=1):
    d = rng.uniform(4.0, 5.0, 4)
    starts = [(-d[0], 0), (d[1], 0), (0, -d[2]), (0, d[3])]
    return _fleet(name, 'four robots crossing through the centre from four sides',
                  [_robot(i, s, (-s[0], -s[1])) for i, s in enumerate(starts)])


def swap_walkers(rng, name, index=0, count=1):
    n = int(rng.integers(3, 6))
    walkers = []
    for i in range(n):
        x, t, speed = rng.uniform(-3.0, 3.0), rng.uniform(1.0, 9.0), rng.uniform(0.3, 0.7)
        side = rng.choice([-1.0, 1.0])
        walkers.append(dict(id=f'walker{i}', center=_r([x, side * speed * t]), radius=0.25,
                            velocity=_r([0.0, -side * speed])))
    return _fleet(name, f'two robots swapping head-on among {n} crossing walkers',
                  [_robot(0, (-4, 0), (4, 0)), _robot(1, (4, 0), (-4, 0))], walkers)


def _door_map(offset):
    """A wall across x in [-0.15, 0.15] m, |y| <= 3 m, with a 0.8 m door centred at y =
    offset (0.1 m cells)."""
    rows = []
    for k in range(60):                          # top row first: y from 3 down to -3
        y = 3.0 - (k + 0.5) * 0.1
        rows.append('...' if abs(y - offset) < 0.4 else '###')
    return dict(resolution=0.1, origin=[-0.15, -3.0], rows=rows)


def door(rng, name, index=0, count=1, alone=False):
    offset, y = rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0, 2)
    robots = [_robot(0, (-3.0, y[0]), (3.0, y[1])), _robot(1, (3.0, y[1]), (-3.0, y[0]))]
    return _fleet(name, 'a 0.8 m door two robots going opposite ways must take in turns'
                  + (' (r0 alone)' if alone else ''), robots[:1] if alone else robots,
                  map=_door_map(round(offset, 1)))


def door_alone(rng, name, index=0, count=1):
    return door(rng, name, index, count, alone=True)


def convoy(rng, name, index=0, count=1):
    gap = rng.uniform(0.8, 1.2)
    robots = [_robot(i, (-i * gap, 0.0), (10.0 - i * gap, 0.0)) for i in range(3)]
    walker = dict(id='walker', center=_r([rng.uniform(1.5, 2.5), 0.0]), radius=0.25,
                  velocity=[0.3, 0.0])
    return _fleet(name, 'a convoy of three overtaking a walker going its way at 0.3 m/s',
                  robots, [walker])


def parked_goal(rng, name, index=0, count=1):
    gap = rng.uniform(1.5, 2.5)
    robots = [_robot(i, (i * gap, 0.0), ((i + 1) % 3 * gap, 0.0)) for i in range(3)]
    cols = int(10 * (3 * gap + 2))
    lane = dict(resolution=0.1, origin=[-1.0, -1.1],
                rows=['#' * cols] + ['.' * cols] * 20 + ['#' * cols])
    return _fleet(name, 'three robots in a 2 m lane, each going to where another starts',
                  robots, map=lane)


FAMILIES = {f.__name__: f for f in (circle_swap, crossing_four, swap_walkers, door,
                                    door_alone, convoy, parked_goal)}
