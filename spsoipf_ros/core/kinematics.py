"""Unicycle kinematics: exact arc integration, acceleration ramps and batched rollouts."""
from dataclasses import dataclass

import numpy as np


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

    @property
    def low(self):
        """(2,) lower command bounds (v, w)."""
        return np.array([self.v_min, -self.w_max])

    @property
    def high(self):
        """(2,) upper command bounds (v, w)."""
        return np.array([self.v_max, self.w_max])

    def clamp(self, command):
        """Clip (..., 2) commands into the bounds; non-finite entries become the stop command."""
        stop = clip(0.0, self.low, self.high)
        command = np.where(np.isfinite(command), command, stop)
        return clip(command, self.low, self.high)


def ramp(current, target, limits, t):
    """Command in force t [s] after starting to move from ``current`` towards ``target``.

    current: (2,) (v, w); target: (..., 2); t: (K,) [s]. Returns (..., K, 2): each
    component moves at its acceleration limit until it reaches its target.
    """
    t = np.asarray(t, dtype=float)
    step = np.stack([limits.acc_v * t, limits.acc_w * t], axis=-1)          # (K, 2)
    delta = np.asarray(target)[..., None, :] - current                      # (..., 1, 2)
    return current + clip(delta, -step, step)


def pursuit(pose, current, target, v, limits, dt, steps, aligned, gain):
    """Commands that drive a pose to a target point and stop there: (E, K, 2).

    pose: (3,); current: (2,) command in force; target: (2,) [m]; v: top speed [m/s];
    aligned: (E,) [rad], one per variant. Each step, from the pose reached so far, the
    command moves at the acceleration limits towards w = gain * bearing (clipped to
    w_max) and, within ``aligned`` of the bearing, v * cos(bearing) limited so the robot
    can brake to a stop at the target and turn into it (its turning radius no larger than
    the circle through robot and target tangent to its heading), else 0 (turn in place
    first); dt [s], steps K.
    """
    aligned = np.asarray(aligned, dtype=float)
    out = np.empty((len(aligned), steps, 2))
    c = np.broadcast_to(np.asarray(current, dtype=float), out[:, 0].shape).copy()
    x, y, yaw = (np.full(len(aligned), float(a)) for a in pose)
    rate = np.array([limits.acc_v * dt, limits.acc_w * dt])
    brake = limits.acc_v if np.isfinite(limits.acc_v) else 1.0
    for k in range(steps):
        dx, dy = target[0] - x, target[1] - y
        bearing = wrap_angle(np.arctan2(dy, dx) - yaw)
        dist = np.hypot(dx, dy)
        left = np.maximum(dist - c[:, 0] * dt, 0.0)                 # after this step
        turn = limits.w_max * dist / np.maximum(2.0 * np.abs(np.sin(bearing)), 1e-9)
        speed = np.minimum(np.minimum(v, np.sqrt(2.0 * brake * left)), turn) * \
            np.maximum(np.cos(bearing), 0.0)
        goal = np.stack([np.where(np.abs(bearing) < aligned, speed, 0.0),
                         clip(gain * bearing, -limits.w_max, limits.w_max)], axis=-1)
        c += clip(goal - c, -rate, rate)
        c[:, 0] = clip(c[:, 0], limits.v_min, limits.v_max)
        out[:, k] = c
        x, y, yaw = arc_step(x, y, yaw, c[:, 0], c[:, 1], dt)
    return out


def chord(v, w, dt):
    """Length [m] and turn [rad] of the exact unicycle arc over dt [s] at constant (v, w):
    the robot moves ``length`` along the heading it has half-way, ``yaw + turn / 2``.
    Broadcasts; exact for any w, w = 0 included (the sinc)."""
    turn = w * dt
    return v * dt * np.sinc(turn / (2.0 * np.pi)), turn


def arc_step(x, y, yaw, v, w, dt):
    """Exact unicycle motion over dt [s] with constant (v, w); broadcasts. -> (x, y, yaw)."""
    length, turn = chord(v, w, dt)
    mid = yaw + 0.5 * turn
    return x + length * np.cos(mid), y + length * np.sin(mid), yaw + turn


def rollout(pose, commands, dt):
    """Integrate piecewise-constant commands from a pose, exactly.

    pose: (3,) x [m], y [m], yaw [rad]; commands: (P, K, 2), the command during each step;
    dt: step length [s]. Returns (P, K, 3): the pose at the end of each step.
    """
    length, turn = chord(commands[..., 0], commands[..., 1], dt)      # (P, K)
    out = np.empty(commands.shape[:-1] + (3,))
    yaw = np.cumsum(turn, axis=-1, out=out[..., 2])
    yaw += pose[2]
    mid = yaw - 0.5 * turn
    for axis, trig in ((0, np.cos), (1, np.sin)):
        np.cumsum(length * trig(mid), axis=-1, out=out[..., axis])
        out[..., axis] += pose[axis]
    return out


def wrap_angle(a):
    """Wrap angles to [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi
