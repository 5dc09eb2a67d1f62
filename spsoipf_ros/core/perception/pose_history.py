"""A short history of odometry poses, to place a sensor reading at the pose the robot had
at its stamp rather than at the newest one."""
from collections import deque

import numpy as np

from ..base.kinematics import arc_step, wrap_angle


class PoseHistory:
    """Poses (t [s], x, y [m], yaw [rad], v [m/s], w [rad/s]) of the last ``span`` [s].

    :meth:`at` interpolates between the two poses round a stamp (yaw along the shorter
    turn); a stamp up to ``extrapolate`` [s] after the newest pose is reached along the
    newest pose's arc (v, w); older than the oldest kept, or further ahead, is None.
    """

    def __init__(self, span=1.0, extrapolate=0.2):
        self.span, self.extrapolate = float(span), float(extrapolate)
        self.clear()

    def clear(self):
        self._poses = deque()

    def __len__(self):
        return len(self._poses)

    def add(self, t, x, y, yaw, v=0.0, w=0.0):
        """Record the pose at time t [s]; a stamp older than the newest (a clock reset)
        starts the history afresh."""
        if self._poses and t < self._poses[-1][0]:
            self.clear()
        self._poses.append((float(t), float(x), float(y), float(yaw), float(v), float(w)))
        while len(self._poses) > 2 and self._poses[1][0] < t - self.span:
            self._poses.popleft()

    def at(self, t):
        """(x, y, yaw) at time t [s], or None when t lies outside what the history covers."""
        if not self._poses:
            return None
        newest = self._poses[-1]
        if t >= newest[0]:
            if t - newest[0] > self.extrapolate:
                return None
            x, y, yaw = arc_step(newest[1], newest[2], newest[3], newest[4], newest[5],
                                 t - newest[0])
            return float(x), float(y), float(wrap_angle(yaw))
        times = np.fromiter((p[0] for p in self._poses), float, len(self._poses))
        i = int(np.searchsorted(times, t, side='right'))
        if i == 0:
            return None
        a, b = self._poses[i - 1], self._poses[i]
        f = (t - a[0]) / (b[0] - a[0]) if b[0] > a[0] else 1.0
        turn = float(wrap_angle(b[3] - a[3]))
        return (a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]),
                float(wrap_angle(a[3] + f * turn)))
