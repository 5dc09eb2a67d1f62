"""The navigator's state across ticks, shared by the planner node and the pure closed loop:
goal, swarm, command in force, global guidance, progress checking and recovery.

Per tick: reached (``GOAL_CONFIRM`` ticks in a row)? -> guidance (replanned when due) ->
progress check (along the guidance's cost-to-go, measured afresh from where the robot is
when a new field comes; no progress for a third of ``blocked_timeout``: replan; for two
thirds: rotate in place towards the point of the path in sight; for all of it: blocked,
unless something moves within WAIT_NEAR; a swarm collapsed while the robot stands without
progress among things standing: sown afresh) -> one SPSO-IPF step (core.method.planner.plan)
down the guidance's cost-to-go.
"""
import math
from dataclasses import dataclass, field, replace

import numpy as np

from ..base.kinematics import ramp
from ..guidance.replan import Guidance, same_goal, world_from
from ..method.planner import FOLLOW_LOOKAHEAD, StepResult, bearing_to, goal_reached, plan
from .intents import roundabout_point
from .worker import Request

ALIGNED = 0.2
"""Heading error [rad] at which an in-place recovery rotation ends."""
RESOW_AFTER = 1.0
"""Time [s] without progress after which a swarm collapsed (COLLAPSED) while the robot
stands still among things that stand still too is sown afresh: collapsed onto the stop
command, every particle there and none moving, it explores nothing more, and where
nothing around changes it stays so, though a slow turn out of the corner may score
better. Among things that move (or whose motion is not known yet) the stop is kept: the
scene changes by itself, and the fixed candidates and manoeuvres still explore."""
COLLAPSED = 1e-3
"""Extent of the particles (Swarm.spread, a fraction of each command range) below which the
swarm has collapsed onto one command."""
WAIT_NEAR = 1.0
"""Distance [m] from the robot's edge within which something that moves keeps a robot
without progress waiting instead of giving its goal up as blocked: held by people or by
the robots of its fleet, it is not in a dead end (a robot of a 16-robot circle gave up in
the crowded centre)."""
GOAL_CONFIRM = 3
"""Ticks in a row the pose must be within the goal tolerance before the goal counts as
reached (meanwhile the robot keeps closing in), so one noisy pose just inside does not
stop the robot just outside."""


@dataclass
class Decision:
    """What a tick decided. command: (2,) (v, w); status: navigating / reached / blocked;
    mode: plan / rotate / stop; reason: why it stopped (blocked); step: the planner's
    StepResult when it planned; info: scalars for diagnostics."""

    command: np.ndarray
    status: str
    mode: str
    reason: str = ''
    step: StepResult = None
    info: dict = field(default_factory=dict)


def _anything_moves(tracks, cfg, position=None, within=math.inf):
    """Whether any of ``tracks`` (core.base.types.Tracks) moves faster than ``static_speed``
    or moves as far as anyone knows (velocity not observed yet); with ``position`` (2,)
    [m], of those within ``within`` [m] of the robot's edge there."""
    moving = ~tracks.observed | (np.hypot(*tracks.velocities.T) > cfg.static_speed)
    if position is not None:
        moving &= np.hypot(*(tracks.centers - position).T) - tracks.radii \
            - cfg.robot_radius <= within
    return bool(np.any(moving))


ESCAPE_STEP = 0.05
"""Spacing [m] of the central differences that give the static world's clearance gradient
(a fraction of a grid cell's or a map cell's size)."""


def _escape(state, world, cfg):
    """The bearing [rad] of the way the clearance of a robot standing within
    ``safety_margin`` of the static world ``world`` (core.guidance.static_world.StaticWorld) grows
    fastest, or None where it keeps the margin (or the world gives no gradient). Every
    rollout of such a robot meets the barrier, and turning in place scores the same as
    standing: one wedged against a corner of the laser's grid (its cells grown onto the
    robot as it turned), facing its path, stood there until it gave up (``barn_33``)."""
    here = np.asarray(state.position, dtype=float)
    h = ESCAPE_STEP
    c = world.clearance(here + np.array([[0.0, 0.0], [h, 0.0], [-h, 0.0], [0.0, h],
                                         [0.0, -h]]))
    if not c[0] - cfg.robot_radius < cfg.safety_margin:
        return None
    grad = np.array([c[1] - c[2], c[3] - c[4]])
    if not np.all(np.isfinite(grad)) or not np.any(grad):
        return None
    return bearing_to(state, here + grad)


class Navigator:
    """worker: a core.pilot.worker.GuidanceWorker to run the guidance searches in (the
    tick then never waits for one: the first search for a goal is handed to it as the goal
    comes in, :meth:`plan_ahead`, and a tick before it is done attracts straight at the
    goal), or None to run them inline (reproducible: the pure closed loop)."""

    def __init__(self, cfg, rng, worker=None):
        self.cfg, self.rng, self.worker = cfg, rng, worker
        self.guidance = Guidance(cfg)
        self.asked = None               # the goal (2,) of the last search handed to the worker
        self.goal = None
        self.external = None            # (path (P, 2), time received [s]) from outside
        self.reset()

    def reset(self):
        """Forget what depends on time (after a backward jump of the clock) and motion."""
        self.swarm, self.command = None, np.zeros(2)
        self.progress = None            # (best measure [m], time [s], replanned, rotating)
        self.measured_with = None       # the cost-to-go the best measure was read on
        self.inside = 0                 # ticks in a row within the goal tolerance
        self.guidance.reset()
        self.asked = None

    def reconfigure(self, cfg):
        self.cfg = cfg
        self.guidance.cfg = cfg

    def set_external_path(self, path, now):
        """A global planner's path (P, 2) [m] to follow while it is fresh
        (``external_plan_timeout``); its last point becomes the goal."""
        path = np.asarray(path, dtype=float)
        if path.ndim != 2 or path.shape[1] != 2 or len(path) < 2:
            raise ValueError(f'plan: expected at least 2 points, got shape {path.shape}')
        if not np.all(np.isfinite(path)):
            raise ValueError('plan: non-finite points')
        if self.goal is None or np.hypot(*(path[-1] - self.goal)) > 1e-6:
            self.set_goal(path[-1])
        self.external = (path, now)

    def set_goal(self, goal):
        self.goal = np.asarray(goal, dtype=float)
        self.external = None
        self.progress = None
        self.inside = 0
        self.guidance.reset()
        self.asked = None

    def _ask(self, now, position, goal, world):
        """Hand a guidance search to the worker (a queued one is superseded)."""
        self.worker.submit(Request(now, np.array(position), np.array(goal), world, self.cfg))
        self.asked = np.array(goal)

    def plan_ahead(self, now, position, still, map_field=None):
        """As a goal comes in, at now [s]: its first guidance search handed to the worker
        from position (2,) [m] in the static world of still (Tracks) and map_field (or
        None), so that the next tick finds it done rather than waiting for it. Nothing
        without a goal, the guidance or a worker (searches inline are the tick's)."""
        if self.goal is not None and self.cfg.guidance and self.worker is not None \
                and not self.worker.failed and self.external is None:
            self._ask(now, position, self.goal, world_from(still, map_field))

    def _guide(self, now, position, goal, world, force=False):
        """Replan the guidance when due: inline, or through the worker, never waiting for
        it: the newest search it finished for this goal adopted first, then another asked
        for if one is due after it. Returns True when the path changed."""
        g = self.guidance
        if self.worker is None or self.worker.failed:
            return g.update(now, position, goal, world, force)
        done = self.worker.take(now)
        adopted = done is not None and same_goal(done.request.goal, goal)
        if adopted:
            g.adopt(done.request.stamp, done.path, done.request.world, done.request.goal,
                    done.field, done.seconds)
        new = self.asked is None or not same_goal(goal, self.asked)
        if force or new or (self.worker.idle and g.due(now, position, goal, world)):
            self._ask(now, position, goal, world)
        return adopted

    def _stop(self, status, mode, reason=''):
        self.command = np.zeros(2)
        self.swarm = None
        return Decision(np.zeros(2), status, mode, reason)

    def tick(self, now, state, tracks, still, map_field=None, period=None, hold=None):
        """One control tick at time now [s]: state (RobotState); tracks (Tracks) all
        obstacles; still (Tracks) those that stand still; map_field: the static map
        (core.guidance.map_field.MapField) or None; period: time [s] since the command in force was
        sent (None: ``rollout_dt``), over which the new one may change by the acceleration
        limits; hold: the control period [s], until the next tick (None: ``period``)."""
        cfg, goal = self.cfg, self.goal
        self.inside = self.inside + 1 if goal_reached(state, goal, cfg.goal_tolerance) else 0
        if self.inside >= GOAL_CONFIRM:
            return self._stop('reached', 'stop')
        target, left, sighted = goal, 0.0, goal
        replanned = False
        world = world_from(still, map_field)
        external = self.external is not None and \
            0 <= now - self.external[1] <= cfg.external_plan_timeout
        if external:
            self.guidance.adopt(now, self.external[0], world)
            target, left = self.guidance.target(state.position, goal, shortcut=False)
            sighted = target
        elif cfg.guidance:
            if self.external is not None:         # gone stale: plan our own again
                self.external = None
                self.guidance.reset()
            replanned = self._guide(now, state.position, goal, world)
            target, left, sighted = self.guidance.aims(state.position, goal)
        field = self.guidance.field if cfg.guidance and not external else None
        measure = float(field(state.position)) if field is not None else \
            left + float(np.hypot(*(target - state.position)))
        if self.progress is not None and field is not self.measured_with:
            self.progress[0] = measure      # another field measures another way: from here
        self.measured_with = field
        if self.progress is None or measure < self.progress[0] - cfg.progress_distance:
            self.progress = [measure, now, False, False]
        stalled = now - self.progress[1]
        info = dict(guided=bool((cfg.guidance or external) and self.guidance.path is not None),
                    external_plan=external, replanned=replanned, stalled_s=stalled,
                    path_left_m=measure, guidance_age_s=now - self.guidance.planned_at)
        if stalled > cfg.blocked_timeout and not _anything_moves(tracks, cfg, state.position,
                                                                  WAIT_NEAR):
            return self._stop('blocked', 'stop', f'no progress of {cfg.progress_distance} m '
                              f'towards the goal in {cfg.blocked_timeout} s')
        if cfg.guidance and not external and stalled > cfg.blocked_timeout / 3 \
                and not self.progress[2]:
            self.progress[2] = True
            self._guide(now, state.position, goal, world, True)
            target, left, sighted = self.guidance.aims(state.position, goal)
            field = self.guidance.field
            info['replanned'] = True
        bearing = bearing_to(state, sighted)          # where the path can be driven to
        escape = _escape(state, world, cfg) \
            if stalled > cfg.blocked_timeout / 3 and not self.progress[3] else None
        if escape is not None or stalled > 2 * cfg.blocked_timeout / 3 \
                and not self.progress[3]:
            bearing = bearing if escape is None else escape
            if abs(bearing) > ALIGNED:
                turn = np.array([0.0, math.copysign(cfg.max_angular_velocity, bearing)])
                self.command = cfg.limits.clamp(
                    ramp(self.command, turn, cfg.limits,
                         [cfg.rollout_dt if period is None else period])[0])
                self.swarm = None
                return Decision(self.command, 'navigating', 'rotate', info=info)
            self.progress[3] = True           # aligned: one rotation per stall
        if stalled > RESOW_AFTER and not np.any(self.command) and self.swarm is not None \
                and self.swarm.spread < COLLAPSED and not _anything_moves(tracks, cfg):
            self.swarm = None
        reach = self.guidance.room_ahead(state.position, cfg.max_linear_velocity * cfg.horizon) \
            if field is not None and cfg.static_reach_from_path else math.inf
        turn = roundabout_point(state.position, goal, tracks, cfg.fleet_roundabout) \
            if cfg.fleet_roundabout > 0 else None
        if turn is None:
            follow = self.guidance.ahead(state.position, cfg.max_linear_velocity * cfg.horizon
                                         + FOLLOW_LOOKAHEAD) if cfg.guidance or external \
                else None
            to_go = field if cfg.guidance_cost_to_go else None
        else:                                 # round a crowd of peers, not along the path
            target, left, sighted, follow, to_go = turn, float(np.hypot(*(goal - turn))), \
                turn, None, None
            tracks = replace(tracks, assumed=None)    # and no one goes first: all go round
            info['roundabout'] = True
        step = plan(state, goal, tracks, cfg, self.rng, self.swarm, self.command, target,
                    left, map_field, to_go, max(reach, cfg.safety_margin), sighted, follow,
                    period, hold)
        self.swarm, self.command = step.swarm, step.command
        return Decision(step.command, 'navigating', 'plan', step=step, info=info)
