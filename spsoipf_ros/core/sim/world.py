"""The simulated world of a scenario: exact unicycle motion, obstacle motion and the
format's outcome rules (collision, success, timeout), checked every physics step."""
import math

import numpy as np

from ..base.geometry import box_clearance
from ..base.kinematics import arc_step, wrap_angle
from .scenario import ObstacleMotion

PHYSICS_STEP = 0.02   # [s], the format's coarsest collision-check interval


class Body:
    """One robot of the world: its spec (core.sim.scenario.RobotSpec), pose x, y [m], yaw
    [rad], the command in force v [m/s], w [rad/s], and its run: goal (2,) [m], started
    [s], status ('idle', 'running', 'success', 'collision' or 'timeout'), rows (t, x, y,
    yaw, v, w) logged every physics step while it runs, path_length and min_clearance [m]."""

    def __init__(self, spec):
        self.spec, self.radius = spec, spec.radius
        self.x, self.y, self.yaw = (float(a) for a in spec.start)
        self.v = self.w = 0.0

    def start_run(self, goal, t):
        self.goal, self.started = np.asarray(goal, dtype=float), t
        self.status = 'running'
        self.path_length = 0.0
        self.min_clearance = math.inf
        self.rows = [(t, self.x, self.y, self.yaw, self.v, self.w)]

    def move(self, v, w, dt):
        """Drive (v, w) for dt [s]; returns the distance covered [m]."""
        x, y, yaw = arc_step(self.x, self.y, self.yaw, v, w, dt)
        step = math.hypot(float(x) - self.x, float(y) - self.y)
        self.x, self.y, self.yaw = float(x), float(y), float(wrap_angle(yaw))
        self.v, self.w = float(v), float(w)
        return step


def _solo(name):
    """A World attribute that is its first robot's (the single robot of most scenarios)."""
    return property(lambda self: getattr(self.bodies[0], name),
                    lambda self, value: setattr(self.bodies[0], name, value))


STATUS_ORDER = ('running', 'collision', 'timeout', 'success', 'idle')
"""A fleet's status is the first of these any robot has but 'success' only when all have,
so a run of one robot has that robot's."""


class World:
    """A scenario in motion: its robots (bodies, one :class:`Body` each) among its obstacles
    and map. ``advance(v, w, duration)`` (one robot) or ``advance_all(commands, duration)``
    integrates in physics steps of at most PHYSICS_STEP, each robot's run stopping at its
    first collision, arrival or its time limit; robots are discs to each other (a robot
    touching another that runs is a collision of both) and one that arrived is parked at
    its goal till the end.

    status: the fleet's (STATUS_ORDER; setting it sets every robot's). x, y, yaw, v, w,
    rows, goal, started, path_length, min_clearance: the first robot's. :meth:`start_run`
    starts another run of a robot from where it is, and with ``keep_going`` time goes on
    after its outcome (walkers walking, the robot obeying commands, or standing where it
    collided) without judging it.
    """

    x, y, yaw, v, w = (_solo(n) for n in ('x', 'y', 'yaw', 'v', 'w'))
    rows, goal, started = _solo('rows'), _solo('goal'), _solo('started')
    path_length, min_clearance = _solo('path_length'), _solo('min_clearance')

    def __init__(self, scenario, physics_step=PHYSICS_STEP):
        if not 0 < physics_step <= PHYSICS_STEP:
            raise ValueError(f'physics_step: must be in (0, {PHYSICS_STEP}], got {physics_step}')
        self.physics_step = physics_step
        self.scenario = scenario
        self.radii = np.array([o.radius for o in scenario.obstacles])
        self.motion = ObstacleMotion(scenario.obstacles)
        self.boxes = scenario.map.cell_boxes() if scenario.map is not None else np.zeros((0, 4))
        self.reset()

    def reset(self):
        self.t = 0.0
        self.bodies = [Body(r) for r in self.scenario.robots]
        for i, r in enumerate(self.scenario.robots):
            self.start_run(r.goal, i)

    @property
    def status(self):
        have = {b.status for b in self.bodies}
        if have == {'success'}:
            return 'success'
        return next(s for s in STATUS_ORDER if s in have and s != 'success')

    @status.setter
    def status(self, value):
        for b in self.bodies:
            b.status = value

    def start_run(self, goal, robot=0):
        """A new run of robot ``robot`` (index) to ``goal`` (2,) [m] from here and now:
        judged afresh, its time limit counted from now, its rows starting here."""
        body = self.bodies[robot]
        body.start_run(goal, self.t)
        body.min_clearance = self.clearance(robot)

    def obstacles_at(self, t=None):
        """(M, 2) obstacle centres at time t (default now) [m]."""
        return self.motion.at(self.t if t is None else t)

    def discs(self, robot=0):
        """What robot ``robot`` (index) can touch now, as discs: ((M + B - 1, 2) centres [m],
        (M + B - 1,) radii [m]), the obstacles then the other robots in order."""
        others = [b for i, b in enumerate(self.bodies) if i != robot]
        if not others:
            return self.obstacles_at(), self.radii
        centers = np.vstack([self.obstacles_at().reshape(-1, 2)]
                            + [[[b.x, b.y]] for b in others])
        return centers, np.concatenate([self.radii, [b.radius for b in others]])

    def clearance(self, robot=0):
        """Smallest clearance of a robot's disc to any obstacle, other robot or map cell
        now [m]."""
        body = self.bodies[robot]
        p = np.array([body.x, body.y])
        centers, radii = self.discs(robot)
        c = [np.inf]
        if len(radii):
            c.append(np.min(np.linalg.norm(centers - p, axis=1) - radii) - body.radius)
        if len(self.boxes):
            c.append(np.min(box_clearance(p, self.boxes)) - body.radius)
        return float(min(c))

    def advance(self, v, w, duration, keep_going=False):
        """Apply (v, w) [m/s, rad/s] to the first robot for ``duration`` [s]; returns the
        status (see :meth:`advance_all`)."""
        return self.advance_all([(v, w)], duration, keep_going)

    def advance_all(self, commands, duration, keep_going=False):
        """Apply commands (B, 2) (v, w) [m/s, rad/s], one per robot, for ``duration`` [s];
        returns the status. The world stops when no robot runs; with ``keep_going`` time
        goes on, robots obeying their commands after their outcome (but for standing where
        they collided) without being judged. Without it an arrived robot is parked."""
        n = max(1, int(math.ceil(duration / self.physics_step - 1e-9)))
        dt = duration / n
        limit = self.scenario.time_limit
        for _ in range(n):
            if self.status != 'running' and not keep_going:
                break
            for body, (v, w) in zip(self.bodies, commands):
                stopped = body.status == 'collision' or (
                    body.status not in ('running', 'idle') and not keep_going)
                step = body.move(0.0, 0.0, dt) if stopped else body.move(v, w, dt)
                if body.status == 'running':
                    body.path_length += step
            self.t = round(self.t + dt, 9)
            clear = [self.clearance(i) if b.status == 'running' else math.inf
                     for i, b in enumerate(self.bodies)]
            for body, c in zip(self.bodies, clear):
                if body.status != 'running':
                    continue
                body.rows.append((self.t, body.x, body.y, body.yaw, body.v, body.w))
                body.min_clearance = min(body.min_clearance, c)
                if c < 0:
                    body.status = 'collision'
                elif math.hypot(body.x - body.goal[0], body.y - body.goal[1]) \
                        <= body.spec.goal_tolerance + 1e-6:     # the referee's allowance
                    body.status = 'success'
                elif self.t - body.started >= limit - 1e-9:
                    body.status = 'timeout'
        return self.status

    def scan(self, spec, laser, rng, robot=0):
        """The laser ``spec`` (core.perception.laser.LaserSpec) mounted at ``laser``
        (core.perception.laser.LaserPose) on robot ``robot`` (index) reads the world now:
        (core.perception.laser.Scan stamped now, (N,) the disc index (:meth:`discs`) each beam hit,
        -1 for a map cell or nothing)."""
        body = self.bodies[robot]
        pose = laser.in_world(body.x, body.y, body.yaw)
        centers, radii = self.discs(robot)
        return spec.read(pose, centers, radii, self.boxes, rng, self.t)

    def write_trajectory(self, path, robot=0):
        """Write a robot's rows as CSV t,x,y,yaw,v,w."""
        with open(path, 'w') as f:
            f.write('t,x,y,yaw,v,w\n')
            for r in self.bodies[robot].rows:
                f.write('%.4f,%.6f,%.6f,%.6f,%.6f,%.6f\n' % r)
