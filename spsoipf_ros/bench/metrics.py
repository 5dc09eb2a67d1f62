"""What a run's trajectory says: path length, smoothness of the commands, jerk.

The definitions follow the scenario format's outcome rules (``../shared/docs``): the path
is measured from the rows up to the run's end, the angular command's total variation over
all rows; ``check_runs.py`` recomputes the same from the same files.
"""
import numpy as np


def trajectory_metrics(traj, control_period=0.1):
    """traj: (T, 6) rows t, x, y, yaw, v, w. Returns a dict of
    path_length_m, mean_abs_w [rad/s], tv_w [rad/s] (sum of |change| of w between rows) and
    jerk (RMS of the second difference of v at the control period, [m/s^3])."""
    t, xy, v, w = traj[:, 0], traj[:, 1:3], traj[:, 4], traj[:, 5]
    length = float(np.hypot(*np.diff(xy, axis=0).T).sum()) if len(traj) > 1 else 0.0
    ticks = np.arange(t[0], t[-1] + 1e-9, control_period) if len(t) else np.zeros(0)
    v_tick = v[np.clip(np.searchsorted(t, ticks + 1e-9, side='right') - 1, 0, None)] \
        if len(t) else ticks
    jerk = np.diff(v_tick, n=2) / control_period ** 2
    return dict(path_length_m=length,
                mean_abs_w=float(np.abs(w).mean()) if len(w) else 0.0,
                tv_w=float(np.abs(np.diff(w)).sum()),
                jerk=float(np.sqrt(np.mean(jerk ** 2))) if jerk.size else 0.0)
