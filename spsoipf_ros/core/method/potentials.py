"""The improved potential field (docs/method.md, paper eqs. 2-7).

All functions broadcast: ``q`` is (..., 2) [m]; obstacle arrays broadcast against
``q[..., None, :]`` so a batch of P particles x K rollout steps x M obstacles is one call.
"""
import numpy as np


def attractive_potential(q, goal, eps, d_goal):
    """Quadratic within ``d_goal`` of the goal, conic beyond (eq. 2).

    q: (..., 2) [m]; goal: (2,) [m]; eps: gain [1/m^2 per unit cost]; d_goal [m].
    Returns (...,).
    """
    return attractive_from_distance(np.linalg.norm(q - goal, axis=-1), eps, d_goal)


def attractive_from_distance(rho, eps, d_goal):
    """Eq. 2 as a function of the distance rho (...,) [m] to the goal (Euclidean, or along a
    guidance path)."""
    return np.where(rho <= d_goal, 0.5 * eps * rho ** 2,
                    d_goal * eps * rho - 0.5 * eps * d_goal ** 2)


def attractive_force(q, goal, eps, d_goal):
    """-grad of :func:`attractive_potential` (eq. 3). Returns (..., 2)."""
    diff = q - goal
    rho = np.linalg.norm(diff, axis=-1, keepdims=True)
    scale = np.where(rho <= d_goal, eps, d_goal * eps / np.maximum(rho, 1e-12))
    return -scale * diff


def clearance(q, centers, radii, robot_radius):
    """Signed free distance from the robot disc at q to obstacle discs.

    q: (..., 2); centers: (..., M, 2) (broadcast against q[..., None, :]); radii: (M,) [m].
    Returns (..., M) [m]; negative means overlap.
    """
    return np.linalg.norm(q[..., None, :] - centers, axis=-1) - radii - robot_radius


def goal_power(rho_g, power, cap):
    """The Ge & Cui factor ``min(rho_g, cap)^power``, shaped like rho_g.

    It vanishes at the goal (GNRON) and, capped, stops growing with the distance to a far
    goal (docs/deviations.md, item 1). ``power = 0`` gives 1: the classic (Khatib) field.
    """
    r = np.minimum(rho_g, cap)
    return np.ones_like(r) if power == 0 else r ** power


def goal_factor(rho_g, power, cap):
    """(:func:`goal_power`, its derivative in rho_g), both shaped like rho_g."""
    factor = goal_power(rho_g, power, cap)
    if power == 0:
        return factor, np.zeros_like(factor)
    deriv = np.where(rho_g < cap, power * np.minimum(rho_g, cap) ** (power - 1), 0.0)
    return factor, deriv


def repulsive_from_clearance(rho, rho_g, eta, d0, power, cap):
    """Repulsive potential from clearances: ``1/2 eta (1/rho - 1/d0)^2 min(rho_g, cap)^n``.

    rho: clearances already floored at rho_min [m], any shape (e.g. (..., M) or
    (M, N, K)); rho_g: distance to the goal [m] and d0 [m], both broadcastable to rho.
    Returns rho's shape, 0 outside d0.
    """
    gap = influence_gap(rho, d0)
    return (0.5 * eta) * (gap * gap) * goal_power(rho_g, power, cap)


def influence_gap(rho, d0, out=None):
    """``max(1/rho - 1/d0, 0)``: 0 exactly where the clearance rho [m] reaches d0 [m].

    rho and d0 broadcast; ``out`` (e.g. rho itself, or d0) receives the result in place.
    """
    inv_d0 = np.reciprocal(d0)
    gap = np.reciprocal(rho, out=out)
    gap -= inv_d0
    return np.maximum(gap, 0.0, out=gap)


def repulsive_potential(q, centers, radii, robot_radius, goal, eta, d0, power=2.0,
                        cap=np.inf, rho_min=1e-3):
    """Per-obstacle repulsive potential (eq. 4 as docs/method.md reads it).

    ``U = 1/2 eta (1/rho - 1/d0)^2 min(rho_g, cap)^power`` inside d0, else 0, with
    ``rho`` the clearance floored at ``rho_min``.
    q: (..., 2); centers: (..., M, 2); radii: (M,); d0: broadcastable to (..., M) [m].
    Returns (..., M).
    """
    rho = np.maximum(clearance(q, centers, radii, robot_radius), rho_min)
    rho_g = np.linalg.norm(q - goal, axis=-1)[..., None]
    return repulsive_from_clearance(rho, rho_g, eta, d0, power, cap)


def repulsive_force(q, centers, radii, robot_radius, goal, eta, d0, power=2.0,
                    cap=np.inf, rho_min=1e-3):
    """-grad of :func:`repulsive_potential` per obstacle (eq. 5-7). Returns (..., M, 2).

    See :func:`repulsive_force_from_clearance`; here the clearance is to discs and its
    gradient the unit vector from the obstacle centre to q.
    """
    diff = q[..., None, :] - centers                                # (..., M, 2)
    dist = np.linalg.norm(diff, axis=-1)                            # (..., M)
    normal = diff / np.maximum(dist, 1e-12)[..., None]
    return repulsive_force_from_clearance(dist - radii - robot_radius, normal, goal - q, eta,
                                          d0, power, cap, rho_min)


def repulsive_force_from_clearance(raw, normal, to_goal, eta, d0, power=2.0, cap=np.inf,
                                   rho_min=1e-3):
    """-grad of the repulsive potential of eq. 4, from clearances raw (..., M) [m], their
    gradients ``normal`` (..., M, 2) (unit, pointing away from the obstacle) and the vector
    to the goal ``to_goal`` (..., 2) [m]. Returns (..., M, 2).

    F1 (away from the obstacle) = eta (1/rho - 1/d0) f(rho_g) / rho^2 along the normal;
    F2 (towards the goal) = 1/2 eta (1/rho - 1/d0)^2 f'(rho_g) along n_goal, where
    f'(rho_g) = power rho_g^(power-1) below the cap. Where the clearance is floored at
    rho_min the potential is flat in rho, so F1 is zero there.
    """
    rho = np.maximum(raw, rho_min)
    gap = influence_gap(rho, d0)
    rho_g = np.linalg.norm(to_goal, axis=-1, keepdims=True)         # (..., 1)
    fac, dfac = goal_factor(rho_g, power, cap)
    f1 = np.where(raw < rho_min, 0.0, eta * gap * fac / rho ** 2)
    n_goal = to_goal / np.maximum(rho_g, 1e-12)
    f2 = 0.5 * eta * gap ** 2 * dfac
    return f1[..., None] * normal + f2[..., None] * n_goal[..., None, :]
