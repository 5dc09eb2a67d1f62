"""Passive safety: publish only commands from which the robot has a way to avoid what it
can foresee (Bouraine, Fraichard & Salhi 2012: if a collision happens, the robot is at
rest), braking or, for the chosen command, the rollout it was chosen for.

The chosen command passes when following its own rollout keeps the safety margin from
every obstacle's predicted disc (for one robot; in a fleet the peers may stop whatever
they said): a way out as braking is, and in crossing traffic the one that works (braking
there stops the robot in the walkers' way, to be walked into at rest). Otherwise a
command passes when the braking manoeuvre from it (the command held for one period,
then both components ramped to zero at the acceleration limits) keeps ``braking_margin``
of clearance from every obstacle's predicted disc (grown by its uncertainty, as the
barrier's) and from the map's walls, at every rollout step on which the robot still
moves and its clearance shrinks (so a robot already within the margin, of a track's
grown disc say, may still back or turn away). A disc turning in place covers no new
ground, so once v is 0 the check ends.
Peers of a fleet are checked where their intents put them, whatever the priority rule has
the objective assume of them (core.pilot.intents), and standing where they are. The check sits
after the optimiser, as Nav2's collision monitor sits after its controller: when the
chosen command fails, the best-scoring one whose braking passes and comes to rest out of
every foreseen walker's way is taken, else the hardest braking, or, where braking cannot
avoid what it foresees, the command whose rollout keeps the most clearance. A robot at
rest beside which a walker is to pass close, but by its best-guessed path clear, stays at
rest rather than set off on a rollout that does not keep the safety margin.
"""
from dataclasses import replace

import numpy as np

from ..base.kinematics import braking_sequences, ramp
from ..base.types import concat_tracks
from .costs import Batch, soonest_strike, struck_at_rest

CANDIDATES = 32
"""Best-scoring distinct commands checked when the chosen one fails."""
AT_REST = 1e-6
"""Linear speed [m/s] below which a command keeps the robot at rest."""


def safety_problem(problem):
    """``problem`` as the braking check sees it: every obstacle where it is best guessed to
    go, not where a fleet's rule has the objective assume it, and each robot of the fleet
    also standing where it is now (it may stop whatever its intent said: two robots each
    trusting the other's plan to clear the way drove into each other)."""
    tracks = problem.tracks
    if tracks.peer is not None and tracks.peer.any():
        tracks = concat_tracks([tracks, tracks.standing(tracks.peer)])
    elif tracks.assumed is None or not _guess_within_reach(problem):
        return problem
    return replace(problem, tracks=tracks, safety=True)


def _guess_within_reach(problem):
    """Whether any track guessed elsewhere than the objective assumes it (Tracks.path
    against Tracks.assumed) could come, on either, within braking reach: within
    ``braking_margin`` of the farthest the robot can get before any braking of the check
    stops it (the fastest command held for the first step, then braked at ``acc_v``),
    its disc grown as the check grows it by then. Beyond that reach the guess cannot
    change whether any braking passes, and the check treats the tick as one without such
    tracks (a chosen rollout that keeps its margin is followed unchecked)."""
    cfg, tracks = problem.cfg, problem.tracks
    differs = np.any(tracks.path != tracks.assumed, axis=(1, 2))
    if not differs.any():
        return False
    lim = cfg.limits
    speed = max(lim.v_max, -lim.v_min)
    stop = problem.times[0] + speed / lim.acc_v          # [s]; unbounded: the first step
    travel = speed * min(stop, problem.times[-1])
    t = problem.times[problem.times <= stop + 1e-9]
    t = np.concatenate([[0.0], t])                                           # (S,)
    centres = np.concatenate([tracks.predicted(t), tracks.predicted(t, assumed=True)])
    reach = np.hypot(*(centres - problem.pose[:2]).transpose(2, 0, 1)).min(axis=0)  # (M,)
    grown = tracks.inflated_radii(t[-1:], cfg.track_uncertainty_gain)[0]           # (M,)
    return bool(np.any(differs & (reach - grown <= travel + cfg.robot_radius
                                  + cfg.braking_margin)))


def passes(problem, commands):
    """(C,) True where braking from each of (C, 2) ``commands`` keeps the margin, with the
    braking rollouts' Batch (for their poses)."""
    return _braking(problem if problem.safety else safety_problem(problem), commands)


def _braking(problem, commands):
    """:func:`passes` on ``problem`` as :func:`safety_problem` already gave it (safe_command
    makes it once a tick: asking again whether a guess is within reach repeats the work)."""
    cfg = problem.cfg
    seq = braking_sequences(commands, cfg.limits, problem.times)
    batch = Batch(problem, np.zeros((0, 2)), seq)
    clear = batch.min_clearance                                          # (C, K)
    before = np.concatenate([np.full((len(clear), 1), problem.start_clearance),
                             clear[:, :-1]], axis=1)
    bad = (np.abs(seq[..., 0]) > 0.0) & (clear < cfg.braking_margin) & (clear < before)
    return ~bad.any(axis=1), batch


def holds_at_rest(problem, command, clearance):
    """Whether the robot, at rest (the command in force, ``problem.command``, has no linear
    speed), is to stay so rather than set off with ``command`` (2,) on a rollout whose least
    clearance ``clearance`` [m] is below ``safety_margin`` (``hold_at_rest``): a moving
    obstacle's predicted path (its mean: constant velocity, its disc not grown by its
    uncertainty) passes within ``safety_margin`` of the robot standing where it is, within
    the evasion window of a rollout that ends at rest (the horizon, ``evasion_horizon``
    and ``evasion_restart_time``), yet overlaps it by no more than
    ``hold_at_rest_overlap`` [m]. A walker passing a stopped robot 2 cm clear, its disc
    grown over the window covering the robot and every way out, scored standing as
    struck; the robot set off on a rollout into the grown disc that the next ticks could
    not follow through (a pillar beyond), braked, and came to rest 1 cm inside the
    walker's lane, to be walked into (``fig7_complex`` through a laser)."""
    cfg = problem.cfg
    if not cfg.hold_at_rest or abs(problem.command[0]) >= AT_REST \
            or abs(command[0]) < AT_REST or clearance >= cfg.safety_margin \
            or not len(problem.tracks):
        return False
    here, now = problem.pose[None, :2], np.zeros(1)
    window = problem.times[-1] + cfg.evasion_horizon + cfg.evasion_restart_time
    near = soonest_strike(problem, here, now, 0.0, cfg.robot_radius + cfg.safety_margin)
    into = soonest_strike(problem, here, now, 0.0,
                          cfg.robot_radius - cfg.hold_at_rest_overlap)
    return bool(near[0] < window <= into[0])


def safe_command(problem, published, scores, chosen, period, plan_clearance):
    """The command to publish: the chosen one if its rollout keeps the safety margin
    (``plan_clearance`` (N,) [m], each rollout's least clearance; among the robots of a
    fleet, which may stop whatever their intents said, braking must pass) or braking from
    it passes -- unless the robot is to stay at rest (:func:`holds_at_rest`): then the
    best-scoring of the candidates that keep it at rest -- else the best-scoring of
    ``published`` (N, 2) (each candidate's first command as it would be published) by
    ``scores`` (N,) from which braking is safe: it passes and leaves the robot where no
    obstacle it can foresee strikes it at rest (:func:`struck_at_rest`; a slower command
    that only stops the robot in a walker's way to be walked into is no way out), else the
    hardest braking from the command in force over ``period`` [s] if that is safe -- unless
    no braking is: then the chosen is kept if its rollout keeps the safety margin (a
    fleet's; committed), as braking would only choose who moves at contact, else the
    candidate whose rollout keeps the most clearance if that rollout touches no grown disc
    and keeps more clearance than braking does (evaded: a walker coming down on the robot's
    path is crossed ahead of or turned from, not waited for in its way; a rollout that
    would touch is not taken at speed), else the best-scoring that passes, else the hardest
    braking.
    Returns (command (2,), index into published or -1 for the braking, the braking's
    rollout poses (K, 3) when it is -1 else None, info)."""
    cfg = problem.cfg
    if holds_at_rest(problem, published[chosen], plan_clearance[chosen]):
        rest = np.flatnonzero(np.abs(published[:, 0]) < AT_REST)
        if rest.size:
            j = int(rest[np.argmin(scores[rest])])
            return published[j], j, None, dict(braking='held')
    check = safety_problem(problem)                      # once for the checks below
    if check is problem and plan_clearance[chosen] >= cfg.safety_margin:
        return published[chosen], chosen, None, dict(braking='clear')
    if _braking(check, published[chosen][None])[0][0]:
        return published[chosen], chosen, None, dict(braking='kept')
    order = np.argsort(scores, kind='stable')
    order = order[order != chosen]
    _, first = np.unique(np.round(published[order], 6), axis=0, return_index=True)
    picked = np.concatenate([[chosen], order[np.sort(first)][:CANDIDATES - 1]])
    stop = cfg.limits.clamp(ramp(problem.command, np.zeros(2), cfg.limits,
                                 [period])[0])
    ok, batch = _braking(check, np.vstack([published[picked], stop]))
    ends = batch.poses[:, -1, :2]                       # where each braking comes to rest
    safe = ok & (struck_at_rest(problem, ends, np.full(len(ends), problem.times[-1])) == 0)
    if not safe.any():                       # braking cannot avoid what it foresees
        if plan_clearance[chosen] >= cfg.safety_margin:
            return published[chosen], chosen, None, dict(braking='committed',
                                                         braking_rejected=len(picked))
        widest = int(np.argmax(plan_clearance))
        if plan_clearance[widest] > max(0.0, batch.min_clearance[-1].min()):
            return published[widest], widest, None, dict(braking='evaded',
                                                         braking_rejected=len(picked))
    hits = np.flatnonzero(safe[:-1] if safe.any() else ok[:-1])
    if hits.size:
        j = int(picked[hits[0]])
        return published[j], j, None, dict(braking='replaced',
                                           braking_rejected=int(hits[0]))
    return stop, -1, batch.poses[-1], dict(braking='brake', braking_rejected=len(picked))
