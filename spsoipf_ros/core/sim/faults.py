"""Faults the fake world injects on demand: noisy odometry and tracks, dropped tracks,
delayed messages, lost commands. Seeded, so a faulty run repeats exactly."""
from collections import deque

import numpy as np


class Faults:
    """odom_noise: std of the position [m] and yaw [rad] noise on odometry; track_noise: std
    of the noise on obstacle centres [m]; track_dropout: probability a track is left out of
    one publication; delay: age [s] of every odometry and obstacle message when it goes
    out; cmd_loss: probability a cmd_vel is lost; rng: numpy.random.Generator."""

    def __init__(self, rng, odom_noise=0.0, track_noise=0.0, track_dropout=0.0, delay=0.0,
                 cmd_loss=0.0):
        self.rng = rng
        self.odom_noise, self.track_noise = float(odom_noise), float(track_noise)
        self.track_dropout, self.delay, self.cmd_loss = (float(track_dropout), float(delay),
                                                         float(cmd_loss))
        self.queue = deque()          # (due time [s], item), in order

    def odometry(self, x, y, yaw):
        """The pose (x, y, yaw) as odometry reports it."""
        if not self.odom_noise:
            return x, y, yaw
        dx, dy, dyaw = self.rng.normal(0.0, self.odom_noise, 3)
        return x + dx, y + dy, yaw + dyaw

    def tracks(self, centers):
        """(M, 2) true centres -> (noisy centres (M, 2), kept (M,) bool)."""
        centers = np.asarray(centers, dtype=float).reshape(-1, 2)
        noisy = centers + self.rng.normal(0.0, self.track_noise, centers.shape) \
            if self.track_noise else centers
        kept = self.rng.uniform(size=len(centers)) >= self.track_dropout \
            if self.track_dropout else np.ones(len(centers), dtype=bool)
        return noisy, kept

    def command_lost(self):
        return bool(self.cmd_loss) and self.rng.uniform() < self.cmd_loss

    def send(self, now, item):
        """Queue ``item`` made at time now [s]; returns the items due by now (all of them at
        once without a delay)."""
        self.queue.append((now + self.delay, item))
        return self.due(now)

    def due(self, now):
        out = []
        while self.queue and self.queue[0][0] <= now + 1e-9:
            out.append(self.queue.popleft()[1])
        return out

    def clear(self):
        self.queue.clear()
