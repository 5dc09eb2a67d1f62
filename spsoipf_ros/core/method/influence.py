"""The predictive influence distance d0 (docs/method.md, paper eq. 8)."""
import numpy as np


def influence_distance(robot_speed, obstacle_velocities, observed, lookahead, margin, v_max,
                       max_obstacle_speed=None):
    """d0 per obstacle [m].

    robot_speed: scalar or array broadcastable against (M,) (e.g. (P, 1) for one speed per
    particle) [m/s]; obstacle_velocities: (M, 2) [m/s]; observed: (M,) bool;
    lookahead: T [s]; margin: d01 [m]; v_max: the robot's top speed [m/s];
    max_obstacle_speed: known bound on obstacle speed [m/s], or None if unknown.

    Eq. 8's three cases, per obstacle:
      observed velocity:         T (|qdot| + |u_j|) + d01
      else a max speed is known: T (|qdot| + u_max) + d01
      otherwise:                 T * 2 v_max + d01
    """
    base, slope = influence_affine(obstacle_velocities, observed, lookahead, margin, v_max,
                                   max_obstacle_speed)
    return base + slope * np.abs(np.asarray(robot_speed, dtype=float))


def influence_affine(obstacle_velocities, observed, lookahead, margin, v_max,
                     max_obstacle_speed=None):
    """Eq. 8 as d0 = base + slope * |qdot|, per obstacle: (base (M,) [m], slope (M,) [s]).

    Eq. 8 is affine in the robot speed, so a batch evaluates it with one multiply-add.
    """
    speed = np.linalg.norm(obstacle_velocities, axis=-1)
    if max_obstacle_speed is None:
        fallback, fallback_slope = 2.0 * v_max, 0.0
    else:
        fallback, fallback_slope = max_obstacle_speed, 1.0
    base = lookahead * np.where(observed, speed, fallback) + margin
    slope = lookahead * np.where(observed, 1.0, fallback_slope)
    return base, slope
