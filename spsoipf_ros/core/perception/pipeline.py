"""From laser scans to what the planner needs: moving and standing circles as tracks, and
the rest of the returns as a rolling occupancy grid (the walls), shared by the planner node
and the pure closed loop.

Per scan, with the robot's pose at the scan's stamp: returns into the odometry frame ->
groups (core.perception.segmentation) -> circle measurements, except groups lying on cells the grid
already holds as certainly occupied (a wall seen in pieces past a walker is still a wall) ->
constant-velocity Kalman tracks (core.perception.kalman_tracker), less those whose centre lies in
the walls (a piece of wall that came and went past walkers, tracked as a circle) -> every
beam's free space, and the returns of wide groups (structure), into the grid
(core.perception.local_map). Circles whose track does not move, and the small groups too few to
fit, mark the grid's second layer (which never makes a wall of what later walks off), circles
that move never do; a track that stands still, held by the grid at the shape seen, is
neither one of the planner's obstacle tracks nor a disc of its static world any more
(:meth:`Perception.seen`); without the grid it joins the static world as a disc, as
MarkerArray tracks do.
"""
import numpy as np

from ..base.types import NO_TRACKS, concat_tracks
from .kalman_tracker import KalmanTracker, TrackerConfig
from .laser import LaserPose, LaserSpec
from .local_map import LocalMap, LocalMapConfig
from .segmentation import SegmentationConfig, circles


def in_view(scan, origin, centers, radii):
    """(M,) bool: which discs (centers (M, 2), radii (M,) [m]) the ``scan``, taken from
    the laser's world pose ``origin`` (x, y, yaw), would have seen: within its angles and
    range, and not behind a nearer return on the beam towards their centre."""
    rel = np.asarray(centers, dtype=float).reshape(-1, 2) - np.asarray(origin[:2])
    dist = np.hypot(rel[:, 0], rel[:, 1])
    bearing = (np.arctan2(rel[:, 1], rel[:, 0]) - origin[2] - scan.angle_min) % (2 * np.pi)
    beam = np.rint(bearing / scan.angle_increment).astype(int)
    inside = beam < len(scan.ranges)
    near = dist - radii
    reading = np.where(inside, scan.ranges[np.minimum(beam, len(scan.ranges) - 1)], np.nan)
    with np.errstate(invalid='ignore'):
        unblocked = ~(reading < near - 0.1) & ~np.isnan(reading)     # inf: saw past it
    return inside & (near <= scan.range_max) & (near >= scan.range_min) & unblocked


class Perception:
    """What the laser shows: ``laser`` (core.perception.laser.LaserPose) where it sits on the
    robot, and the configurations of the segmentation, the tracker and the grid; without
    ``grid`` the returns that are no circle are left unused (a static map gives the
    walls)."""

    @classmethod
    def from_parameters(cls, v):
        """From the planner node's parameter values (a dict, see ros/parameters.py)."""
        return cls(LaserPose(v['laser_x'], v['laser_y'], v['laser_yaw']),
                   SegmentationConfig(range_noise=v['scan_range_noise'],
                                      max_diameter=v['max_circle_diameter'],
                                      max_radius=v['max_circle_diameter'] / 2,
                                      merge_distance=v['leg_merge_distance']),
                   TrackerConfig(measurement_noise=v['scan_measurement_noise'],
                                 accel_noise=v['scan_accel_noise'],
                                 confirm_hits=v['scan_confirm_hits'],
                                 settle_time=v['scan_settle_time'],
                                 timeout=v['track_timeout'],
                                 hidden_timeout=max(v['scan_hidden_timeout'],
                                                    v['track_timeout'])),
                   LocalMapConfig(size=v['local_map_size'],
                                  resolution=v['local_map_resolution']), v['local_map'])

    def __init__(self, laser=LaserPose(), segmentation=SegmentationConfig(),
                 tracker=TrackerConfig(), local_map=LocalMapConfig(), grid=True):
        self.laser = laser
        self.grid = grid                 # build the occupancy grid (else tracks only)
        self.segmentation = segmentation
        self.tracker = KalmanTracker(tracker)
        self.map = LocalMap(local_map)

    def clear(self):
        self.tracker.clear()
        self.map.clear()

    @classmethod
    def warm_up(cls):
        """Compile (or load from numba's cache) the kernels a scan calls (the
        segmentation's, the tracker's, the grid's free-space pass and distance transform)
        on two made-up scans of a disc before a wall, so that the first real scan does not
        wait for them."""
        spec = LaserSpec(beams=90, noise=0.0)
        p = cls(local_map=LocalMapConfig(size=4.0, resolution=0.1))
        wall = np.array([[1.5, -1.0, 1.6, 1.0]])
        for k in range(2):
            scan, _ = spec.read((0.0, 0.0, 0.0), np.array([[0.8, 0.1 * k]]),
                                np.array([0.2]), wall, None, 0.1 * k)
            p.process(scan, (0.0, 0.0, 0.0))
        p.walls()

    def process(self, scan, pose):
        """Take ``scan`` (core.perception.laser.Scan) seen with the robot at ``pose`` (x, y, yaw)
        at the scan's stamp; returns its circle measurements
        (core.perception.segmentation.Circles)."""
        origin = self.laser.in_world(*pose)
        points, beams = scan.points(origin)
        walls = self.map.certain()
        known = self.map.lookup(walls, points)
        circ = circles(points, beams, scan, np.asarray(origin[:2]), self.segmentation, known)
        ids = self.tracker.update(scan.stamp, circ.centers, circ.radii,
                                  lambda c, r: in_view(scan, origin, c, r), circ.occluded)
        self.tracker.drop(self.map.lookup(walls, self.tracker.x[:, :2]))     # in a wall
        ranges = np.where(scan.clear, np.inf, np.where(scan.returns, scan.ranges, 0.0))
        still = ~self.tracker.moving_ids(ids)              # (C,) circles not moving
        held = np.append(still, False)[circ.member]        # their returns (-1: none)
        loose = (circ.member < 0) & ~circ.wide           # returns too few to fit
        layers = []
        for which in (circ.wide, held | loose, (circ.member >= 0) & ~held):
            beam = np.zeros(len(ranges), bool)
            beam[beams[which]] = True
            layers.append(beam)
        if self.grid:
            self.map.integrate(np.asarray(origin[:2]), scan.angle_min + origin[2],
                               scan.angle_increment, ranges, *layers)
        return circ

    def tracks(self, now, still_for=None):
        """Every track, tentative ones included (core.base.types.Tracks), predicted to now [s]."""
        if not len(self.tracker):
            return NO_TRACKS
        self.tracker.expire(now)
        return self.tracker.tracks(now, still_for) if len(self.tracker) else NO_TRACKS

    def seen(self, now, still_for):
        """(obstacles, still) predicted to now [s] (core.base.types.Tracks): the tracks the
        planner is to avoid as obstacles, all of them but, with the grid, those standing
        still for ``still_for`` [s] or more, whose returns the grid's second layer holds at
        the shape seen (as circles too they would count twice, and a circle fitted to the
        seen part of a block is rounder and wider than the block); and, without the grid,
        those standing still that long, for the static world (with it none: the grid
        holds them for the static world too)."""
        tracks = self.tracks(now)
        if not len(tracks):
            return tracks, tracks
        if self.grid:
            return tracks.subset(tracks.still_for < still_for), NO_TRACKS
        return tracks, tracks.subset(self.tracker.standing(now, still_for))

    def walls(self):
        """The occupancy grid's occupied cells as a core.guidance.map_field.MapField (None while
        the grid is empty) with its wall boxes for the guidance's static world, both built once
        per change of the grid (the node asks for them as a scan comes in, so that its
        control tick finds them built)."""
        field = self.map.field()
        if field is not None:
            field.boxes                                 # a cached property: built now
        return field


def perceived(now, table, perception, still_for):
    """What a tick perceives at now [s]: (the tracks to avoid, those standing still for
    ``still_for`` [s] or more), both core.base.types.Tracks, from the track table
    (core.perception.tracking.TrackTable, expired already) and, unless None, the laser's Perception
    (:meth:`Perception.seen`); each predicted once."""
    listed = table.tracks(now)
    moving, still = [listed], [listed.subset(table.standing(now, still_for))]
    if perception is not None:
        for into, part in zip((moving, still), perception.seen(now, still_for)):
            into.append(part)
    return concat_tracks(moving), concat_tracks(still)
