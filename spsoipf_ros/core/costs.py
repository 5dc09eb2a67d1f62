"""The objective (method.md section 4): named cost terms over a batch of candidate commands.

Each term maps (Problem, Batch) to an (N,) cost; the objective is the weighted sum of the
terms listed in ``PlannerConfig.cost_terms``, as Nav2 MPPI's critics. A term that is not
listed is not computed at all.
"""
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from .influence import influence_affine
from .kinematics import ramp, rollout, wrap_angle
from .potentials import attractive_potential, repulsive_from_clearance


@dataclass(frozen=True)
class Problem:
    """Everything fixed within one control tick.

    pose: (3,) [m, m, rad]; command: (2,) (v, w) in force (the previous tick's output);
    goal: (2,) [m]; target: (2,) the point the attraction pulls to (the goal, or a
    guidance point) [m]; tracks: the obstacles considered (core.types.Tracks);
    times: (K,) end time of each rollout step [s]; preferred_speed: v_des [m/s].
    """

    cfg: object
    pose: np.ndarray
    command: np.ndarray
    goal: np.ndarray
    target: np.ndarray
    tracks: object
    times: np.ndarray
    preferred_speed: float

    @cached_property
    def influence(self):
        """Eq. 8 per obstacle as (base (M,), slope (M,)): d0 = base + slope * |v|."""
        cfg = self.cfg
        if cfg.fixed_influence_distance > 0:
            m = len(self.tracks)
            return np.full(m, cfg.fixed_influence_distance), np.zeros(m)
        return influence_affine(self.tracks.velocities, self.tracks.observed,
                                cfg.influence_lookahead, cfg.influence_margin,
                                cfg.max_linear_velocity, cfg.max_obstacle_speed or None)

    @cached_property
    def obstacle_positions(self):
        """(K, M, 2) constant-velocity predicted centres at the rollout times [m]."""
        return self.tracks.predicted(self.times)


class Batch:
    """N candidate target commands, their rollouts and the derived quantities, lazily.

    targets: (N, 2) (v, w). commands: (N, K, 2) the ramped command in each rollout step.
    poses: (N, K, 3) the pose at the end of each step.
    """

    def __init__(self, problem, targets):
        self.problem = problem
        self.targets = targets
        dt = problem.cfg.rollout_dt
        self.commands = ramp(problem.command, targets, problem.cfg.limits, problem.times)
        self.poses = rollout(problem.pose, self.commands, dt)

    @cached_property
    def end_index(self):
        """(N,) the step at which the rollout ends: the first within the goal tolerance
        (the run is over there), else the last."""
        p = self.problem
        near = np.linalg.norm(self.poses[..., :2] - p.goal, axis=-1) <= p.cfg.goal_tolerance
        return np.where(near.any(axis=1), near.argmax(axis=1), near.shape[1] - 1)

    @cached_property
    def active(self):
        """(N, K) True for the steps up to and including the end step."""
        return np.arange(self.poses.shape[1]) <= self.end_index[:, None]

    @cached_property
    def end(self):
        """(N, 3) pose at the end step."""
        return self.poses[np.arange(len(self.poses)), self.end_index]

    @cached_property
    def end_speed(self):
        """(N,) linear command at the end step [m/s]."""
        return self.commands[np.arange(len(self.poses)), self.end_index, 0]

    @cached_property
    def clearances(self):
        """(N, K, M) signed clearance to each predicted obstacle [m]."""
        p = self.problem
        obs = p.obstacle_positions                                        # (K, M, 2)
        dx = self.poses[:, :, 0, None] - obs[None, :, :, 0]
        dy = self.poses[:, :, 1, None] - obs[None, :, :, 1]
        return np.sqrt(dx * dx + dy * dy) - (p.tracks.radii + p.cfg.robot_radius)

    @cached_property
    def min_clearance(self):
        """(N, K) clearance to the nearest obstacle, inf without obstacles or after the end
        step [m]."""
        c = self.clearances
        c = c.min(axis=-1) if c.shape[-1] else np.full(c.shape[:2], np.inf)
        return np.where(self.active, c, np.inf)


def attraction(p, b):
    """Attractive potential (eq. 2) at the rollout's end step, towards the target."""
    return attractive_potential(b.end[:, :2], p.target, p.cfg.attraction_gain,
                                p.cfg.attraction_switch_distance)


def goal_distance(p, b):
    """Plain Euclidean distance from the rollout end to the target [m] (mere PSO)."""
    return np.linalg.norm(b.end[:, :2] - p.target, axis=-1)


def repulsion(p, b):
    """Repulsive potential (eq. 4) summed over obstacles, averaged over the rollout's steps.

    d0 (eq. 8) per obstacle uses the rollout's own speed at each step, so a faster
    candidate feels obstacles from farther away.
    """
    cfg = p.cfg
    if len(p.tracks) == 0:
        return np.zeros(len(b.targets))
    base, slope = p.influence
    d0 = base + slope * np.abs(b.commands[..., :1])                      # (N, K, M)
    rho = np.maximum(b.clearances, cfg.min_clearance)
    rho_g = np.linalg.norm(b.poses[..., :2] - p.goal, axis=-1)[..., None]
    u = repulsive_from_clearance(rho, rho_g, cfg.repulsion_gain, d0,
                                 cfg.repulsion_goal_power, cfg.repulsion_goal_cap)
    return np.where(b.active, u.sum(axis=-1), 0.0).sum(axis=-1) / b.active.sum(axis=-1)


def kinematic(p, b):
    """Penalty on the goal's line-of-sight rate above w_max (eq. 9-10), at the rollout end.

    thetadot = ((qdot_g - qdot) . J (q_g - q)) / (rho_g^2 + eps0), qdot_g = 0;
    cost = (max(0, |thetadot| - w_max) / w_max)^2.
    """
    q, yaw = b.end[:, :2], b.end[:, 2]
    qdot = b.end_speed[:, None] * np.stack([np.cos(yaw), np.sin(yaw)], axis=-1)
    d = p.goal - q
    j_d = np.stack([-d[:, 1], d[:, 0]], axis=-1)
    rate = np.sum(-qdot * j_d, axis=-1) / (np.sum(d * d, axis=-1) + p.cfg.line_of_sight_epsilon)
    w_max = p.cfg.max_angular_velocity
    return (np.maximum(0.0, np.abs(rate) - w_max) / w_max) ** 2


def speed(p, b):
    """Preference for the speed v_des that still lets the robot brake and turn into the goal:
    ((v - v_des) / v_max)^2."""
    return ((b.targets[:, 0] - p.preferred_speed) / p.cfg.max_linear_velocity) ** 2


def smoothness(p, b):
    """Change of the command from the previous tick, normalised by the bounds."""
    cfg = p.cfg
    dv = (b.targets[:, 0] - p.command[0]) / cfg.max_linear_velocity
    dw = (b.targets[:, 1] - p.command[1]) / cfg.max_angular_velocity
    return dv ** 2 + dw ** 2


def heading(p, b):
    """(1 - cos e) / 2 of the heading error e at the rollout end, towards the target; fades
    out within the goal tolerance, where facing no longer matters."""
    d = p.target - b.end[:, :2]
    dist = np.linalg.norm(d, axis=-1)
    err = wrap_angle(np.arctan2(d[:, 1], d[:, 0]) - b.end[:, 2])
    return 0.5 * (1.0 - np.cos(err)) * dist / (dist + p.cfg.goal_tolerance)


def barrier(p, b):
    """Collision barrier over the rollout against the obstacles' predicted positions.

    Zero when every step keeps ``safety_margin``; else 1 + the fraction of the horizon left
    after the first violating step (earlier contact costs more) + the mean violation
    relative to the margin (so, when every command collides, e.g. when the robot already
    overlaps an obstacle, the one escaping fastest wins).
    """
    margin = p.cfg.safety_margin
    viol = np.maximum(0.0, margin - b.min_clearance)                     # (N, K)
    hit = viol > 0
    k = hit.shape[1]
    first = np.where(hit.any(axis=1), hit.argmax(axis=1), k)
    return np.where(first < k, 1.0 + (k - first) / k, 0.0) + viol.mean(axis=1) / max(margin, 0.01)


TERMS = {f.__name__: f for f in (attraction, goal_distance, repulsion, kinematic, speed,
                                 smoothness, heading, barrier)}


def evaluate(problem, targets):
    """Objective of (N, 2) target commands -> (total (N,), {term: weighted (N,)}, Batch)."""
    batch = Batch(problem, np.asarray(targets, dtype=float))
    parts = {name: problem.cfg.weight(name) * TERMS[name](problem, batch)
             for name in problem.cfg.cost_terms}
    total = np.sum(list(parts.values()), axis=0) if parts else np.zeros(len(targets))
    return total, parts, batch
