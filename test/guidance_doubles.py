"""Stand-ins for the guidance search, run in the worker process by the tests: slow, failing,
and one that kills its process once."""
import os
import pathlib
import time

import numpy as np


def slow_search(cfg, position, goal, world):
    """A straight path after 0.6 s."""
    time.sleep(0.6)
    return np.array([position, goal]), None, 0


def failing_search(cfg, position, goal, world):
    raise RuntimeError('no luck')


def dying_search(cfg, position, goal, world):
    """Kills its process the first time (a marker file in the folder named by the world,
    a str here, remembers), then returns a straight path."""
    marker = pathlib.Path(world) / 'died'
    if not marker.exists():
        marker.write_text('x')
        os._exit(3)
    return np.array([position, goal]), None, 0


def walls_search(cfg, position, goal, world):
    """A 'path' whose one point says what the process was given for the map: the sum of
    its clearance field and its resolution."""
    return np.array([[float(world.walls.field.sum()), world.walls.resolution]]), None, 0
