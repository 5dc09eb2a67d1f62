"""``warm_up``: the core's compiled kernels compiled, or loaded from numba's cache, before a
real tick or search would wait for them."""
import numpy as np

from ..base.kinematics import dead_reckon
from ..base.types import RobotState, Tracks
from ..guidance.map_field import MapField
from ..guidance.static_world import CostToGo, StaticWorld
from ..method.planner import plan
from ..perception.tracking import TrackTable


def warm_up(cfg):
    """Two ticks of ``cfg`` on a made-up scene (a walker coming at the robot, a disc
    standing, a wall, a path to follow, a cost-to-go, a line of sight; the second moves the
    swarm of the first), a pose carried by dead reckoning and a track table fed, so that
    the core's compiled kernels (core.base.compiled) are compiled, or loaded from numba's
    cache, before a real tick would wait for them (a second each, the first time).
    Returns the second tick's StepResult."""
    tracks = Tracks(np.array([[0.9, 0.2], [1.5, -0.8]]), np.array([0.3, 0.2]),
                    np.array([[-0.8, 0.0], [0.0, 0.0]]))
    wall = np.zeros((30, 30), dtype=bool)
    wall[:, 25] = True
    walls = MapField(wall, 0.1, (-0.5, -1.5))
    StaticWorld(tracks.centers, tracks.radii, walls.boxes, walls).visible(
        np.zeros((1, 2)), np.ones((1, 2)), 0.3, 0.05)           # the guidance's sight line
    dead_reckon((0.0, 0.0, 0.0), 0.0, 0.1, [(0.0, 0.5, 0.1)])  # the node's pose carried
    table = TrackTable()                                        # and its obstacle tracks
    for k in range(3):
        table.update_many(['walker'], tracks.centers[:1] + 0.1 * k, tracks.radii[:1], [0.1 * k])
    step = None
    for _ in range(2):
        step = plan(RobotState(0.0, 0.0, 0.0, 0.5, 0.0), np.array([3.0, 0.0]), tracks, cfg,
                    np.random.default_rng(0), None if step is None else step.swarm,
                    map_field=walls,
                    cost_to_go=CostToGo(np.ones((4, 4)), np.zeros(2), 1.0,
                                        np.array([3.0, 0.0])),
                    follow=np.array([[0.0, 0.0], [1.0, 0.5], [3.0, 0.0]]))
    return step
