"""Unicycle kinematics: exact arc integration, acceleration ramps and batched rollouts."""
import math
from dataclasses import dataclass

import numpy as np

from .compiled import jit
from .lazy import lazy


def clip(a, low, high):
    """``np.clip`` without its dispatch overhead (several microseconds a call in numpy 2,
    which the hot path pays a dozen times a tick); NaN stays NaN."""
    return np.minimum(np.maximum(a, low), high)


@dataclass(frozen=True)
class Limits:
    """Kinematic limits of the robot.

    v_min, v_max [m/s]; w_max [rad/s] (|w| <= w_max); acc_v [m/s^2], acc_w [rad/s^2]
    bound how fast the command may change (``inf`` = unbounded).
    """

    v_min: float = 0.0
    v_max: float = 0.8
    w_max: float = np.pi / 6
    acc_v: float = np.inf
    acc_w: float = np.inf

    def __post_init__(self):
        for name in ('v_min', 'v_max', 'w_max', 'acc_v', 'acc_w'):
            val = getattr(self, name)
            if not isinstance(val, (int, float)) or np.isnan(val):
                raise ValueError(f'limits.{name}: not a number ({val!r})')
        if not np.isfinite(self.v_min) or not np.isfinite(self.v_max):
            raise ValueError('limits.v_min/v_max: must be finite')
        if self.v_min > self.v_max:
            raise ValueError(f'limits.v_min ({self.v_min}) > limits.v_max ({self.v_max})')
        if not np.isfinite(self.w_max) or self.w_max <= 0:
            raise ValueError(f'limits.w_max: must be finite and > 0, got {self.w_max}')
        if self.acc_v <= 0 or self.acc_w <= 0:
            raise ValueError('limits.acc_v/acc_w: must be > 0 (inf for unbounded)')

    @lazy
    def low(self):
        """(2,) lower command bounds (v, w), read-only."""
        return _frozen([self.v_min, -self.w_max])

    @lazy
    def high(self):
        """(2,) upper command bounds (v, w), read-only."""
        return _frozen([self.v_max, self.w_max])

    @lazy
    def stop(self):
        """(2,) the command nearest (0, 0) within the bounds, read-only."""
        return _frozen(clip(0.0, self.low, self.high))

    def clamp(self, command):
        """Clip (..., 2) commands into the bounds; non-finite entries become the stop command."""
        command = np.where(np.isfinite(command), command, self.stop)
        return clip(command, self.low, self.high)


def _frozen(values):
    """values as a read-only float64 array (shared by every caller)."""
    out = np.array(values, dtype=float)
    out.setflags(write=False)
    return out


def ramp(current, target, limits, t):
    """Command in force t [s] after starting to move from ``current`` towards ``target``.

    current: (2,) (v, w); target: (..., 2); t: (K,) [s]. Returns (..., K, 2): each
    component moves at its acceleration limit until it reaches its target.
    """
    step = _change(limits, t)                                               # (K, 2)
    target = np.asarray(target, dtype=float)
    out = _ramp(np.asarray(current, dtype=float), target.reshape(-1, 2), step)
    return out.reshape(target.shape[:-1] + step.shape)


@jit
def _ramp(current, targets, step):
    """:func:`ramp` for (P, 2) targets and (K, 2) largest changes -> (P, K, 2)."""
    out = np.empty((targets.shape[0], step.shape[0], 2))
    for p in range(targets.shape[0]):
        for k in range(step.shape[0]):
            for c in range(2):
                out[p, k, c] = current[c] + min(max(targets[p, c] - current[c],
                                                    -step[k, c]), step[k, c])
    return out


def _change(limits, t):
    """(K, 2) the most (v, w) may change over times t (K,) [s]: the acceleration limits
    times t, 0 at t = 0 even for an unbounded limit."""
    return _largest_change(limits.acc_v, limits.acc_w, np.asarray(t, dtype=float).reshape(-1))


@jit
def _largest_change(acc_v, acc_w, t):
    out = np.zeros((len(t), 2))
    for k in range(len(t)):
        if t[k] > 0.0:                     # inf * 0 is never computed
            out[k, 0], out[k, 1] = acc_v * t[k], acc_w * t[k]
    return out


def braking_sequences(commands, limits, times):
    """(C, K, 2): each of (C, 2) ``commands`` held over the first rollout step, then braked
    to (0, 0) at the acceleration limits over the remaining K - 1 steps (an unbounded
    limit stops within one step); times: (K,) the steps' end times [s]."""
    commands = np.asarray(commands, dtype=float)
    t = np.asarray(times, dtype=float)[1:] - times[0]                  # (K - 1,)
    brake = np.maximum(np.abs(commands[:, None, :]) - _change(limits, t), 0.0) \
        * np.sign(commands[:, None, :])                                  # (C, K - 1, 2)
    return np.concatenate([commands[:, None, :], brake], axis=1)


@jit
def arc_step(x, y, yaw, v, w, dt):
    """Exact unicycle motion over dt [s] with constant (v, w) from (x [m], y [m], yaw
    [rad]) -> (x, y, yaw): the robot moves the arc's chord, ``v dt sinc(w dt / 2)``, along
    the heading it has half-way (exact for any w, w = 0 included). Scalars; compiled."""
    half = 0.5 * w * dt
    length = v * dt * (math.sin(half) / half if half != 0.0 else 1.0)
    mid = yaw + half
    return x + length * math.cos(mid), y + length * math.sin(mid), yaw + w * dt


def pursuit(pose, current, target, v, limits, durations, aligned, gain, lookahead=0.0,
            ramp_dt=None):
    """Commands that drive a pose to a target point, or along a path, and stop at its end:
    (E, K, 2).

    pose: (3,); current: (2,) command in force; target: (2,) [m], or a path (P, 2) [m]
    followed by pure pursuit: each step aims at its first point ``lookahead`` [m] or more
    from the pose reached, never going back along it; v: top speed [m/s];
    aligned: (E,) [rad], one per variant; durations: (K,) how long each step's command is
    in force [s]; ramp_dt: (K,) over how long [s] each step's command may change from the
    one before at the acceleration limits (default: ``durations``; the first step's is
    the time since the command in force was sent). Each step, from the pose reached so
    far, the command moves at the acceleration limits towards w = gain * bearing (clipped
    to w_max) and, within ``aligned`` of the bearing, v * cos(bearing) limited so the robot
    can brake to a stop at the end and turn into the point aimed at (its turning radius
    no larger than the circle through robot and point tangent to its heading), else 0
    (turn in place first). A sequential recurrence over a few variants, which numpy would
    only slow down: compiled (core.base.compiled.jit).
    """
    points = np.asarray(target, dtype=float).reshape(-1, 2)
    rest = np.zeros(1) if len(points) == 1 else np.concatenate(    # path left after each
        [np.cumsum(np.hypot(*np.diff(points[::-1], axis=0).T))[::-1], [0.0]])
    brake = limits.acc_v if math.isfinite(limits.acc_v) else 1.0
    durations = np.asarray(durations, dtype=float).reshape(-1)
    change = _change(limits, durations if ramp_dt is None
                     else np.asarray(ramp_dt, dtype=float).reshape(-1))
    return _pursue(np.asarray(pose, dtype=float), float(current[0]), float(current[1]),
                   points, rest, float(v), limits.v_min, limits.v_max, limits.w_max,
                   np.ascontiguousarray(change[:, 0]), np.ascontiguousarray(change[:, 1]),
                   brake, durations, np.asarray(aligned, dtype=float), float(gain),
                   float(lookahead))


@jit
def _pursue(pose, v0, w0, points, rest, v, v_min, v_max, w_max, rate_v, rate_w, brake, dts,
            aligned, gain, lookahead):
    """:func:`pursuit`'s recurrence; rest (P,): path length after each point [m]; rate_v,
    rate_w, dts (K,): each step's largest change of v [m/s] and w [rad/s] and its
    duration [s]."""
    out = np.empty((len(aligned), len(dts), 2))
    for e in range(len(aligned)):
        x, y, yaw = pose[0], pose[1], pose[2]
        cv, cw = v0, w0
        j = 0
        for k in range(len(dts)):
            dt = dts[k]
            while j < len(points) - 1 and \
                    math.hypot(points[j, 0] - x, points[j, 1] - y) < lookahead:
                j += 1
            dx, dy = points[j, 0] - x, points[j, 1] - y
            dist = math.hypot(dx, dy)
            bearing = (math.atan2(dy, dx) - yaw + math.pi) % (2 * math.pi) - math.pi
            speed = 0.0
            if abs(bearing) < aligned[e] and math.cos(bearing) > 0:
                sin_b = 2.0 * abs(math.sin(bearing))
                speed = min(v, math.sqrt(2.0 * brake * max(dist + rest[j] - cv * dt, 0.0)),
                            w_max * dist / sin_b if sin_b > 1e-9 else math.inf) \
                    * math.cos(bearing)
            turn = min(max(gain * bearing, -w_max), w_max)
            cv = min(max(cv + min(max(speed - cv, -rate_v[k]), rate_v[k]), v_min), v_max)
            cw += min(max(turn - cw, -rate_w[k]), rate_w[k])
            out[e, k, 0], out[e, k, 1] = cv, cw
            x, y, yaw = arc_step(x, y, yaw, cv, cw, dt)
    return out


def rollout(pose, commands, dt):
    """Integrate piecewise-constant commands from a pose, exactly (:func:`arc_step`).

    pose: (3,) x [m], y [m], yaw [rad]; commands: (P, K, 2), the command during each step;
    dt: step length [s], one for all or (K,) one per step. Returns (P, K, 3): the pose at
    the end of each step.
    """
    commands = np.ascontiguousarray(commands, dtype=float)
    dt = np.asarray(dt, dtype=float)
    if dt.ndim == 0:
        dt = np.full(commands.shape[1], float(dt))
    return _rollout(np.asarray(pose, dtype=float), commands, dt)


@jit
def _rollout(pose, commands, dt):
    """:func:`rollout`'s recurrence over (P, K, 2) commands and (K,) durations."""
    out = np.empty(commands.shape[:2] + (3,))
    for p in range(commands.shape[0]):
        x, y, yaw = pose[0], pose[1], pose[2]
        for k in range(commands.shape[1]):
            x, y, yaw = arc_step(x, y, yaw, commands[p, k, 0], commands[p, k, 1], dt[k])
            out[p, k, 0], out[p, k, 1], out[p, k, 2] = x, y, yaw
    return out


def dead_reckon(pose, since, now, commands):
    """Where a pose measured at ``since`` [s] is at ``now`` [s], moved exactly by the
    commands sent meanwhile: pose (3,) [m, m, rad]; commands: [(t [s], v, w)] in time
    order, each in force from t until the next (the last sent before ``since`` at first;
    none: standing). Returns (3,)."""
    x, y, yaw = (float(a) for a in pose)
    v = w = 0.0
    for t, cv, cw in commands:
        if t <= since:
            v, w = cv, cw
    t = since
    for when, cv, cw in [c for c in commands if since < c[0] < now] + [(now, 0.0, 0.0)]:
        x, y, yaw = arc_step(x, y, yaw, v, w, when - t)
        t, v, w = when, cv, cw
    return np.array([float(x), float(y), float(yaw)])


def wrap_angle(a):
    """Wrap angles to [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi
