"""Axis-aligned boxes: the cells of a grid map, and distances to them."""
import numpy as np


def cell_boxes(occupied, resolution, origin):
    """Occupied cells of a grid (R, C) bool, row 0 at the bottom, cells of ``resolution`` [m]
    from the lower-left corner ``origin`` (2,) [m] -> (N, 4) squares x0, y0, x1, y1 [m]."""
    r, c = np.nonzero(occupied)
    x0 = origin[0] + c * resolution
    y0 = origin[1] + r * resolution
    return np.stack([x0, y0, x0 + resolution, y0 + resolution], axis=1)


def box_clearance(points, boxes):
    """Distance from points (..., 2) to axis-aligned boxes (..., 4) x0, y0, x1, y1, the two
    broadcast against each other (e.g. a point (2,) and boxes (N, 4) -> (N,)) [m]."""
    p, b = np.asarray(points, dtype=float), np.asarray(boxes, dtype=float)
    dx = np.maximum(np.maximum(b[..., 0] - p[..., 0], p[..., 0] - b[..., 2]), 0.0)
    dy = np.maximum(np.maximum(b[..., 1] - p[..., 1], p[..., 1] - b[..., 3]), 0.0)
    return np.hypot(dx, dy)
