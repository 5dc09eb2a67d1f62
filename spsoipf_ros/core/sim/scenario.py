"""Scenario files (``docs/scenario-format.md``): a strict parser and obstacle motion.

Unknown keys, missing required keys and wrong types are errors naming the key and the file.
"""
import math
import pathlib
import re
from dataclasses import dataclass

import numpy as np
import yaml

from ..base.geometry import cell_boxes


class ScenarioError(ValueError):
    """A scenario file that does not follow the format; the message names file and key."""


@dataclass(frozen=True)
class Obstacle:
    """One circular obstacle: static or constant-velocity (center, velocity) or shuttling
    between waypoints at ``speed`` (waypoints (W, 2))."""

    id: str
    radius: float
    center: np.ndarray = None
    velocity: np.ndarray = None
    waypoints: np.ndarray = None
    speed: float = 0.0

    @property
    def moving(self):
        if self.waypoints is not None:
            return self.speed > 0 and np.ptp(self.waypoints, axis=0).any()
        return bool(np.any(self.velocity != 0))


@dataclass(frozen=True)
class GridMap:
    """Optional static map: occupied (R, C) bool with row 0 at the BOTTOM (lowest y),
    resolution [m], origin (2,) world position of the lower-left corner [m]."""

    occupied: np.ndarray
    resolution: float
    origin: np.ndarray

    def cell_boxes(self):
        """(N, 4) occupied squares as x0, y0, x1, y1 [m]."""
        return cell_boxes(self.occupied, self.resolution, self.origin)


@dataclass(frozen=True)
class RobotSpec:
    """One robot of a scenario: name (its ROS namespace, '' for a file's single ``robot``),
    start (3,) x [m], y [m], yaw [rad]; goal (2,) [m]; radius and goal_tolerance [m]."""

    name: str
    start: np.ndarray
    goal: np.ndarray
    radius: float
    goal_tolerance: float


@dataclass(frozen=True)
class Scenario:
    """A parsed scenario. robots: its RobotSpecs, one for a ``robot`` + ``goal`` file;
    fleet: True for a ``robots:`` file (its trajectories are named per robot). start (3,),
    robot_radius, goal (2,) and goal_tolerance are the first robot's, for code that drives
    one robot (which refuses a fleet: :func:`require_single`)."""

    name: str
    description: str
    robots: tuple
    time_limit: float
    obstacles: tuple
    map: GridMap = None
    source: str = '<memory>'
    fleet: bool = False

    start = property(lambda self: self.robots[0].start)
    robot_radius = property(lambda self: self.robots[0].radius)
    goal = property(lambda self: self.robots[0].goal)
    goal_tolerance = property(lambda self: self.robots[0].goal_tolerance)


def require_single(scn, what):
    """Raise ScenarioError when ``what`` (a tool for one robot) is given a fleet."""
    if scn.fleet:
        raise ScenarioError(f'{scn.source}: robots: {what} drives one robot; this file has '
                            f'{len(scn.robots)} (run it with the fleet tools)')


def _check_keys(where, data, required, optional, src):
    if not isinstance(data, dict):
        raise ScenarioError(f'{src}: {where}: expected a mapping, got {type(data).__name__}')
    for key in data:
        if key not in required and key not in optional:
            raise ScenarioError(f'{src}: {where}{key}: unknown key')
    for key in required:
        if key not in data:
            raise ScenarioError(f'{src}: {where}{key}: missing required key')


def _number(src, key, value, low=-math.inf, positive=False):
    if isinstance(value, bool) or not isinstance(value, (int, float)) \
            or not math.isfinite(value):
        raise ScenarioError(f'{src}: {key}: expected a finite number, got {value!r}')
    if value < low or (positive and value <= 0):
        bound = '> 0' if positive else f'>= {low}'
        raise ScenarioError(f'{src}: {key}: must be {bound}, got {value!r}')
    return float(value)


def _vector(src, key, value, n):
    if not isinstance(value, (list, tuple)) or len(value) != n:
        raise ScenarioError(f'{src}: {key}: expected a list of {n} numbers, got {value!r}')
    return np.array([_number(src, f'{key}[{i}]', v) for i, v in enumerate(value)])


def _obstacle(src, i, data):
    where = f'obstacles[{i}].'
    _check_keys(where, data, ('id', 'radius'),
                ('center', 'velocity', 'waypoints', 'speed'), src)
    if not isinstance(data['id'], (str, int)) or isinstance(data['id'], bool):
        raise ScenarioError(f'{src}: {where}id: expected a string, got {data["id"]!r}')
    radius = _number(src, where + 'radius', data['radius'], low=0.0)
    if 'waypoints' in data:
        for bad in ('center', 'velocity'):
            if bad in data:
                raise ScenarioError(f'{src}: {where}{bad}: not allowed with waypoints')
        if 'speed' not in data:
            raise ScenarioError(f'{src}: {where}speed: missing required key (with waypoints)')
        pts = data['waypoints']
        if not isinstance(pts, list) or len(pts) < 1:
            raise ScenarioError(f'{src}: {where}waypoints: expected a list of [x, y]')
        wps = np.array([_vector(src, f'{where}waypoints[{k}]', p, 2) for k, p in enumerate(pts)])
        return Obstacle(str(data['id']), radius, waypoints=wps,
                        speed=_number(src, where + 'speed', data['speed'], low=0.0))
    if 'speed' in data:
        raise ScenarioError(f'{src}: {where}speed: only allowed with waypoints')
    if 'center' not in data:
        raise ScenarioError(f'{src}: {where}center: missing required key (or waypoints)')
    velocity = _vector(src, where + 'velocity', data['velocity'], 2) if 'velocity' in data \
        else np.zeros(2)
    return Obstacle(str(data['id']), radius, center=_vector(src, where + 'center',
                                                              data['center'], 2),
                    velocity=velocity)


def _map(src, data):
    _check_keys('map.', data, ('resolution', 'origin', 'rows'), (), src)
    res = _number(src, 'map.resolution', data['resolution'], positive=True)
    origin = _vector(src, 'map.origin', data['origin'], 2)
    rows = data['rows']
    if not isinstance(rows, list) or not rows or not all(isinstance(r, str) for r in rows):
        raise ScenarioError(f'{src}: map.rows: expected a non-empty list of strings')
    if len({len(r) for r in rows}) != 1:
        raise ScenarioError(f'{src}: map.rows: all rows must have the same length')
    bad = {ch for r in rows for ch in r} - {'#', '.'}
    if bad:
        raise ScenarioError(f'{src}: map.rows: unexpected characters {sorted(bad)}')
    grid = np.array([[ch == '#' for ch in r] for r in rows[::-1]], dtype=bool)
    return GridMap(grid, res, origin)


ROBOT_NAME = re.compile(r'[a-z][a-z0-9_]*')


def _robots(src, data, tolerance):
    """The RobotSpecs of a ``robots:`` list, names checked."""
    if not isinstance(data, list) or not data:
        raise ScenarioError(f'{src}: robots: expected a non-empty list')
    robots = []
    for i, r in enumerate(data):
        where = f'robots[{i}].'
        _check_keys(where, r, ('name', 'start', 'goal', 'radius'), ('goal_tolerance',), src)
        if not isinstance(r['name'], str) or not ROBOT_NAME.fullmatch(r['name']):
            raise ScenarioError(f'{src}: {where}name: expected a ROS name matching '
                                f'[a-z][a-z0-9_]*, got {r["name"]!r}')
        robots.append(RobotSpec(
            r['name'], _vector(src, where + 'start', r['start'], 3),
            _vector(src, where + 'goal', r['goal'], 2),
            _number(src, where + 'radius', r['radius'], low=0.0),
            _number(src, where + 'goal_tolerance', r.get('goal_tolerance', tolerance),
                    positive=True)))
    names = [r.name for r in robots]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ScenarioError(f'{src}: robots.name: duplicate names {dup}')
    for i, a in enumerate(robots):
        for b in robots[i + 1:]:
            gap = math.dist(a.start[:2], b.start[:2]) - a.radius - b.radius
            if gap < 0:
                raise ScenarioError(f'{src}: robots: {a.name} and {b.name} overlap at the '
                                    f'start (clearance {gap:.3f} m)')
    return tuple(robots)


def parse_scenario(data, source='<memory>'):
    """Validate a loaded YAML mapping and return a :class:`Scenario`."""
    src = source
    fleet = isinstance(data, dict) and 'robots' in data
    if fleet:
        for bad in ('robot', 'goal'):
            if bad in data:
                raise ScenarioError(f'{src}: {bad}: not allowed with robots')
    _check_keys('', data, ('name', 'robots') if fleet else ('name', 'robot', 'goal'),
                ('description', 'goal_tolerance', 'time_limit', 'obstacles', 'map'), src)
    if not isinstance(data['name'], str) or not data['name']:
        raise ScenarioError(f'{src}: name: expected a non-empty string')
    tolerance = _number(src, 'goal_tolerance', data.get('goal_tolerance', 0.2), positive=True)
    if fleet:
        robots = _robots(src, data['robots'], tolerance)
    else:
        _check_keys('robot.', data['robot'], ('start', 'radius'), (), src)
        robots = (RobotSpec('', _vector(src, 'robot.start', data['robot']['start'], 3),
                            _vector(src, 'goal', data['goal'], 2),
                            _number(src, 'robot.radius', data['robot']['radius'], low=0.0),
                            tolerance),)
    obstacles = data.get('obstacles') or []
    if not isinstance(obstacles, list):
        raise ScenarioError(f'{src}: obstacles: expected a list')
    obs = tuple(_obstacle(src, i, o) for i, o in enumerate(obstacles))
    ids = [o.id for o in obs]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise ScenarioError(f'{src}: obstacles.id: duplicate ids {dup}')
    desc = data.get('description', '')
    if not isinstance(desc, str):
        raise ScenarioError(f'{src}: description: expected a string')
    scn = Scenario(
        name=data['name'], description=desc, robots=robots,
        time_limit=_number(src, 'time_limit', data.get('time_limit', 120.0), positive=True),
        obstacles=obs, map=_map(src, data['map']) if data.get('map') is not None else None,
        source=src, fleet=fleet)
    for robot in robots:
        for o, clear in zip(obs, start_clearances(scn, robot)):
            if clear < 0:
                who = f'robot {robot.name}' if robot.name else 'the robot'
                raise ScenarioError(f'{src}: obstacles[{ids.index(o.id)}] ({o.id}): overlaps '
                                    f'{who} at the start (clearance {clear:.3f} m)')
    return scn


def load_scenario(path):
    """Read and validate a scenario file; errors name the file and the key."""
    path = pathlib.Path(path)
    try:
        data = yaml.safe_load(path.read_text())
    except OSError as exc:
        raise ScenarioError(f'{path}: cannot read ({exc.strerror})') from None
    except yaml.YAMLError as exc:
        raise ScenarioError(f'{path}: not valid YAML ({exc})') from None
    return parse_scenario(data, str(path))


class ObstacleMotion:
    """The obstacles' motion, laid out once for the many lookups of a run: :meth:`at`
    gives what :func:`obstacle_positions` does, without redoing each shuttle's legs."""

    def __init__(self, obstacles):
        self.center = np.zeros((len(obstacles), 2))
        self.velocity = np.zeros((len(obstacles), 2))
        self.shuttles = []              # (index, loop (L, 2), legs (L-1,), starts, total, speed)
        for i, o in enumerate(obstacles):
            if o.waypoints is None:
                self.center[i], self.velocity[i] = o.center, o.velocity
                continue
            loop = np.vstack([o.waypoints, o.waypoints[-2:0:-1], o.waypoints[:1]])
            seg = np.linalg.norm(np.diff(loop, axis=0), axis=1)
            total = seg.sum()
            if total == 0 or o.speed == 0:
                self.center[i] = loop[0]
                continue
            self.shuttles.append((i, loop, seg, np.cumsum(seg),
                                  np.array([seg[:k].sum() for k in range(len(seg))]), total,
                                  o.speed))

    def at(self, t):
        """Centres at time t [s] -> (M, 2) [m]."""
        out = self.center + t * self.velocity
        for i, loop, seg, ends, starts, total, speed in self.shuttles:
            s = (t * speed) % total
            k = min(int(np.searchsorted(ends, s, side='right')), len(seg) - 1)
            f = (s - starts[k]) / seg[k] if seg[k] > 0 else 0.0
            out[i] = loop[k] + f * (loop[k + 1] - loop[k])
        return out


def obstacle_positions(obstacles, t):
    """Centres of the obstacles at time t [s] -> (M, 2) [m] (waypoints shuttle back and
    forth, starting at the first)."""
    return ObstacleMotion(obstacles).at(t)


def obstacle_velocities(obstacles, t, dt=1e-3):
    """Velocities at time t [s] -> (M, 2) [m/s] (central difference for waypoints)."""
    return (obstacle_positions(obstacles, t + dt) - obstacle_positions(obstacles, max(t - dt, 0)))\
        / (t + dt - max(t - dt, 0))


def start_clearances(scn, robot=None):
    """(M,) clearance of a robot's disc (a RobotSpec, default the first) at the start to
    each obstacle at t = 0 [m]."""
    robot = robot or scn.robots[0]
    if not scn.obstacles:
        return np.zeros(0)
    c = obstacle_positions(scn.obstacles, 0.0)
    r = np.array([o.radius for o in scn.obstacles])
    return np.linalg.norm(c - robot.start[:2], axis=1) - r - robot.radius


def load_scenarios(paths):
    """Scenario files named or inside the folders named (``*.yaml``, sorted), parsed.
    Returns ({path: Scenario}, {path: reason it was skipped})."""
    files = []
    for p in map(pathlib.Path, paths):
        files += sorted(p.glob('*.yaml')) if p.is_dir() else [p]
    good, bad = {}, {}
    for f in files:
        try:
            good[f] = load_scenario(f)
        except (ScenarioError, OSError) as exc:
            bad[f] = str(exc)
    names = {}
    for f, scn in list(good.items()):
        if scn.name in names:
            bad[f] = f'scenario name {scn.name!r} already used by {names[scn.name]}'
            del good[f]
        names.setdefault(scn.name, f)
    return good, bad
