"""One SPSO-IPF control tick as a pure function (docs/method.md, one epoch per control tick).

``plan(state, goal, tracks, cfg, rng, swarm)`` -> ``StepResult(command, swarm, diagnostics)``.
"""
import math
from dataclasses import dataclass, field

import numpy as np

from ..base.kinematics import pursuit, ramp, wrap_angle
from ..base.types import RobotState, Tracks, finite_array
from .braking import safe_command
from .costs import Problem, evaluate
from .potentials import attractive_force, repulsive_force, repulsive_force_from_clearance
from .swarm import (
    Swarm,
    adaptive_inertia,
    evolutionary_factor,
    init_swarm,
    move,
    remember,
    to_commands,
)


@dataclass
class StepResult:
    """Output of one tick.

    command: (2,) (v, w) to publish, finite and within the limits; target: (2,) the chosen
    target command it ramps towards; swarm: state to pass to the next tick (None for the
    optimisers without one); path: (K, 3) predicted poses of the chosen command, at
    times (K,) [s] from now, standing from the first within the goal tolerance on (the
    robot parks there: the plan shown and shared as its intent does not drive past);
    ends: (N, 2) rollout end points of every command scored this tick [m];
    cost, terms: its total and weighted per-term costs; info: scalar diagnostics.
    """

    command: np.ndarray
    target: np.ndarray
    swarm: Swarm
    path: np.ndarray
    times: np.ndarray
    ends: np.ndarray
    cost: float
    terms: dict
    info: dict = field(default_factory=dict)


TURN_GAIN = 2.0
"""Proportional gain [1/s] from heading error [rad] to turn rate of the pursuit candidate and
of the gradient optimiser."""


def goal_reached(state, goal, tolerance):
    """True when the robot centre is within ``tolerance`` [m] of the goal (2,)."""
    return math.hypot(goal[0] - state.x, goal[1] - state.y) <= tolerance


def select_tracks(tracks, position, cfg):
    """The tracks that can matter within the horizon, at most ``cfg.max_obstacles`` nearest.

    A track matters if its clearance now is within what robot and track can close over the
    horizon plus the largest influence distance of eq. 8. Returns (Tracks, count before cap).
    """
    if len(tracks) == 0:
        return tracks, 0
    gap = (np.linalg.norm(tracks.centers - position, axis=1)
           - tracks.inflated_radii(cfg.horizon, cfg.track_uncertainty_gain) - cfg.robot_radius)
    speed = np.linalg.norm(tracks.velocities, axis=1)
    v_max = cfg.max_linear_velocity
    u_max = cfg.max_obstacle_speed or 2.0 * v_max
    reach = (v_max + np.maximum(speed, np.where(tracks.observed, 0.0, u_max))) \
        * (cfg.horizon + cfg.influence_lookahead) + cfg.influence_margin \
        + cfg.fixed_influence_distance + cfg.safety_margin
    keep = np.flatnonzero(gap <= reach)
    if cfg.max_obstacles and keep.size > cfg.max_obstacles:
        nearest = np.argpartition(gap[keep], cfg.max_obstacles - 1)[:cfg.max_obstacles]
        return tracks.subset(keep[np.sort(nearest)]), keep.size
    return tracks.subset(keep), keep.size


def bearing_to(state, point):
    """Angle [rad] in [-pi, pi) from the robot's heading to the direction of ``point`` (2,)."""
    a = math.atan2(point[1] - state.y, point[0] - state.x) - state.yaw
    return (a + math.pi) % (2 * math.pi) - math.pi            # wrap_angle, for a float


def preferred_speed(state, target, cfg, target_offset=0.0):
    """v_des [m/s]: v_max, lowered so the robot can still brake (at its acceleration limit,
    1 m/s^2 if unbounded) before the goal, ``target_offset`` [m] of path beyond the target,
    and turn into a target off its heading (turning radius v / w_max no larger than the
    circle through robot and target tangent to the heading)."""
    dist = math.hypot(target[0] - state.x, target[1] - state.y)
    bearing = abs(bearing_to(state, target))
    brake = cfg.limits.acc_v if math.isfinite(cfg.limits.acc_v) else 1.0
    sin_b = math.sin(bearing) if bearing < math.pi / 2 else 1.0
    turn = cfg.max_angular_velocity * dist / (2.0 * sin_b) if sin_b > 1e-9 else math.inf
    return min(max(min(math.sqrt(2.0 * brake * (dist + target_offset)), turn), 0.0),
               cfg.max_linear_velocity)


def candidates(state, target, previous, cfg, v_des):
    """Fixed commands scored every tick beside the swarm (docs/deviations.md, item 7): stop,
    rotate either way, straight, full arcs, half arcs, the previous command, and a
    proportional turn towards the target. Returns (C, 2), clamped."""
    lim = cfg.limits
    v, w = lim.v_max, lim.w_max
    bearing = bearing_to(state, target)
    pursuit = [v_des * max(0.0, math.cos(bearing)),
               TURN_GAIN * bearing]
    fixed = np.array([[0, 0], [0, w], [0, -w], [v, 0], [v, w], [v, -w], [v / 2, w / 2],
                      [v / 2, -w / 2], previous, pursuit], dtype=float)
    return lim.clamp(fixed)


PIVOT_ALIGNED = 0.1
"""Heading error [rad] below which the pivoting pursuit stops turning in place."""


FOLLOW_LOOKAHEAD = 0.5
"""How far ahead [m] the path-following manoeuvre aims (pure pursuit): short, so it keeps
to the path round the bends where the path keeps clear of obstacles."""


def manoeuvres(state, target, previous, cfg, v_des, problem, path=None):
    """Command sequences scored beside the constant commands: (E, K, 2), driving to the
    target and stopping there, one turning in place first (unless the robot faces the
    target already, when the two are the same), one turning as it drives; and with a
    ``path`` (P, 2) [m] ahead, following it by pure pursuit (turning in place first where
    it lies behind), each over the steps of ``problem`` (costs.Problem). No constant
    command can do any of these; a passage at an angle, a gap just before the target with
    clutter behind it, a bend round an obstacle beside the robot need them."""
    pose = np.array([state.x, state.y, state.yaw])
    facing = abs(bearing_to(state, target)) < PIVOT_ALIGNED
    ramp_dt = problem.ramp_times.copy()
    ramp_dt[1:] -= problem.ramp_times[:-1]
    steps = dict(durations=problem.durations, ramp_dt=ramp_dt)
    moves = pursuit(pose, previous, target, v_des, cfg.limits,
                    aligned=[math.pi] if facing else [PIVOT_ALIGNED, math.pi],
                    gain=TURN_GAIN, **steps)
    if path is None or len(path) < 2:
        return moves
    return np.concatenate([moves, pursuit(pose, previous, path, v_des, cfg.limits,
                                          aligned=[0.5 * math.pi], gain=TURN_GAIN,
                                          lookahead=FOLLOW_LOOKAHEAD, **steps)])


def _validate(state, goal, tracks, cfg):
    if not isinstance(state, RobotState):
        raise ValueError(f'state: expected RobotState, got {type(state).__name__}')
    if not isinstance(tracks, Tracks):
        raise ValueError(f'tracks: expected Tracks, got {type(tracks).__name__}')
    return finite_array('goal', goal, (2,))


def plan(state, goal, tracks, cfg, rng, swarm=None, previous_command=None, target=None,
         target_offset=0.0, map_field=None, cost_to_go=None, static_reach=math.inf,
         pursue=None, follow=None, period=None, hold=None):
    """Run one control tick.

    state: RobotState; goal: (2,) [m]; tracks: Tracks; cfg: PlannerConfig;
    rng: numpy.random.Generator; swarm: the previous tick's Swarm, or None to start anew;
    previous_command: (2,) command in force (defaults to (state.v, state.w));
    target: (2,) point to attract to instead of the goal (global guidance) [m];
    target_offset: path length from the target on to the goal [m];
    map_field: the static map's walls (core.guidance.map_field.MapField), or None;
    cost_to_go: distance to the goal through the static world
    (core.guidance.static_world.CostToGo) for the attraction, or None; static_reach: the largest
    influence distance d0 of walls and still obstacles [m]; pursue: (2,) the point the
    pursuit manoeuvres drive to and the heading term faces [m] (defaults to the target;
    the navigator gives the farthest point of the guidance path in sight); follow: (P, 2)
    the guidance path ahead of the robot [m] for the path-following manoeuvre, or None;
    period: how long [s] since the command in force was sent (the published command
    changes from it by at most the acceleration limits times this; default
    ``rollout_dt``); hold: how long [s] the published command will be in force, until
    the next tick (the rollout's first step; default ``period``).
    Raises ValueError naming the field on bad input.
    """
    goal = _validate(state, goal, tracks, cfg)
    target = goal if target is None else finite_array('target', target, (2,))
    pursue = target if pursue is None else finite_array('pursue', pursue, (2,))
    target_offset = float(finite_array('target_offset', target_offset, ()))
    if target_offset < 0:
        raise ValueError(f'target_offset: must be >= 0, got {target_offset}')
    limits = cfg.limits
    prev = limits.clamp(np.array([state.v, state.w]) if previous_command is None
                        else finite_array('previous_command', previous_command, (2,)))
    considered, relevant = select_tracks(tracks, state.position, cfg)
    steps = max(1, int(round(cfg.horizon / cfg.rollout_dt)))
    dt = max(cfg.rollout_dt if period is None else float(finite_array('period', period, ())),
             0.0)
    hold = (dt or cfg.rollout_dt) if hold is None else float(finite_array('hold', hold, ()))
    if hold <= 0:
        raise ValueError(f'hold: must be > 0, got {hold}')
    problem = Problem(cfg=cfg, pose=np.array([state.x, state.y, state.yaw]), command=prev,
                      goal=goal, target=target, tracks=considered,
                      times=hold + cfg.rollout_dt * np.arange(steps), elapsed=dt,
                      preferred_speed=preferred_speed(state, target, cfg, target_offset),
                      target_offset=target_offset, map_field=map_field,
                      cost_to_go=cost_to_go, static_reach=float(static_reach),
                      facing=pursue)
    fixed = candidates(state, target, prev, cfg, problem.preferred_speed)
    follow = None if follow is None else finite_array('follow', follow, (None, 2))
    moves = manoeuvres(state, pursue, prev, cfg, problem.preferred_speed, problem, follow) \
        if cfg.manoeuvres else None
    _, swarm, info, (total, parts, batch, i) = OPTIMISERS[cfg.optimizer](
        problem, fixed, moves, swarm, rng)
    published = limits.clamp(ramp(prev, batch.targets, limits, [dt])[:, 0])
    j, path = i, None
    if cfg.braking_check:
        command, j, path, braking = safe_command(problem, published, total, i, dt,
                                                 batch.min_clearance.min(axis=1))
        info.update(braking)
    else:
        command = published[i]
    if path is None:
        path = batch.poses[j].copy()
        path[batch.end_index[j]:] = path[batch.end_index[j]]
    info.update(tracks=len(tracks), tracks_relevant=relevant, tracks_considered=len(considered),
                tracks_near=len(batch.near),
                min_clearance=float(batch.min_clearance[i].min()),
                preferred_speed=problem.preferred_speed)
    k = j if j >= 0 else i                  # the braking has no score: the chosen's
    return StepResult(command=command, target=batch.targets[j] if j >= 0 else command,
                      swarm=swarm, path=path, times=problem.times, ends=batch.end[:, :2],
                      cost=float(total[k]),
                      terms={name: float(v[k]) for name, v in parts.items()}, info=info)


def _swarm(problem, fixed, moves, swarm, rng):
    """SPSO with one evaluation per iteration: the particles move on the scores they have
    (from the last tick, for the first iteration), then positions, personal bests (re-scored,
    as the objective changed), the fixed candidates and the manoeuvres are scored together.

    Returns (best target (2,), swarm, info, (total, parts, batch, index of the best)).
    """
    cfg = problem.cfg
    low, high = cfg.limits.low, cfg.limits.high
    fresh = swarm is None or len(swarm) != cfg.particles
    swarm = init_swarm(rng, cfg.particles, cfg.particle_speed_fraction) if fresh \
        else swarm.copy()
    n = len(swarm)
    info = {}
    for it in range(cfg.iterations):
        if it or not fresh:
            g = int(np.argmin(swarm.best_costs))
            fe = evolutionary_factor(swarm.positions, g)
            inertia = adaptive_inertia(fe) if cfg.adaptive_inertia else cfg.inertia
            move(swarm, swarm.best_positions[g], inertia, cfg.c1, cfg.c2,
                 cfg.particle_speed_fraction, rng)
            info.update(evolutionary_factor=float(fe), inertia=float(inertia))
        targets = np.vstack([to_commands(swarm.positions, low, high),
                             to_commands(swarm.best_positions, low, high), fixed])
        total, parts, batch = evaluate(problem, targets, moves)
        swarm.best_costs = total[n:2 * n].copy()
        remember(swarm, total[:n])
    i = int(np.argmin(total))
    info['best_from'] = 'swarm' if i < 2 * n else 'candidate' if i < len(targets) \
        else 'manoeuvre'
    return batch.targets[i], swarm, info, (total, parts, batch, i)


def _grid(problem, fixed, moves, swarm, rng):
    """Exhaustive grid over the command bounds (the sampled window of DWA) and the
    manoeuvres, no swarm."""
    cfg = problem.cfg
    lim = cfg.limits
    v, w = np.meshgrid(np.linspace(lim.v_min, lim.v_max, cfg.grid_v),
                       np.linspace(-lim.w_max, lim.w_max, cfg.grid_w), indexing='ij')
    pool = np.vstack([np.stack([v.ravel(), w.ravel()], axis=1), fixed])
    scored = evaluate(problem, pool, moves)
    i = int(np.argmin(scored[0]))
    return scored[2].targets[i], None, dict(samples=len(scored[0])), (*scored, i)


def _gradient(problem, fixed, moves, swarm, rng):
    """The mere potential field: head along the total force at the robot, the attraction
    (eq. 3) towards the target plus the repulsion (eq. 5-7, d0 of eq. 8 at the current
    speed) of the obstacles and the map's nearest wall; speed v_des, scaled by the alignment
    and by |F| relative to the attraction's far-field magnitude eps * d_goal (so the robot
    stalls where the forces cancel)."""
    cfg, q = problem.cfg, problem.pose[:2]
    force = attractive_force(q, problem.target, cfg.attraction_gain,
                             cfg.attraction_switch_distance)
    tracks = problem.tracks
    if len(tracks):
        base, slope = problem.influence
        force = force + repulsive_force(
            q, tracks.centers, tracks.radii, cfg.robot_radius, problem.goal,
            cfg.repulsion_gain, base + slope * abs(problem.command[0]),
            cfg.repulsion_goal_power, cfg.repulsion_goal_cap, cfg.min_clearance).sum(axis=0)
    if problem.map_field is not None and problem.map_field.any:
        grad = problem.map_field.gradient(q)
        normal = grad / max(float(np.hypot(*grad)), 1e-12)
        force = force + repulsive_force_from_clearance(
            problem.map_field.clearance(q)[None] - cfg.robot_radius, normal[None],
            problem.goal - q, cfg.repulsion_gain,
            problem.wall_influence[0] + problem.wall_influence[1] * abs(problem.command[0]),
            cfg.repulsion_goal_power, cfg.repulsion_goal_cap, cfg.min_clearance)[0]
    magnitude = float(np.hypot(*force))
    err = float(wrap_angle(math.atan2(force[1], force[0]) - problem.pose[2]))
    scale = min(1.0, magnitude / (cfg.attraction_gain * cfg.attraction_switch_distance))
    best = cfg.limits.clamp(np.array([problem.preferred_speed * max(0.0, math.cos(err)) * scale,
                                      TURN_GAIN * err]))
    scored = evaluate(problem, best[None])
    return best, None, dict(force=magnitude), (*scored, 0)


OPTIMISERS = {'swarm': _swarm, 'grid': _grid, 'gradient': _gradient}
