"""The scenario parser follows the format's contract and names what is wrong."""
import numpy as np
import pytest
import yaml

from spsoipf_ros.core.sim.scenario import (
    ScenarioError,
    load_scenario,
    obstacle_positions,
    parse_scenario,
)
from spsoipf_ros.core.sim.scenario_lint import _wall_clearance, walkers_through
from spsoipf_ros.core.sim.world import World

BASE = {'name': 't', 'robot': {'start': [0, 0, 0], 'radius': 0.2}, 'goal': [5, 0]}


def with_(**changes):
    data = yaml.safe_load(yaml.safe_dump(BASE))
    data.update(changes)
    return data


def test_every_bundled_scenario_parses(scenario_dir):
    files = sorted(scenario_dir.glob('*.yaml'))
    assert files
    names = [load_scenario(f).name for f in files]
    assert len(set(names)) == len(names)


def test_defaults():
    scn = parse_scenario(with_())
    assert scn.goal_tolerance == 0.2 and scn.time_limit == 120.0 and scn.obstacles == ()


@pytest.mark.parametrize('data,key', [
    (with_(colour='red'), 'colour'),
    ({'robot': BASE['robot'], 'goal': [1, 1]}, 'name'),
    (with_(goal=[1, 'x']), r'goal\[1\]'),
    (with_(goal=[1]), 'goal'),
    (with_(robot={'start': [0, 0, 0]}), 'robot.radius'),
    (with_(robot={'start': [0, 0], 'radius': 0.2}), 'robot.start'),
    (with_(time_limit=-1), 'time_limit'),
    (with_(obstacles=[{'id': 'a', 'center': [3, 0]}]), r'obstacles\[0\].radius'),
    (with_(obstacles=[{'id': 'a', 'center': [3, 0], 'radius': 0.1, 'spin': 1}]),
     r'obstacles\[0\].spin'),
    (with_(obstacles=[{'id': 'a', 'center': [3, 0], 'radius': 0.1,
                       'waypoints': [[0, 0]], 'speed': 1}]), r'obstacles\[0\].center'),
    (with_(obstacles=[{'id': 'a', 'radius': 0.1, 'waypoints': [[0, 3], [1, 3]]}]),
     r'obstacles\[0\].speed'),
    (with_(obstacles=[{'id': 'a', 'center': [3, 0], 'radius': -0.1}]),
     r'obstacles\[0\].radius'),
    (with_(obstacles=[{'id': 'a', 'center': [0.3, 0], 'radius': 0.2}]), r'obstacles\[0\]'),
    (with_(obstacles=[{'id': 'a', 'center': [3, 0], 'radius': 0.1},
                      {'id': 'a', 'center': [4, 0], 'radius': 0.1}]), 'obstacles.id'),
    (with_(map={'resolution': 0.1, 'origin': [0, 0], 'rows': ['#.', '#']}), 'map.rows'),
    (with_(map={'resolution': 0.1, 'rows': ['#.']}), 'map.origin'),
])
def test_bad_files_name_the_key(tmp_path, data, key):
    path = tmp_path / 'bad.yaml'
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ScenarioError, match=key) as err:
        load_scenario(path)
    assert str(path) in str(err.value)


def test_unreadable_and_invalid_yaml(tmp_path):
    with pytest.raises(ScenarioError, match='cannot read'):
        load_scenario(tmp_path / 'missing.yaml')
    (tmp_path / 'x.yaml').write_text('name: [unclosed')
    with pytest.raises(ScenarioError, match='not valid YAML'):
        load_scenario(tmp_path / 'x.yaml')


def test_waypoints_shuttle_back_and_forth():
    scn = parse_scenario(with_(obstacles=[{'id': 'g', 'radius': 0.1, 'speed': 0.5,
                                           'waypoints': [[2, 2], [2, -2]]}]))
    pos = lambda t: obstacle_positions(scn.obstacles, t)[0]  # noqa: E731
    np.testing.assert_allclose(pos(0.0), [2, 2])
    np.testing.assert_allclose(pos(4.0), [2, 0])
    np.testing.assert_allclose(pos(8.0), [2, -2])
    np.testing.assert_allclose(pos(12.0), [2, 0])
    np.testing.assert_allclose(pos(16.0), [2, 2])


def test_map_rows_top_first_and_collision():
    grid = {'resolution': 1.0, 'origin': [2.0, -1.0], 'rows': ['#..', '...']}
    scn = parse_scenario(with_(map=grid, robot={'start': [0, -0.5, 0], 'radius': 0.2}))
    np.testing.assert_allclose(scn.map.cell_boxes(), [[2.0, 0.0, 3.0, 1.0]])  # top row is upper
    world = World(scn)
    world.advance(0.8, 0.0, 5.0)                    # along y = -0.5, below the cell
    assert world.status == 'running' and world.x > 3.5
    world = World(parse_scenario(with_(map=grid, robot={'start': [0, 0.5, 0], 'radius': 0.2})))
    world.advance(0.8, 0.0, 5.0)                    # along y = 0.5, into the cell
    assert world.status == 'collision' and world.x == pytest.approx(1.8, abs=0.02)


def test_world_success_and_timeout():
    world = World(parse_scenario(with_(time_limit=3.0)))
    world.advance(0.8, 0.0, 10.0)
    assert world.status == 'timeout' and world.t == pytest.approx(3.0)
    world = World(parse_scenario(with_()))
    for _ in range(100):
        world.advance(0.8, 0.0, 0.1)
    assert world.status == 'success' and world.x == pytest.approx(4.8, abs=0.02)


def test_walkers_that_run_into_a_pillar_or_a_wall_are_named_with_depth_and_time():
    grid = {'resolution': 1.0, 'origin': [9.0, -5.0], 'rows': ['#']}        # cell (9-10, -5..-4)
    scn = parse_scenario(with_(time_limit=20.0, map=grid, obstacles=[
        {'id': 'pillar', 'center': [4.0, 1.0], 'radius': 0.5},
        {'id': 'into', 'center': [-2.0, 1.6], 'radius': 0.3, 'velocity': [0.5, 0.0]},
        {'id': 'touching', 'center': [-2.0, 0.205], 'radius': 0.3, 'velocity': [0.5, 0.0]},
        {'id': 'clear', 'center': [-2.0, -1.0], 'radius': 0.3, 'velocity': [0.5, 0.0]},
        {'id': 'pacer', 'radius': 0.25, 'speed': 1.0,
         'waypoints': [[9.5, -1.0], [9.5, -4.5]]},
        {'id': 'north', 'center': [0.0, -6.0], 'radius': 0.3, 'velocity': [0.0, 0.5]},
        {'id': 'west', 'center': [4.0, -2.0], 'radius': 0.3, 'velocity': [-0.5, 0.0]}]))
    found = {(o.walker, o.into): o for o in walkers_through(scn)}
    assert set(found) == {('into', 'pillar'), ('pacer', 'map'), ('north', 'west')}
    passing = found['north', 'west']                  # through each other: at (0, -2) at 8 s
    assert passing.kind == 'walker' and passing.time == pytest.approx(8.0)
    assert passing.depth == pytest.approx(0.6, abs=1e-6)
    assert "walker 'north' runs 0.60 m into walker 'west'" in str(passing)
    into = found['into', 'pillar']                     # 0.6 apart at best, 0.8 of radii
    assert into.depth == pytest.approx(0.2, abs=1e-6) and into.time == pytest.approx(12.0)
    assert found['pacer', 'map'].depth == pytest.approx(0.25, abs=1e-6)    # its radius in
    assert 'into' in str(into) and "'pillar'" in str(into) and '0.20 m' in str(into)
    path, boxes = np.array([[0.0, 0.0], [1.0, 0.5], [2.0, 2.0]]), scn.map.cell_boxes()
    assert _wall_clearance(path, 0.3, boxes) is None            # never near the map
    path = np.column_stack([np.full(7, 9.5), np.linspace(-1.0, -4.5, 7)])
    np.testing.assert_allclose(_wall_clearance(path, 0.25, boxes, chunk=2),
                               _wall_clearance(path, 0.25, boxes))  # measured in pieces
