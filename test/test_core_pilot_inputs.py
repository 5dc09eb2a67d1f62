"""The inputs before a tick: a delayed pose carried to now, the tracks kept under load."""
import numpy as np
import pytest

from spsoipf_ros.core.base.types import RobotState
from spsoipf_ros.core.pilot.inputs import carried, nearest


def test_a_delayed_pose_is_carried_by_the_commands_sent_since_its_stamp():
    pose = RobotState(1.0, 2.0, 0.0, 0.0, 0.0)
    sent = [(9.5, 0.5, 0.0), (10.0, 0.8, 0.0)]          # driving straight along x
    now = carried(pose, 10.0, 10.3, sent, timeout=0.5)
    assert now.x == pytest.approx(1.0 + 0.8 * 0.3) and now.y == pytest.approx(2.0)
    assert (now.v, now.w) == (0.8, 0.0)                 # the command in force
    turning = carried(pose, 10.0, 10.3, [(10.0, 0.8, 0.5)], timeout=0.5)
    assert turning.yaw == pytest.approx(0.15) and turning.y > 2.0


@pytest.mark.parametrize('now, sent', [(9.9, [(9.0, 0.8, 0.0)]),    # stamped in the future
                                       (10.6, [(9.0, 0.8, 0.0)]),   # older than the timeout
                                       (10.3, [])])                 # nothing sent
def test_a_pose_is_taken_as_it_is_when_it_cannot_be_carried(now, sent):
    pose = RobotState(1.0, 2.0, 0.3, 0.1, 0.0)
    assert carried(pose, 10.0, now, sent, timeout=0.5) is pose


def test_under_load_the_tracks_nearest_the_robot_are_kept_in_order():
    positions = np.array([[5.0, 0.0], [1.0, 0.0], [3.0, 0.0], [0.5, 0.5], [9.0, 9.0]])
    assert nearest(positions, np.zeros(2), 2).tolist() == [1, 3]
    assert nearest(positions, np.array([8.0, 8.0]), 1).tolist() == [4]
    for cap, position in ((0, np.zeros(2)), (5, np.zeros(2)), (2, None)):
        assert nearest(positions, position, cap).tolist() == [0, 1, 2, 3, 4]
