"""What becomes of the inputs before a tick: the newest pose carried to now by the commands
sent since its stamp, and, under load, the obstacle tracks worth refreshing."""
import numpy as np

from ..base.kinematics import dead_reckon
from ..base.types import RobotState


def carried(state, stamp, now, sent, timeout):
    """The robot at ``now`` [s]: ``state`` (RobotState) measured at ``stamp`` [s], carried
    to now by ``sent`` [(time [s], v, w)], the commands sent since (a delayed pose puts the
    robot where it was: at 0.8 m/s, 0.3 s of delay is 24 cm), with the last command as its
    velocity. A pose stamped in the future, older than ``timeout`` [s], or with no command
    sent, is the robot as it is."""
    if not 0.0 < now - stamp <= timeout or not sent:
        return state
    x, y, yaw = dead_reckon((state.x, state.y, state.yaw), stamp, now, list(sent))
    return RobotState(x, y, yaw, *sent[-1][1:])


def nearest(positions, position, cap):
    """Indices, in order, of the ``cap`` of ``positions`` (K, 2) [m] nearest ``position``
    (2,) [m], or all of them (cap 0, at most cap of them, or no position): the load-shedding
    rule, the others not refreshed and expiring if they stay far."""
    if not cap or len(positions) <= cap or position is None:
        return np.arange(len(positions))
    dist = np.hypot(*(positions - position).T)
    return np.sort(np.argpartition(dist, cap - 1)[:cap])
