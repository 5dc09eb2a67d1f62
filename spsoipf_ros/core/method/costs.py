"""The objective (docs/method.md, paper eqs. 9-10): named cost terms over a batch of
candidate commands.

Each term maps (Problem, Batch) to an (N,) cost; the objective is the weighted sum of the
terms listed in ``PlannerConfig.cost_terms``, as Nav2 MPPI's critics. A term that is not
listed is not computed at all.
"""
from dataclasses import dataclass

import numpy as np

from ..base.kernels import (
    barrier_cost,
    disc_clearances,
    distances_to,
    first_within,
    heading_error_cost,
    least_clearances,
    mean_to_end,
    near_obstacles,
    repulsion_squares,
    sight_rate_excess,
    soonest_contact,
)
from ..base.kinematics import ramp, rollout
from ..base.lazy import lazy
from .influence import influence_affine
from .potentials import attractive_from_distance, goal_power, influence_gap


@dataclass(frozen=True)
class Problem:
    """Everything fixed within one control tick.

    pose: (3,) [m, m, rad]; command: (2,) (v, w) in force (the previous tick's output);
    goal: (2,) [m]; target: (2,) the point the attraction pulls to (the goal, or a
    guidance point) [m]; target_offset: path length from the target on to the goal (0 for
    the goal itself) [m]; tracks: the obstacles considered (core.base.types.Tracks);
    times: (K,) end time of each rollout step [s] from now: the first step is the command
    to publish, in force until the next tick, the others last ``rollout_dt`` each;
    preferred_speed: v_des [m/s];
    map_field: static map walls (core.guidance.map_field.MapField) or None; cost_to_go: the
    guidance's distance to the goal through the static world
    (core.guidance.static_world.CostToGo) or None; static_reach: the largest d0 [m] of the map's
    walls and of the tracks standing still (for ``static_time`` or more); safety: the
    obstacles are where they are best guessed to go (the braking check), not where a
    fleet's rule has the objective assume them (Tracks.assumed); elapsed: the time [s]
    since the command in force was sent, over which the first step's command may change
    from it at the acceleration limits (None: the first step's duration); facing: (2,) the
    point the heading term faces [m] (None: the target): the farthest point of the
    guidance path in sight, which the robot can drive to, where the target lies out of
    sight round a bend.
    """

    cfg: object
    pose: np.ndarray
    command: np.ndarray
    goal: np.ndarray
    target: np.ndarray
    tracks: object
    times: np.ndarray
    preferred_speed: float
    target_offset: float = 0.0
    map_field: object = None
    cost_to_go: object = None
    static_reach: float = np.inf
    safety: bool = False
    elapsed: float = None
    facing: np.ndarray = None

    @lazy
    def durations(self):
        """(K,) how long each rollout step's command is in force [s]."""
        out = self.times.copy()
        out[1:] -= self.times[:-1]
        return out

    @lazy
    def ramp_times(self):
        """(K,) how long [s] each step's command has had to change from the command in
        force: the time since it was sent, then ``rollout_dt`` more each step."""
        first = self.times[0] if self.elapsed is None else self.elapsed
        return self.times - self.times[0] + first

    def _influence(self, velocities, observed):
        cfg = self.cfg
        if cfg.fixed_influence_distance > 0:
            m = len(velocities)
            return np.full(m, cfg.fixed_influence_distance), np.zeros(m)
        return influence_affine(velocities, observed, cfg.influence_lookahead,
                                cfg.influence_margin, cfg.max_linear_velocity,
                                cfg.max_obstacle_speed or None)

    @lazy
    def influence(self):
        """Eq. 8 per obstacle as (base (M,), slope (M,)): d0 = base + slope * |v|."""
        return self._influence(self.tracks.velocities, self.tracks.observed)

    @lazy
    def wall_influence(self):
        """Eq. 8 for a map wall, an obstacle observed standing still: (base, slope) =
        (d01, T), or (the fixed distance, 0)."""
        cfg = self.cfg
        if cfg.fixed_influence_distance > 0:
            return float(cfg.fixed_influence_distance), 0.0
        return float(cfg.influence_margin), float(cfg.influence_lookahead)

    @lazy
    def influence_cap(self):
        """(M,) the largest d0 per obstacle [m]: ``static_reach`` for those that have stood
        still for ``static_time`` (the static world's own rule), else inf: a walker
        pausing for a tick keeps its predictive d0."""
        return np.where(self.tracks.still_for >= self.cfg.static_time, self.static_reach,
                        np.inf)

    @lazy
    def start_clearance(self):
        """Clearance of the robot where it stands now to the nearest obstacle (grown by its
        uncertainty now) or wall [m]; inf with none."""
        cfg, tracks, q = self.cfg, self.tracks, self.pose[:2]
        c = np.hypot(*(tracks.centers - q).T) - tracks.inflated_radii(
            0.0, cfg.track_uncertainty_gain) - cfg.robot_radius
        walls = self.map_field.clearance(q[None])[0] - cfg.robot_radius \
            if self.map_field is not None else np.inf
        return float(min(c.min(initial=np.inf), walls))

    @lazy
    def moving(self):
        """(M,) True for the obstacles that have not stood still for ``static_time``."""
        return self.tracks.still_for < self.cfg.static_time

    @lazy
    def lively(self):
        """(M,) True for the obstacles that move (:attr:`moving`) and for the robots of a
        fleet (Tracks.peer), which may set off at any time, standing or not."""
        peer = self.tracks.peer
        return self.moving if peer is None else self.moving | peer

    @lazy
    def radii(self):
        """(K, M) the obstacles' radii at the rollout times, grown by
        ``track_uncertainty_gain`` standard deviations of their predicted centres [m]."""
        return self.tracks.inflated_radii(self.times, self.cfg.track_uncertainty_gain)

    @lazy
    def obstacle_positions(self):
        """(K, M, 2) predicted centres at the rollout times [m] (Tracks.predicted: what
        the objective assumes, unless ``safety``)."""
        return self.tracks.predicted(self.times, assumed=not self.safety)

    @lazy
    def top_speed(self):
        """The largest linear speed either way, max(|v_min|, v_max) [m/s]."""
        return max(abs(self.cfg.min_linear_velocity), self.cfg.max_linear_velocity)

    @lazy
    def reach(self):
        """(M,) the clearance [m] beyond which an obstacle costs nothing: the barrier's
        margin, the proximity distance, its largest d0 (eq. 8 at the top speed), for the
        terms that are on."""
        cfg = self.cfg
        reach = np.full(len(self.tracks), max(cfg.safety_margin, cfg.braking_margin))
        if 'proximity' in cfg.cost_terms:
            reach = np.maximum(reach, cfg.proximity_distance)
        if 'people' in cfg.cost_terms:
            reach = np.maximum(reach, np.where(self.lively, cfg.people_distance, 0.0))
        if 'keep_right' in cfg.cost_terms:
            reach = np.maximum(reach, np.where(self.moving, cfg.keep_right_distance, 0.0))
        if 'repulsion' in cfg.cost_terms:
            base, slope = self.influence
            reach = np.maximum(reach, base + slope * self.top_speed)
        return reach


class Batch:
    """N candidate target commands, their rollouts and the derived quantities, lazily.

    targets: (N, 2) (v, w), then for each of E ``sequences`` (E, K, 2) (manoeuvres given
    step by step) its first command. commands: (N + E, K, 2) the ramped command in each
    rollout step, then the sequences.
    poses: (N, K, 3) the pose at the end of each step; x, y: (N, K) contiguous copies of
    its position [m]. Per-obstacle arrays put the obstacle axis first, (M', N, K), so the
    sums over obstacles add whole blocks instead of reducing a short trailing axis.
    """

    def __init__(self, problem, targets, sequences=None):
        self.problem = problem
        self.commands = ramp(problem.command, targets, problem.cfg.limits,
                             problem.ramp_times)
        if sequences is not None and len(sequences):           # manoeuvres, step by step
            self.commands = np.concatenate([self.commands, sequences])
            targets = np.concatenate([targets, sequences[:, 0]])
        self.targets = targets
        self.poses = rollout(problem.pose, self.commands, problem.durations)
        self.x = np.ascontiguousarray(self.poses[..., 0])
        self.y = np.ascontiguousarray(self.poses[..., 1])

    @lazy
    def goal_distance(self):
        """(N, K) distance from each rollout pose to the goal [m]."""
        goal = self.problem.goal
        return distances_to(self.x, self.y, goal[0], goal[1])

    @lazy
    def end_index(self):
        """(N,) the step at which the rollout ends: the first within the goal tolerance
        (the run is over there), else the last."""
        return first_within(self.goal_distance, self.problem.cfg.goal_tolerance)

    def mean_to_end(self, values):
        """(N,) the mean of (N, K) per-step values over each rollout's steps up to its end."""
        return mean_to_end(values, self.end_index)

    @lazy
    def end(self):
        """(N, 3) pose at the end step."""
        return self.poses[np.arange(len(self.poses)), self.end_index]

    @lazy
    def end_speed(self):
        """(N,) linear command at the end step [m/s]."""
        return self.commands[np.arange(len(self.poses)), self.end_index, 0]

    @lazy
    def near(self):
        """Indices of the obstacles within :attr:`reach` of some rollout pose (narrow phase).

        Per step, the distance from an obstacle's predicted centre to the box around all N
        poses bounds its clearance from below, so the obstacles left out cost exactly 0.
        """
        p = self.problem
        if not len(p.tracks):
            return np.zeros(0, dtype=np.intp)
        obs = p.obstacle_positions                                        # (K, M, 2)
        ox, oy = np.ascontiguousarray(obs[..., 0]), np.ascontiguousarray(obs[..., 1])
        return np.flatnonzero(near_obstacles(self.x, self.y, ox, oy, p.radii,
                                             p.reach + p.cfg.robot_radius))

    @lazy
    def clearances(self):
        """(M', N, K) signed clearance to each near predicted obstacle [m]
        (the obstacles :attr:`near` lists, in that order)."""
        p = self.problem
        obs = p.obstacle_positions[:, self.near]                          # (K, M', 2)
        ox, oy, radii = (np.ascontiguousarray(a) for a in (   # one layout: one compile
            obs[..., 0], obs[..., 1], p.radii[:, self.near] + p.cfg.robot_radius))
        return disc_clearances(self.x, self.y, ox, oy, radii)

    @lazy
    def wall_clearance(self):
        """(N, K) clearance to the map's occupied cells [m]; None without a map."""
        field = self.problem.map_field
        if field is None:
            return None
        return field.clearance(self.poses[..., :2]) - self.problem.cfg.robot_radius

    @lazy
    def min_clearance(self):
        """(N, K) clearance to the nearest near obstacle or map wall; inf with none within
        reach or after the end step [m]."""
        walls = self.wall_clearance
        return least_clearances(self.clearances, np.arange(len(self.near)),
                                np.zeros((0, 0)) if walls is None else walls, self.end_index)


def to_goal(p, b):
    """(N,) distance from each rollout end to the goal [m]: the guidance's cost-to-go
    through the static world if there is one, else straight to the target and from there
    along the guidance path."""
    if p.cost_to_go is not None:
        return p.cost_to_go(b.end[:, :2])
    return np.hypot(*(b.end[:, :2] - p.target).T) + p.target_offset


def attraction(p, b):
    """Attractive potential (eq. 2) at the rollout's end step, of the distance to the goal
    through the target (:func:`to_goal`)."""
    return attractive_from_distance(to_goal(p, b), p.cfg.attraction_gain,
                                    p.cfg.attraction_switch_distance)


def goal_distance(p, b):
    """Plain distance from the rollout end to the goal through the target [m] (mere PSO)."""
    return to_goal(p, b)


def repulsion(p, b):
    """Repulsive potential (eq. 4) summed over obstacles and the map's walls (the nearest
    occupied cell, as an obstacle standing still), averaged over the rollout's steps.

    d0 (eq. 8) per obstacle uses the rollout's own speed at each step, so a faster
    candidate feels obstacles from farther away; for the walls and the obstacles standing
    still it is at most ``static_reach``.
    """
    cfg = p.cfg
    speed = np.abs(b.commands[..., 0])                                    # (N, K)
    squares = np.zeros(speed.shape)
    if len(b.near):
        base, slope = (a[b.near] for a in p.influence)
        squares += repulsion_squares(b.clearances, speed, base, slope,
                                     p.influence_cap[b.near], cfg.min_clearance)
    if b.wall_clearance is not None:
        base, slope = p.wall_influence
        gap = influence_gap(np.maximum(b.wall_clearance, cfg.min_clearance),
                            np.minimum(base + slope * speed, p.static_reach))
        squares += gap * gap
    if not len(b.near) and b.wall_clearance is None:
        return np.zeros(len(b.targets))
    factor = goal_power(b.goal_distance, cfg.repulsion_goal_power, cfg.repulsion_goal_cap)
    u = (0.5 * cfg.repulsion_gain) * squares * factor                    # (N, K)
    return b.mean_to_end(u)


def kinematic(p, b):
    """Penalty on the goal's line-of-sight rate above w_max (eq. 9-10), at the rollout end.

    thetadot = ((qdot_g - qdot) . J (q_g - q)) / (rho_g^2 + eps0), qdot_g = 0;
    cost = (max(0, |thetadot| - w_max) / w_max)^2.
    """
    cfg = p.cfg
    return sight_rate_excess(b.end, b.end_speed, p.goal[0], p.goal[1],
                             cfg.line_of_sight_epsilon, cfg.max_angular_velocity)


def speed(p, b):
    """Preference for the speed v_des that still lets the robot brake and turn into the goal:
    ((v - v_des) / v_max)^2 of the mean linear command v over the rollout's steps up to its
    end, so a constant candidate and a manoeuvre are scored on the same quantity."""
    v = b.mean_to_end(b.commands[..., 0])
    return ((v - p.preferred_speed) / p.cfg.max_linear_velocity) ** 2


def smoothness(p, b):
    """Change from the command in force to the rollout's first step (what would be
    published, for a constant candidate and a manoeuvre alike), normalised by the
    bounds."""
    cfg = p.cfg
    dv = (b.commands[:, 0, 0] - p.command[0]) / cfg.max_linear_velocity
    dw = (b.commands[:, 0, 1] - p.command[1]) / cfg.max_angular_velocity
    return dv ** 2 + dw ** 2


def heading(p, b):
    """(1 - cos e) / 2 of the heading error e at the rollout end, towards ``facing`` (the
    target if None); fades out within the goal tolerance, where facing no longer matters.
    Facing a target out of sight behind a block, with the path to it turning back round
    the block, a robot beside the block turned to face it and stood (forward into the
    block, or turning away from the target, each cost more): 14 s without getting going,
    5 of them at rest, in a BARN-like field."""
    x, y = p.target if p.facing is None else p.facing
    return heading_error_cost(b.end, x, y, p.cfg.goal_tolerance)


def barrier(p, b):
    """Collision barrier over the rollout against the obstacles' predicted positions.

    Zero when every step keeps ``safety_margin``; else 1 + the fraction of the horizon left
    after the first violating step (earlier contact costs more) + the mean over the steps
    of the violations summed over every obstacle and the walls, relative to the margin (so,
    when every command collides, e.g. when the robot already overlaps an obstacle or an
    uncertain track's grown disc, the one escaping fastest wins, and one driving into a
    second obstacle meanwhile loses: with the nearest obstacle's violation alone, a deep
    overlap with one hid the other). With uncertain tracks, the same is added once more for
    their discs not grown by their uncertainty (their predicted centres alone): when every
    command collides with the grown discs, as with walkers the laser saw only lately,
    those that would meet a walker's expected path lose first.
    """
    grown = p.radii[:, b.near].T - p.tracks.radii[b.near, None]         # (M', K)
    cost = _barrier(p, b, np.zeros_like(grown))
    if len(b.near) and np.any(grown > 0):
        cost += _barrier(p, b, grown)
    return cost


def _barrier(p, b, shift):
    """:func:`barrier` for the clearances to the near obstacles each raised by shift
    (M', K) [m], and the walls."""
    walls = b.wall_clearance if b.wall_clearance is not None else np.full(b.x.shape, np.inf)
    return barrier_cost(b.clearances, shift, walls, b.end_index, p.cfg.safety_margin)


def proximity(p, b):
    """Obstacle cost of the dynamic window approach: (1 - c / D)^2 for the smallest
    clearance c in [0, D] along the rollout, D = ``proximity_distance``."""
    d = p.cfg.proximity_distance
    c = np.minimum(np.maximum(b.min_clearance.min(axis=1), 0.0), d)
    return (1.0 - c / d) ** 2


def people(p, b):
    """Distance kept to people, as a costmap's inflation around them: :func:`proximity`
    over the obstacles that move (not still for ``static_time``) and the robots of a
    fleet, standing or not (:attr:`Problem.lively`: a robot parked beside another's way
    out pinned it there), D = ``people_distance``; walls and standing obstacles cost
    nothing here."""
    d = p.cfg.people_distance
    lively = p.lively[b.near]
    if not lively.any():
        return np.zeros(len(b.targets))
    c = least_clearances(b.clearances, np.flatnonzero(lively), np.zeros((0, 0)),
                         b.end_index).min(axis=1)
    return (1.0 - np.clip(c, 0.0, d) / d) ** 2


def soonest_strike(p, points, t, gain, reach):
    """(N,) the soonest time s >= 0 [s] after times t (N,) [s] at which a moving obstacle
    of ``p``'s tracks (constant velocity; its disc grown by ``gain`` standard deviations of
    its predicted centre as at t, and by ``reach`` [m]) would touch points (N, 2) [m]
    standing from then on; inf where none would. Robots of the fleet (Tracks.peer) are
    left out: each checks its commands against this robot standing where it is
    (core.method.braking), so they stop short of it."""
    tracks = p.tracks
    velocities = tracks.velocities if tracks.peer is None else np.where(
        tracks.peer[:, None], 0.0, tracks.velocities)
    columns = (points[:, 0], points[:, 1], np.asarray(t, dtype=float), *tracks.centers.T,
               *velocities.T, tracks.radii, tracks.position_std, tracks.velocity_std)
    return soonest_contact(*(np.ascontiguousarray(a, dtype=float) for a in columns), gain,
                           reach)


def struck_at_rest(p, points, t, end_speed=None):
    """(N,) (1 - s / T)^2 for the soonest s in [0, T] after times t (N,) [s] at which a
    moving obstacle's predicted disc (constant velocity, grown as at t, plus the safety
    margin) would touch the robot standing at points (N, 2) [m] from then on
    (:func:`soonest_strike`, robots of the fleet left out); the window
    T = the rollout's last time + ``evasion_horizon`` - t ends at the same instant for
    every point (a rollout that ends early, at the goal, looks as far ahead as one that
    does not); 0 where none would. With ``end_speed`` (N,) [m/s], the robot's speed as it
    gets there, the window is longer by ``evasion_restart_time`` times the fraction of
    top speed it lacks: a robot that has come to rest needs that long more to turn and
    get going out of a walker's way (it would stop in a head-on walker's lane seconds
    before the walker came within the window, and be unable to leave it)."""
    cfg = p.cfg
    s = soonest_strike(p, points, t, cfg.track_uncertainty_gain,
                       cfg.robot_radius + cfg.safety_margin)
    window = p.times[-1] + cfg.evasion_horizon - t
    if end_speed is not None:
        window = window + cfg.evasion_restart_time * (
            1.0 - np.minimum(np.abs(end_speed) / p.top_speed, 1.0))
    return (1.0 - np.minimum(s, window) / window) ** 2


def evasion(p, b):
    """Time to collision with the robot at rest where the rollout ends
    (:func:`struck_at_rest`, the window longer the slower the rollout ends). When standing
    is not enough (a walker heading at a standing robot, at its goal or not) a command
    that ends out of its way wins over waiting."""
    return struck_at_rest(p, b.end[:, :2], p.times[b.end_index], b.end_speed)


ONCOMING = -0.5
"""An obstacle is oncoming when its velocity's cosine with the robot's heading is below
this (it comes at the robot within 60 degrees of head-on)."""


def keep_right(p, b):
    """The passing rule between oncoming movers (robots of a fleet, and people, who keep
    to one side too): the mean over the rollout's steps of the largest
    ``s * (1 - c / D)`` over the oncoming moving obstacles ahead, s in [0, 1] how far the
    obstacle's centre lies to the robot's right (in units of the two radii), c its
    clearance, D = ``keep_right_distance``; two robots meeting head-on both veer to their
    right and pass left side to left side instead of mirroring each other."""
    cfg, tracks = p.cfg, p.tracks
    among = np.flatnonzero(p.moving[b.near])              # positions in b.near, its order
    idx = b.near[among]
    if not idx.size:
        return np.zeros(len(b.targets))
    u = tracks.velocities[idx]                                            # (M', 2)
    speed = np.linalg.norm(u, axis=1)
    heading = np.array([np.cos(p.pose[2]), np.sin(p.pose[2])])
    oncoming = (speed > cfg.static_speed) & (u @ heading < ONCOMING * speed)
    if not oncoming.any():
        return np.zeros(len(b.targets))
    sel = np.flatnonzero(oncoming)
    obs = p.obstacle_positions[:, idx[sel]].transpose(1, 2, 0)            # (M'', 2, K)
    dx = obs[:, 0, None, :] - b.x                                         # (M'', N, K)
    dy = obs[:, 1, None, :] - b.y
    c, s = np.cos(b.poses[..., 2]), np.sin(b.poses[..., 2])
    ahead = dx * c + dy * s
    right = dx * s - dy * c
    both = p.radii[:, idx[sel]].T[:, None, :] + cfg.robot_radius          # (M'', 1, K)
    d = cfg.keep_right_distance
    near = 1.0 - np.clip(b.clearances[among[sel]], 0.0, d) / d
    cost = np.where(ahead > -both, np.clip(right / both, 0.0, 1.0) * near, 0.0).max(axis=0)
    return b.mean_to_end(cost)


TERMS = {f.__name__: f for f in (attraction, goal_distance, repulsion, kinematic, speed,
                                 smoothness, heading, barrier, proximity, people, evasion,
                                 keep_right)}


def evaluate(problem, targets, sequences=None):
    """Objective of (N, 2) target commands and of (E, K, 2) command ``sequences`` ->
    (total (N + E,), {term: weighted (N + E,)}, Batch)."""
    batch = Batch(problem, np.asarray(targets, dtype=float), sequences)
    parts = {name: problem.cfg.weight(name) * TERMS[name](problem, batch)
             for name in problem.cfg.cost_terms}
    total = sum(parts.values()) if parts else np.zeros(len(targets))    # row by row, as np.sum
    return total, parts, batch
