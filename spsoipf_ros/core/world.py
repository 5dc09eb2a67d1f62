"""The simulated world of a scenario: exact unicycle motion, obstacle motion and the
format's outcome rules (collision, success, timeout), checked every physics step."""
import math

import numpy as np

from .kinematics import arc_step, wrap_angle
from .scenario import obstacle_positions

PHYSICS_STEP = 0.02   # [s], the format's coarsest collision-check interval


def box_clearance(points, boxes):
    """Distance from points (..., 2) to axis-aligned boxes (..., 4) x0, y0, x1, y1, the two
    broadcast against each other (e.g. a point (2,) and boxes (N, 4) -> (N,)) [m]."""
    p, b = np.asarray(points, dtype=float), np.asarray(boxes, dtype=float)
    dx = np.maximum(np.maximum(b[..., 0] - p[..., 0], p[..., 0] - b[..., 2]), 0.0)
    dy = np.maximum(np.maximum(b[..., 1] - p[..., 1], p[..., 1] - b[..., 3]), 0.0)
    return np.hypot(dx, dy)


class World:
    """A scenario in motion. ``advance(v, w, duration)`` integrates in physics steps of at
    most PHYSICS_STEP and stops at the first collision, arrival or the time limit.

    status: 'running', 'success', 'collision' or 'timeout'. rows: logged (t, x, y, yaw, v, w)
    at every physics step, the trajectory layout of the format. goal (2,) [m] and started
    [s]: the run's goal (the scenario's at first) and when it started; :meth:`start_run`
    starts another from where the robot is, and with ``keep_going`` :meth:`advance` goes on
    after an outcome (walkers walking, the robot obeying commands, or standing where it
    collided) without judging it.
    """

    def __init__(self, scenario, physics_step=PHYSICS_STEP):
        if not 0 < physics_step <= PHYSICS_STEP:
            raise ValueError(f'physics_step: must be in (0, {PHYSICS_STEP}], got {physics_step}')
        self.physics_step = physics_step
        self.scenario = scenario
        self.radii = np.array([o.radius for o in scenario.obstacles])
        self.boxes = scenario.map.cell_boxes() if scenario.map is not None else np.zeros((0, 4))
        self.reset()

    def reset(self):
        s = self.scenario
        self.t = 0.0
        self.x, self.y, self.yaw = (float(a) for a in s.start)
        self.v = self.w = 0.0
        self.start_run(s.goal)

    def start_run(self, goal):
        """A new run to ``goal`` (2,) [m] from here and now: judged afresh, its time limit
        counted from now, its rows starting here."""
        self.goal, self.started = np.asarray(goal, dtype=float), self.t
        self.status = 'running'
        self.path_length = 0.0
        self.min_clearance = self.clearance()
        self.rows = [(self.t, self.x, self.y, self.yaw, self.v, self.w)]

    def obstacles_at(self, t=None):
        """(M, 2) obstacle centres at time t (default now) [m]."""
        return obstacle_positions(self.scenario.obstacles, self.t if t is None else t)

    def clearance(self):
        """Smallest clearance of the robot disc to any obstacle or map cell now [m]."""
        s = self.scenario
        p = np.array([self.x, self.y])
        c = [np.inf]
        if s.obstacles:
            c.append(np.min(np.linalg.norm(self.obstacles_at() - p, axis=1) - self.radii)
                     - s.robot_radius)
        if len(self.boxes):
            c.append(np.min(box_clearance(p, self.boxes)) - s.robot_radius)
        return float(min(c))

    def advance(self, v, w, duration, keep_going=False):
        """Apply (v, w) [m/s, rad/s] for ``duration`` [s]; returns the status. The run
        stops at its outcome, or, with ``keep_going``, time goes on (the robot standing
        where it collided)."""
        n = max(1, int(math.ceil(duration / self.physics_step - 1e-9)))
        dt = duration / n
        s = self.scenario
        for _ in range(n):
            if self.status != 'running':
                if not keep_going:
                    break
                if self.status == 'collision':
                    v = w = 0.0
            x, y, yaw = arc_step(self.x, self.y, self.yaw, v, w, dt)
            step = math.hypot(float(x) - self.x, float(y) - self.y)
            self.x, self.y, self.yaw = float(x), float(y), float(wrap_angle(yaw))
            self.t = round(self.t + dt, 9)
            self.v, self.w = float(v), float(w)
            if self.status != 'running':
                continue
            self.path_length += step
            self.rows.append((self.t, self.x, self.y, self.yaw, self.v, self.w))
            clear = self.clearance()
            self.min_clearance = min(self.min_clearance, clear)
            if clear < 0:
                self.status = 'collision'
            elif math.hypot(self.x - self.goal[0], self.y - self.goal[1]) \
                    <= s.goal_tolerance + 1e-9:                 # the boundary counts
                self.status = 'success'
            elif self.t - self.started >= s.time_limit - 1e-9:
                self.status = 'timeout'
        return self.status

    def scan(self, spec, laser, rng):
        """The laser ``spec`` (core.laser.LaserSpec) mounted at ``laser``
        (core.laser.LaserPose) reads the world now: (core.laser.Scan stamped now, (N,) the
        obstacle index each beam hit, -1 for a map cell or nothing)."""
        pose = laser.in_world(self.x, self.y, self.yaw)
        return spec.read(pose, self.obstacles_at(), self.radii, self.boxes, rng, self.t)

    def write_trajectory(self, path):
        """Write the rows as CSV t,x,y,yaw,v,w."""
        with open(path, 'w') as f:
            f.write('t,x,y,yaw,v,w\n')
            for r in self.rows:
                f.write('%.4f,%.6f,%.6f,%.6f,%.6f,%.6f\n' % r)
