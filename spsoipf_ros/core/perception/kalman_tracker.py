"""Multi-target tracking of circle measurements: a constant-velocity Kalman filter per
track, held in arrays, measurements assigned by ``scipy.optimize.linear_sum_assignment``.

State per track: (x, y, vx, vy) [m, m/s] and its 4 x 4 covariance, under white
acceleration ``accel_noise`` [m^2/s^3]; a measurement is a circle's centre with noise
``measurement_noise`` [m] per axis. Per scan (:meth:`KalmanTracker.update`): predict the moving
tracks to the stamp, assign within a chi-square gate and ``gate_distance`` [m] (then by
distance within ``manoeuvre_gate``), update, start tentative tracks from what is left,
confirm after ``confirm_hits``, coast unseen tracks up to ``timeout`` (``hidden_timeout``
where the laser could not see them), keep lost ones to take a measurement left over,
drop duplicates. Each track is moving, standing or unknown by the evidence of its hits
(a log-likelihood ratio against a standing model, and a settle rule), not by the
filter's velocity. Why each rule is as it is: docs/perception.md, "What happens to a
scan", steps 4 and 5.
"""
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from ..base.compiled import jit
from ..base.types import PATH_DT, Tracks
from .kalman_filter import correct, innovations, mahalanobis, predict

CHI2_GATE = 13.8
"""Squared Mahalanobis distance of the gate: 99.9 % of a 2-D Gaussian."""
BIG = 1e9


_COLUMNS = {                      # per track: (shape of its entry, dtype)
    'ids': ((), int),
    'x': ((4,), float),                     # state at ``stamp``
    'P': ((4, 4), float),
    'radius': ((), float),
    'stamp': ((), float),                   # time [s] the state is for
    'seen': ((), float),                    # last hit [s]
    'hits': ((), int),
    'misses': ((), int),                    # scans in a row without a hit
    'since': ((), float),                   # standing still since [s]; NaN: not standing
    'evidence': ((), float),                # log-likelihood ratio, moving : standing
    'xs': ((2,), float),                    # standing model: position [m] and its
    'Ps': ((), float),                      # variance per axis [m^2] at ``seen``
    'x_seen': ((4,), float),                # state and covariance after the last hit
    'P_seen': ((4, 4), float),
    'anchor': ((2,), float),                # where it has kept within settle_radius [m]
    'anchored': ((), float),                # since [s]
    'evident': ((), float),                 # last scan [s] with evidence of motion
    'evident_from': ((), float),            # first scan [s] of that run (inf: none yet)
}


@dataclass(frozen=True)
class TrackerConfig:
    """Noise: ``measurement_noise`` of a centre and ``partial_noise`` of a partly hidden
    object's centre [m] per axis, ``accel_noise`` the white acceleration [m^2/s^3],
    ``initial_speed`` a new track's velocity spread per axis [m/s]. Assignment: within
    the chi-square gate and ``gate_distance`` [m], then ``manoeuvre_gate`` [m] by distance.
    Life: confirmed after ``confirm_hits``; tentative dropped after ``tentative_misses``
    scans unseen, confirmed after ``timeout`` [s] unseen (``hidden_timeout`` [s] where the
    laser could not see it); lost once its position spreads past ``max_position_std`` [m].
    Radius: low-pass factor in (0, 1] as it shrinks (``radius_smoothing``) and grows
    (``radius_rise``). Motion: the standing model's drift ``standing_drift`` [m^2/s]; the
    log-likelihood ratio, moving to standing, each scan's clipped to [-1, 1] and summed
    with ``evidence_memory`` per scan, makes a track moving above ``moving_evidence``,
    held so after its run above for that run's length, at most ``release_time`` [s],
    unless it falls to ``moving_release``; standing below minus ``standing_evidence``. A
    track kept within ``settle_radius`` [m] of one point for ``settle_time`` [s] stands.
    Two tracks inside each other are one object unless they pass each other, their
    velocities more than ``passing_speed`` [m/s] apart."""

    measurement_noise: float = 0.05
    partial_noise: float = 0.3
    accel_noise: float = 0.5
    hidden_timeout: float = 3.0
    max_position_std: float = 0.5
    initial_speed: float = 1.0
    gate_distance: float = 1.0
    manoeuvre_gate: float = 0.5
    confirm_hits: int = 3
    tentative_misses: int = 2
    timeout: float = 1.0
    radius_smoothing: float = 0.2
    radius_rise: float = 0.7
    standing_drift: float = 0.001
    evidence_memory: float = 0.8
    moving_evidence: float = 3.0
    moving_release: float = 0.0
    release_time: float = 1.0
    standing_evidence: float = 2.5
    passing_speed: float = 0.3
    settle_radius: float = 0.2
    settle_time: float = 3.0


@jit
def duplicates(x, radius, moving, astir, velocity_std, hits, ids, passing_speed):
    """(T,) bool: the tracks (states ``x`` (T, 4), ``radius`` (T,) [m], ``moving`` and
    ``astir`` (T,) bool, ``velocity_std`` (T,) [m/s] per axis, ``hits`` and ``ids`` (T,)
    int) whose centre lies inside the disc of another with more hits (or as many and an
    older id), unless the two pass each other: both astir, one moving at least, with
    velocities more than ``passing_speed`` [m/s] apart and, unless both move, apart by
    more than their spreads (the squared difference above the sum of the variances)."""
    n = len(ids)
    out = np.zeros(n, np.bool_)
    for i in range(n):
        for j in range(n):
            if hits[j] < hits[i] or (hits[j] == hits[i] and not ids[j] < ids[i]):
                continue
            dx, dy = x[i, 0] - x[j, 0], x[i, 1] - x[j, 1]
            if not np.sqrt(dx * dx + dy * dy) < max(radius[i], radius[j]):
                continue
            du, dv = x[i, 2] - x[j, 2], x[i, 3] - x[j, 3]
            apart = du * du + dv * dv
            known = moving[i] and moving[j] or (
                apart > velocity_std[i] ** 2 + velocity_std[j] ** 2)
            if (moving[i] or moving[j]) and astir[i] and astir[j] \
                    and np.sqrt(apart) > passing_speed and known:
                continue
            out[i] = True
            break
    return out


class KalmanTracker:
    """Tracks with stable integer ids (``ids``, counted from 0), confirmed or tentative."""

    def __init__(self, cfg=TrackerConfig()):
        self.cfg = cfg
        self.next_id = 0
        self.clear()

    def clear(self):
        for name, (shape, dtype) in _COLUMNS.items():
            setattr(self, name, np.zeros((0, *shape), dtype))
        self.last_scan = None

    def __len__(self):
        return len(self.ids)

    @property
    def confirmed(self):
        """(T,) bool."""
        return self.hits >= self.cfg.confirm_hits

    def _keep(self, keep):
        for name in _COLUMNS:
            setattr(self, name, getattr(self, name)[keep])

    def _predicted(self, t):
        """State and covariance of every track predicted to time t [s]: ((T, 4), (T, 4, 4))."""
        return predict(self.x, self.P, np.maximum(t - self.stamp, 0.0), self.cfg.accel_noise)

    def update(self, t, centers, radii, in_view=None, partial=None):
        """Take one scan's circle measurements (``centers`` (C, 2) [m], ``radii`` (C,)
        [m]) at time t [s]; ``in_view`` (points (T, 2), radii (T,) -> (T,) bool) tells
        which predicted tracks the scan could see (None: all); ``partial`` (C,) bool, the
        measurements of objects partly hidden, whose centres are trusted less
        (``partial_noise``) and whose radii are not taken. A scan older than the last
        one (a clock reset) starts afresh. Returns the id of the track each measurement
        went to: (C,) int."""
        cfg = self.cfg
        if self.last_scan is not None and t < self.last_scan:
            self.clear()
        previous, self.last_scan = self.last_scan, t
        centers = np.asarray(centers, dtype=float).reshape(-1, 2)
        radii = np.asarray(radii, dtype=float).reshape(-1)
        x, P = self._predicted(t)
        self.x, self.P, self.stamp = x, P, np.full(len(x), float(t))
        lost = self._spread_out(P)
        seeable = np.ones(len(x), bool) if in_view is None else in_view(x[:, :2],
                                                                         self.radius)
        r2 = cfg.measurement_noise ** 2
        partial = np.zeros(len(centers), bool) if partial is None else np.asarray(partial)
        noise = np.where(partial, cfg.partial_noise, cfg.measurement_noise) ** 2     # (C,)
        assigned = np.full(len(centers), -1)
        if len(x) and len(centers):
            d, dist, m2 = innovations(x, P, centers, noise)          # (T, C, 2), (T, C) x 2
            gated = (m2 <= CHI2_GATE) & (dist <= cfg.gate_distance)
            memory = gated & lost[:, None]                    # lost tracks: re-identified
            afar = ~np.isnan(self.since)[:, None] & (dist > self.radius[:, None]) \
                | lost[:, None]                         # standing: only within its disc
            gated &= ~afar
            merged = gated[self.moving()].sum(axis=0) >= 2        # (C,) two walkers as one
            if merged.any():
                partial = partial | merged
                noise = np.where(partial, cfg.partial_noise, cfg.measurement_noise) ** 2
                m2 = mahalanobis(P, noise, d)
            cost = np.where(gated, m2, BIG)
            rows, cols = linear_sum_assignment(cost)
            ok = gated[rows, cols]
            rows, cols = rows[ok], cols[ok]
            turned = self._pair_left(rows, cols, np.where(afar, np.inf, dist),
                                     cfg.manoeuvre_gate)
            if len(turned[0]):                  # a fresh velocity for the turned ones
                P[turned[0], 2:, 2:] += cfg.initial_speed ** 2 * np.eye(2)
                m2 = mahalanobis(P, noise, d)
                rows, cols = np.append(rows, turned[0]), np.append(cols, turned[1])
            memory[:, self._inside(centers, ~lost)] = False     # pieces of tracked things
            found = self._pair_left(rows, cols, np.where(memory, dist, np.inf),
                                    cfg.gate_distance)
            rows, cols = np.append(rows, found[0]), np.append(cols, found[1])
            assigned[cols] = rows
            self._weigh(rows, cols, centers, noise, m2, correct(x, P, rows, cols, d, noise), t)
            a = np.where(partial[cols], 0.0, np.where(
                radii[cols] > self.radius[rows], cfg.radius_rise, cfg.radius_smoothing))
            self.radius[rows] = a * radii[cols] + (1 - a) * self.radius[rows]
            self.hits[rows] += 1
            self.seen[rows] = t
            self.x_seen[rows], self.P_seen[rows] = x[rows], self.P[rows]
        hit = np.zeros(len(x), bool)
        hit[assigned[assigned >= 0]] = True
        self.misses = np.where(hit, 0, self.misses + 1)
        strayed = np.hypot(*(x[:, :2] - self.anchor).T) > cfg.settle_radius
        self.anchor[strayed], self.anchored[strayed] = x[strayed, :2], t
        settled = t - self.anchored >= cfg.settle_time
        standing = hit & self.confirmed & ((self.evidence < -cfg.standing_evidence) | settled)
        self.since = np.where(hit & (self.evidence > 0) & ~settled, np.nan, np.where(
            standing & np.isnan(self.since), t, self.since))
        lost &= ~hit
        keep = np.where(self.confirmed, t - self.seen <= np.where(
            seeable & ~lost, cfg.timeout, cfg.hidden_timeout),
            self.misses < cfg.tentative_misses)
        keep &= ~self._duplicates(lost)
        evident = self._evident()
        self.evident_from = np.where(evident & ~(self.evident == previous), t,
                                     self.evident_from)
        self.evident = np.where(evident, t, self.evident)
        index = np.append(np.where(keep, np.cumsum(keep) - 1, -2), -1)   # old -> new row
        out = index[assigned]       # -1: unassigned; -2: its track dropped (a duplicate)
        self._keep(keep)
        left = np.flatnonzero(out == -1)
        new = left[~self._inside(centers[left], ~lost[keep])]  # a piece is no new thing
        if len(new):
            n = len(new)
            ids = np.arange(self.next_id, self.next_id + n)
            self.next_id += n
            P0 = np.zeros((n, 4, 4))
            P0[:, 0, 0] = P0[:, 1, 1] = r2
            P0[:, 2, 2] = P0[:, 3, 3] = cfg.initial_speed ** 2
            fields = dict(ids=ids, x=np.column_stack([centers[new], np.zeros((n, 2))]), P=P0,
                          radius=radii[new], stamp=np.full(n, float(t)),
                          seen=np.full(n, float(t)),
                          hits=np.ones(n, int), misses=np.zeros(n, int),
                          since=np.full(n, np.nan), evidence=np.zeros(n))
            fields.update(x_seen=fields['x'], P_seen=P0, xs=centers[new], Ps=noise[new],
                          anchor=centers[new], anchored=np.full(n, float(t)),
                          evident=np.full(n, -np.inf), evident_from=np.full(n, np.inf))
            for name, value in fields.items():
                setattr(self, name, np.concatenate([getattr(self, name), value]))
            out[new] = np.arange(len(self.ids) - n, len(self.ids))
        return np.where(out >= 0, self.ids[np.maximum(out, 0)], -1) if len(self.ids) \
            else np.full(len(out), -1)

    def _duplicates(self, lost):
        """(T,) bool: tracks whose centre lies inside another track's disc that has more
        hits (ties: the younger id goes), but for two passing each other (see
        :func:`duplicates`); the ``lost`` (T,) bool count no hits (one drifting onto a
        track drops none)."""
        return duplicates(self.x, self.radius, self.moving(), self._astir(),
                          self._velocity_std(self.P), np.where(lost, -1, self.hits),
                          self.ids, self.cfg.passing_speed)

    def _inside(self, centers, among):
        """(C,) bool: which ``centers`` (C, 2) [m] lie inside the disc of one of the tracks
        ``among`` (T,) bool."""
        x, radius = self.x[among, :2], self.radius[among]
        if not len(centers) or not len(x):
            return np.zeros(len(centers), bool)
        gap = np.hypot(*(centers[:, None] - x[None]).transpose(2, 0, 1))
        return (gap < radius[None]).any(axis=1)

    def drop(self, which):
        """Drop the tracks where ``which`` (T,) bool holds."""
        if np.any(which):
            self._keep(~np.asarray(which, bool))

    def expire(self, now):
        """Drop tracks not seen within ``hidden_timeout`` of now [s] (scans drop those
        they should have seen sooner); returns how many."""
        stale = np.abs(now - self.seen) > self.cfg.hidden_timeout
        self.drop(stale)
        return int(stale.sum())

    def standing(self, now, still_for):
        """(T',) True for the tracks standing still at ``now`` [s] for ``still_for`` [s] or
        more, in the order of :meth:`tracks`."""
        return (now - self.since >= still_for)[self._given(now)]

    def tracks(self, now, still_for=None, confirmed_only=False):
        """Tracks predicted to now [s] (core.base.types.Tracks): centres and velocities of the
        filter, their standard deviations from its covariance there (grown by the time
        since each was last seen) for a confirmed track that has moved; zero with no
        spread for a track standing still; unobserved (eq. 8's unknown speed) for one
        that has done neither yet. With
        ``still_for`` [s], only those standing still at least that long."""
        rows = np.ones(len(self.ids), bool)
        if still_for is not None:
            rows &= now - self.since >= still_for
        if confirmed_only:
            rows &= self.confirmed
        return self._tracks(now, rows)

    @staticmethod
    def _pair_left(rows, cols, distances, gate):
        """A later pass of the assignment: tracks and measurements left unmatched (``rows``,
        ``cols`` matched; ``distances`` (T, C) [m] of the innovations, inf where not to
        pair) paired by least distance within ``gate`` [m]: a walker turning round, which
        a constant-velocity prediction overshoots (``manoeuvre_gate``), or a lost track
        found again. -> (track rows, measurement cols)."""
        free_t, free_c = np.ones(distances.shape[0], bool), np.ones(distances.shape[1], bool)
        free_t[rows] = free_c[cols] = False
        free_t, free_c = np.flatnonzero(free_t), np.flatnonzero(free_c)
        dist = distances[free_t][:, free_c]
        if not (dist <= gate).any():
            return np.zeros(0, int), np.zeros(0, int)
        r, c = linear_sum_assignment(np.where(dist <= gate, dist, BIG))
        ok = dist[r, c] <= gate
        return free_t[r[ok]], free_c[c[ok]]

    def _weigh(self, rows, cols, centers, noise, m2, logdet, t):
        """Weigh the assigned measurements (tracks ``rows``, measurements ``cols``) under
        the constant-velocity filter (squared Mahalanobis distances ``m2`` (T, C), the log
        determinants ``logdet`` (A,) of the pairs' innovation covariances) against a
        standing model (the position alone, drifting by ``standing_drift`` [m^2/s]), and
        update the standing model. The centres of partial views (noise above
        ``measurement_noise``) leave the evidence as it was: both models explain a centre
        trusted to ``partial_noise`` about as well."""
        cfg = self.cfg
        moving = -0.5 * m2[rows, cols] - 0.5 * logdet
        var = self.Ps[rows] + cfg.standing_drift * np.maximum(t - self.seen[rows], 0)
        ds = centers[cols] - self.xs[rows]
        ss = var + noise[cols]
        standing = -0.5 * np.einsum('ai,ai->a', ds, ds) / ss - np.log(ss)
        ratio = np.clip(moving - standing, -1.0, 1.0)
        whole = noise[cols] <= cfg.measurement_noise ** 2          # not a partial view
        self.evidence[rows] = np.where(
            whole, cfg.evidence_memory * self.evidence[rows] + ratio, self.evidence[rows])
        gain = var / ss
        self.xs[rows] += gain[:, None] * ds
        self.Ps[rows] = (1 - gain) * var

    def moving(self):
        """(T,) bool: confirmed tracks whose motion the constant-velocity model explains
        better than standing (log-likelihood ratio above ``moving_evidence``, or above
        ``moving_release`` since the last scan it was above for no longer than its run of
        scans above lasted, nor than ``release_time``) and that do not stand still now."""
        cfg = self.cfg
        recent = (self.last_scan if self.last_scan is not None else 0.0) - self.evident \
            <= np.minimum(cfg.release_time, self.evident - self.evident_from)
        held = self._astir() & recent & (self.evidence > cfg.moving_release)
        return self._evident() | held

    def _astir(self):
        """(T,) bool: confirmed tracks not standing still: moving, or not yet known to."""
        return self.confirmed & np.isnan(self.since)

    def _evident(self):
        """(T,) bool: confirmed tracks, not standing still, whose log-likelihood ratio is
        above ``moving_evidence`` at this scan."""
        return self._astir() & (self.evidence > self.cfg.moving_evidence)

    def moving_ids(self, ids):
        """(N,) bool: which of ``ids`` (N,) int are tracks that move (:meth:`moving`); ids
        of no track (-1, or dropped) are not. Ids are kept in increasing order."""
        ids = np.asarray(ids)
        row = np.minimum(np.searchsorted(self.ids, ids), max(len(self.ids) - 1, 0))
        if not len(self.ids):
            return np.zeros(len(ids), bool)
        return (self.ids[row] == ids) & self.moving()[row]

    def _position_std(self, P):
        """(T,) per-axis position standard deviation [m] of covariances (T, 4, 4)."""
        return np.sqrt(np.maximum((P[:, 0, 0] + P[:, 1, 1]) / 2, 0.0))

    def _velocity_std(self, P):
        """(T,) per-axis velocity standard deviation [m/s] of covariances (T, 4, 4)."""
        return np.sqrt(np.maximum((P[:, 2, 2] + P[:, 3, 3]) / 2, 0.0))

    def _spread_out(self, P):
        """(T,) bool: the lost tracks, moving ones whose predicted covariances ``P`` (T, 4,
        4) spread beyond ``max_position_std`` (coasted too long to say where they are)."""
        return self.moving() & (self._position_std(P) > self.cfg.max_position_std)

    def _given(self, now):
        """(T,) bool: the tracks given out at now [s], all but the lost (as :meth:`tracks`
        leaves them out, from the prediction it makes anyway)."""
        moving = self.moving()
        if not moving.any():                          # none to predict (static scenes)
            return ~moving
        return ~self._spread_out(self._predicted(now)[1])

    def _tracks(self, now, rows):
        moving = self.moving()
        undecided = self.confirmed & ~moving & np.isnan(self.since)
        if moving.any() or undecided.any():
            guess, P = self._predicted(now)
            rows = rows & ~self._spread_out(P)                          # the lost left out
            x = np.where(moving[:, None], guess, self.x_seen)[rows]   # the others as seen
            P = np.where(moving[:, None, None], P, self.P_seen)[rows]
        else:
            x, P = self.x_seen[rows], self.P_seen[rows]
        pos_std = self._position_std(P)
        vel_std = self._velocity_std(P)
        moving = moving[rows]
        observed = moving | ~np.isnan(self.since[rows])
        tracks = Tracks.trusted(x[:, :2], self.radius[rows],
                                np.where(moving[:, None], x[:, 2:], 0.0), observed, pos_std,
                                np.where(moving, vel_std, 0.0),
                                np.fmax(now - self.since[rows], 0.0))   # NaN: moving, 0
        undecided = undecided[rows]
        return self._guessed(tracks, guess[rows], undecided) if undecided.any() else tracks

    @staticmethod
    def _guessed(tracks, state, undecided):
        """``tracks`` (M of them) with the filter's constant-velocity guess, ``state``
        (M, 4) predicted to now, for the ``undecided`` (M,) bool ones (confirmed, their
        motion not yet evident) as the path the braking check takes (Tracks.path), while
        the objective assumes them standing where they were seen (Tracks.assumed), with
        eq. 8's unknown speed: a walker just come out from behind another, taken as
        standing by the check too, was driven into."""
        assumed = tracks.constant_velocity_path(2)                        # (M, 2, 2)
        path = assumed.copy()
        guess = state[undecided]
        path[undecided] = np.stack([guess[:, :2], guess[:, :2] + guess[:, 2:] * PATH_DT],
                                   axis=1)
        return Tracks.trusted(tracks.centers, tracks.radii, tracks.velocities,
                              tracks.observed, tracks.position_std, tracks.velocity_std,
                              tracks.still_for, path=path, assumed=assumed)

    def track_ids(self, now, confirmed_only=False):
        """(T',) ids in the order :meth:`tracks` gives them at now [s] (without
        ``still_for``)."""
        return self.ids[self._given(now) & (self.confirmed if confirmed_only else True)]
