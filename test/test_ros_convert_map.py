"""OccupancyGrid and Path conversions: round trip, refusals naming the field."""
import numpy as np
import pytest
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Path
from rclpy.serialization import deserialize_message

from spsoipf_ros.ros import cdr_writer, convert


def test_occupancy_grid_round_trip_keeps_rows_bottom_first():
    occ = np.zeros((4, 5), dtype=bool)
    occ[0, 1] = occ[3, 4] = True                # row 0 = lowest y
    msg = convert.occupancy_grid(occ, 0.15, (1.0, -2.0), 'odom', convert.sec_to_stamp(0.0))
    back, res, origin, frame = convert.map_from_occupancy(msg)
    assert np.array_equal(back, occ) and res == pytest.approx(0.15)
    assert origin == pytest.approx([1.0, -2.0]) and frame == 'odom'
    assert msg.data[1] == 100 and msg.data[0] == 0


@pytest.mark.parametrize('spoil, field', [
    (lambda m: setattr(m.info, 'resolution', 0.0), 'resolution'),
    (lambda m: setattr(m, 'data', [0] * 3), 'map.data'),
    (lambda m: setattr(m.info.origin.orientation, 'z', 0.7071068) or
     setattr(m.info.origin.orientation, 'w', 0.7071068), 'rotated'),
    (lambda m: setattr(m.info.origin.position, 'x', float('nan')), 'origin.position.x'),
])
def test_bad_maps_are_refused_naming_the_field(spoil, field):
    msg = convert.occupancy_grid(np.zeros((2, 2), bool), 0.1, (0, 0), 'odom',
                                 convert.sec_to_stamp(0.0))
    spoil(msg)
    with pytest.raises(ValueError, match=field):
        convert.map_from_occupancy(msg)


def test_path_points_and_refusals():
    msg = deserialize_message(cdr_writer.path(np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 1.0]]),
                                              'odom', (0, 0)), Path)
    pts, frame = convert.path_points(msg)
    assert pts == pytest.approx(np.array([[0, 0], [1, 0], [2, 1]])) and frame == 'odom'
    msg.poses[1].pose.position.y = float('inf')
    with pytest.raises(ValueError, match=r'poses\[1\]'):
        convert.path_points(msg)
    short = Path()
    short.poses.append(PoseStamped())
    with pytest.raises(ValueError, match='at least 2'):
        convert.path_points(short)
