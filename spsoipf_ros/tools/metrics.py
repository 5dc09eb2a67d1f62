"""What a run's trajectory says: path length, smoothness of the commands, jerk.

The definitions follow the scenario format's outcome rules (docs/scenario-format.md): the
path is measured from the rows up to the run's end, the angular command's total variation
over all rows; a referee of the format recomputes the same from the same files.
"""
import math
from dataclasses import replace

import numpy as np
from scipy.optimize import linear_sum_assignment

from spsoipf_ros.core.perception.laser import LaserPose
from spsoipf_ros.core.sim.scenario import ObstacleMotion, obstacle_positions, obstacle_velocities
from spsoipf_ros.core.sim.world import World

JERK_PERIOD = 0.1
"""Sampling period [s] of the linear command for the jerk, whatever the control rate (the
second difference over a shorter period is larger for the same ramps)."""


def command_accelerations(traj, control_period):
    """(acc_v, acc_w): the largest change of the linear [m/s^2] and angular [rad/s^2]
    command in force between the trajectory's rows (T, 6) where it changes, over the time
    since the change before, at most ``control_period`` [s] (a command held for several
    ticks may still only change by one period's worth: the strict reading)."""
    t, cmd = traj[:, 0], traj[:, 4:6]
    change = np.flatnonzero(np.any(np.diff(cmd, axis=0) != 0.0, axis=1)) + 1
    if not change.size:
        return 0.0, 0.0
    start = t[change - 1]                     # a row's command is in force since the row before
    dt = np.minimum(np.diff(start, prepend=t[0]), control_period)
    rate = np.abs(cmd[change] - cmd[change - 1]) / np.maximum(dt, 1e-9)[:, None]
    return float(rate[:, 0].max()), float(rate[:, 1].max())


def trajectory_metrics(traj, control_period=0.1):
    """traj: (T, 6) rows t, x, y, yaw, v, w; control_period: the planner's [s]. Returns a
    dict of path_length_m, mean_abs_w [rad/s], tv_w [rad/s] (sum of |change| of w between
    rows), jerk (RMS of the second difference of v every JERK_PERIOD, [m/s^3]) and acc_v,
    acc_w (:func:`command_accelerations`)."""
    t, xy, v, w = traj[:, 0], traj[:, 1:3], traj[:, 4], traj[:, 5]
    length = float(np.hypot(*np.diff(xy, axis=0).T).sum()) if len(traj) > 1 else 0.0
    ticks = np.arange(t[0], t[-1] + 1e-9, JERK_PERIOD) if len(t) else np.zeros(0)
    v_tick = v[np.clip(np.searchsorted(t, ticks + 1e-9, side='right') - 1, 0, None)] \
        if len(t) else ticks
    jerk = np.diff(v_tick, n=2) / JERK_PERIOD ** 2
    acc_v, acc_w = command_accelerations(traj, control_period) if len(t) else (0.0, 0.0)
    return dict(path_length_m=length,
                mean_abs_w=float(np.abs(w).mean()) if len(w) else 0.0,
                tv_w=float(np.abs(np.diff(w)).sum()),
                jerk=float(np.sqrt(np.mean(jerk ** 2))) if jerk.size else 0.0,
                acc_v=acc_v, acc_w=acc_w)


INTIMATE = 0.45
"""Clearance [m] to a person within which a robot is in their intimate zone (Hall's
proxemics, 0-45 cm, as social-navigation benchmarks count it), edge to edge."""
MOVING_CONTACT = 0.05
"""Command speed [m/s] above which a collision is a moving contact (the referee's)."""


def people_metrics(scenario, traj, collided, radius=None):
    """Passive safety and social distance of a run: traj (T, 6) rows; collided: the run
    ended in a collision (at its last row, where the world stops); radius: the robot's [m]
    (default the scenario's first). Returns a dict of
    contact_speed (|v| in force at the collision [m/s], NaN without one), moving_contact
    (above MOVING_CONTACT), min_moving_clearance_m (least edge-to-edge distance to an
    obstacle that moves [m], inf with none) and intimate_s (time within INTIMATE of one
    [s])."""
    speed = abs(float(traj[-1, 4])) if collided and len(traj) else math.nan
    moving = [o for o in scenario.obstacles if o.moving]
    least, close = math.inf, 0.0
    if moving and len(traj):
        radii = np.array([o.radius for o in moving]) + (
            scenario.robot_radius if radius is None else radius)
        motion = ObstacleMotion(moving)
        gaps = np.array([np.min(np.hypot(*(motion.at(t) - xy).T) - radii)
                         for t, xy in zip(traj[:, 0], traj[:, 1:3])])
        least = float(gaps.min())
        close = float(np.sum(np.diff(traj[:, 0])[gaps[:-1] < INTIMATE]))
    return dict(contact_speed=speed, moving_contact=bool(speed > MOVING_CONTACT),
                min_moving_clearance_m=least, intimate_s=close)


GATE = 0.5
"""Farthest [m] a track's centre may be from an obstacle's to be that obstacle's."""


def tracking_metrics(frames, scenario, traj, laser, max_diameter=1.2, min_beams=3):
    """How well the planner's laser tracks followed the truth.

    frames: [(stamp [s], {id: (centre (2,), radius, velocity (2,))})], the confirmed tracks
    the planner published; traj: (T, 6) the run's true trajectory rows; laser: the
    simulated core.perception.laser.LaserSpec. At each frame the truth is what the laser could have
    tracked: obstacles no wider than ``max_diameter`` hit by ``min_beams`` beams or more
    of a noise-free scan from the robot's true pose. Tracks and obstacles are matched by
    least centre distance within GATE. Returns a dict: pos_rmse [m] of matched pairs,
    vel_rmse [m/s] of those whose velocity the planner knew (a track's velocity is unknown,
    NaN, until it has shown motion or standing: eq. 8's third case, not a speed of zero),
    vel_unknown, the share of matched pairs whose velocity was not yet known, missed
    (trackable obstacles with no track) and false (tracks moving faster than 0.2 m/s near
    no obstacle at all) per frame, id_switches (an obstacle matched to another id than at
    its previous match) and frames.
    """
    obs = scenario.obstacles
    radii = np.array([o.radius for o in obs]).reshape(-1)
    world = World(scenario)
    err_p, err_v, unknown, missed, false, switches, last = [], [], 0, 0, 0, 0, {}
    for stamp, tracks in frames:
        i = min(max(int(np.searchsorted(traj[:, 0], stamp)), 0), len(traj) - 1)
        world.t, (world.x, world.y, world.yaw) = stamp, traj[i, 1:4]
        _, hit = world.scan(replace_noise(laser), LaserPose(), None)
        beams = np.bincount(hit[hit >= 0], minlength=len(obs))
        trackable = np.flatnonzero((beams >= min_beams) & (2 * radii <= max_diameter))
        truth = obstacle_positions(obs, stamp).reshape(-1, 2)
        speeds = obstacle_velocities(obs, stamp).reshape(-1, 2)
        ids = list(tracks)
        c = np.array([tracks[k][0] for k in ids]).reshape(-1, 2)
        u = np.array([tracks[k][2] for k in ids]).reshape(-1, 2)
        d = np.hypot(*(c[:, None] - truth[None, trackable]).transpose(2, 0, 1))
        rows, cols = linear_sum_assignment(np.where(d <= GATE, d, 1e6)) if d.size else ([], [])
        matched = {}
        for r, k in zip(rows, cols):
            if d[r, k] <= GATE:
                j = trackable[k]
                matched[j] = ids[r]
                err_p.append(d[r, k])
                if np.all(np.isfinite(u[r])):
                    err_v.append(np.hypot(*(u[r] - speeds[j])))
                else:
                    unknown += 1
                if j in last and last[j] != ids[r]:
                    switches += 1
                last[j] = ids[r]
        missed += len(trackable) - len(matched)
        surface = np.hypot(*(c[:, None] - truth[None]).transpose(2, 0, 1)) - radii
        near_any = surface.min(axis=1, initial=np.inf) <= GATE
        false += int(np.sum(~near_any & (np.nan_to_num(np.hypot(*u.T)) > 0.2)))
    n = max(len(frames), 1)
    rms = lambda e: float(np.sqrt(np.mean(np.square(e)))) if e else float('nan')  # noqa
    return dict(pos_rmse=rms(err_p), vel_rmse=rms(err_v),
                vel_unknown=unknown / len(err_p) if err_p else float('nan'), missed=missed / n,
                false=false / n, id_switches=switches, frames=len(frames))


def replace_noise(laser):
    """The laser without noise or dropout (the truth's view)."""
    return replace(laser, noise=0.0, dropout=0.0)
