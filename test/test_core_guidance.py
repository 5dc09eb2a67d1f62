"""Global guidance, static tracks, progress checking and recovery (no ROS)."""
import math

import numpy as np
import pytest

from spsoipf_ros.core.base.types import RobotState, Tracks, concat_tracks
from spsoipf_ros.core.guidance.replan import BRUTE_FORCE, MIN_REPLAN, Guidance, drift, world_from
from spsoipf_ros.core.method.config import PlannerConfig
from spsoipf_ros.core.perception.tracking import TrackTable
from spsoipf_ros.core.pilot.navigator import Navigator
from spsoipf_ros.core.sim.closed_loop import run
from spsoipf_ros.core.sim.scenario import load_scenario, parse_scenario

CFG = PlannerConfig()


def wall(x=2.0, half=1.5, step=0.3, r=0.2):
    ys = np.arange(-half, half + 1e-9, step)
    return Tracks(np.column_stack([np.full(len(ys), x), ys]), np.full(len(ys), r))


def test_target_is_the_goal_in_open_space_and_in_sight_behind_a_wall():
    g = Guidance(CFG)
    goal = np.array([5.0, 0.0])
    g.update(0.0, np.zeros(2), goal, world_from(Tracks()))
    assert g.target(np.zeros(2), goal)[0] == pytest.approx(goal)
    assert g.target(np.zeros(2), goal)[1] == pytest.approx(0.0)
    world = world_from(wall())
    assert g.update(0.1, np.zeros(2), goal, world)          # the static world changed
    point, left = g.target(np.zeros(2), goal)
    assert world.visible(np.zeros(2), point, CFG.robot_radius + CFG.guidance_margin, 0.02)[0]
    assert abs(point[1]) > 1.5                              # it leads round the wall's end
    assert left > 0 and not g.update(0.2, np.zeros(2), goal, world)   # kept while valid


def test_tracks_join_the_static_world_after_standing_still():
    table = TrackTable(timeout=5.0, still_speed=0.05)
    for k in range(6):
        t = 0.1 * k
        table.update('rock', (1.0, 1.0), 0.3, t)
        table.update('walker', (0.5 * t, 0.0), 0.3, t)
    still = table.tracks(0.5, still_for=0.3)
    assert len(still) == 1 and still.centers[0] == pytest.approx([1.0, 1.0])
    assert len(table.tracks(0.5, still_for=1.0)) == 0     # not still for that long yet


@pytest.mark.parametrize('name', ['u_trap', 'narrow_gap'])
def test_guidance_escapes_what_traps_the_reactive_planner(scenario_dir, name):
    scn = load_scenario(scenario_dir / f'{name}.yaml')
    guided, _ = run(scn, CFG)
    assert guided.status == 'success', guided.status
    if name == 'u_trap':
        local, _ = run(scn, CFG.with_values(guidance=False))
        assert local.status != 'success'


def test_boxed_in_robot_replans_rotates_then_stops_blocked():
    ring = [{'id': f'r{i}', 'center': [1.2 * math.cos(a), 1.2 * math.sin(a)], 'radius': 0.3}
            for i, a in enumerate(np.linspace(0, 2 * math.pi, 16, endpoint=False))]
    scn = parse_scenario({'name': 'boxed', 'robot': {'start': [0, 0, 1.0], 'radius': 0.2},
                          'goal': [4.0, 0.0], 'time_limit': 20.0, 'obstacles': ring})
    world, decisions = run(scn, CFG.with_values(blocked_timeout=3.0))
    assert world.status != 'collision'
    assert decisions[-1].status == 'blocked' and 'no progress' in decisions[-1].reason
    assert any(d.info.get('replanned') for d in decisions[1:])
    assert abs(math.remainder(world.yaw, 2 * math.pi)) < 0.3      # it faces the goal
    assert all(abs(d.command[0]) <= 0.3 for d in decisions)   # no dithering at full speed
    # a robot that does not turn by itself (the state held) is turned by the recovery
    nav = Navigator(CFG.with_values(blocked_timeout=3.0), np.random.default_rng(0))
    nav.set_goal(scn.goal)
    held = RobotState(0.0, 0.0, 2.5)
    still = Tracks(np.array([o.center for o in scn.obstacles]),
                   np.array([o.radius for o in scn.obstacles]), np.zeros((16, 2)))
    modes = [nav.tick(0.1 * k, held, still, still).mode for k in range(35)]
    assert 'rotate' in modes[20:] and 'rotate' not in modes[:19] and modes[-1] == 'stop'


def test_a_robot_held_by_something_moving_near_it_waits_instead_of_giving_up():
    """Boxed in by a ring of pillars, the robot gives its goal up after blocked_timeout;
    with a walker pacing beside it (within WAIT_NEAR) it keeps waiting; with the walker
    farther off it gives up as before."""
    from spsoipf_ros.core.pilot.navigator import WAIT_NEAR
    cfg = CFG.with_values(blocked_timeout=2.0)
    ring = np.array([[1.2 * math.cos(a), 1.2 * math.sin(a)]
                     for a in np.linspace(0, 2 * math.pi, 16, endpoint=False)])
    pillars = Tracks(ring, np.full(16, 0.3), np.zeros((16, 2)))
    outcomes = {}
    for label, at in (('none', None), ('near', 0.2 + 0.1 + WAIT_NEAR - 0.3),
                      ('far', 0.2 + 0.1 + WAIT_NEAR + 2.0)):
        nav = Navigator(cfg, np.random.default_rng(0))
        nav.set_goal([4.0, 0.0])
        tracks = pillars if at is None else concat_tracks(
            [pillars, Tracks(np.array([[-at, 0.0]]), np.array([0.1]), np.array([[0.0, 0.3]]))])
        for k in range(30):
            d = nav.tick(0.1 * k, RobotState(0.0, 0.0, 0.0), tracks, pillars)
            if d.status != 'navigating':
                break
        outcomes[label] = d.status
    assert outcomes == {'none': 'blocked', 'near': 'navigating', 'far': 'blocked'}


def test_a_swarm_collapsed_onto_standing_still_is_sown_afresh_only_while_stalled():
    """Every particle on the stop command, none moving: while the robot stands without
    progress for RESOW_AFTER the swarm is sown afresh; moving, or before that, it is kept
    as it is (a swarm sown every tick would dither)."""
    from spsoipf_ros.core.method.swarm import Swarm
    from spsoipf_ros.core.pilot.navigator import COLLAPSED, RESOW_AFTER

    def collapsed(n=CFG.particles):
        at = np.tile([-CFG.limits.low[0] / (CFG.limits.high[0] - CFG.limits.low[0]), 0.5],
                     (n, 1))                                  # the stop command, (0, 0)
        return Swarm(at, np.zeros((n, 2)), at.copy(), np.zeros(n))

    spreads = {}
    for label, command, stalled in (('standing, stalled', (0.0, 0.0), RESOW_AFTER + 0.5),
                                    ('standing, not yet', (0.0, 0.0), RESOW_AFTER - 0.5),
                                    ('moving, stalled', (0.3, 0.0), RESOW_AFTER + 0.5)):
        nav = Navigator(CFG.with_values(guidance=False), np.random.default_rng(0))
        nav.set_goal([5.0, 0.0])
        nav.tick(0.0, RobotState(0.0, 0.0, 0.0, *command), Tracks(), Tracks())
        nav.progress[1] = -stalled                           # no progress since then
        nav.swarm, nav.command = collapsed(), np.array(command)
        nav.tick(0.0, RobotState(0.0, 0.0, 0.0, *command), Tracks(), Tracks())
        spreads[label] = nav.swarm.spread
    assert spreads['standing, stalled'] > 0.3
    assert spreads['standing, not yet'] < COLLAPSED and spreads['moving, stalled'] < COLLAPSED


def test_the_recovery_turns_towards_the_path_in_sight_not_the_target_behind_a_block(
        scenario_dir):
    """A robot of a BARN-like field stopped 0.1 m before a block, its lookahead target
    straight ahead beyond the block and its path bending up past the block's corner (as
    ``barn_scattered_20`` left one, which then stood until it gave up): the plan itself
    turns it left, the heading term facing the point of the path it can drive to (facing
    the target, it stood), and so does the recovery rotation."""
    from spsoipf_ros.core.guidance.map_field import MapField
    scn = load_scenario(scenario_dir / 'barn_scattered' / 'barn_scattered_20.yaml')
    walls = MapField.from_grid_map(scn.map)
    nav = Navigator(CFG, np.random.default_rng(0))
    nav.set_goal(scn.goal)
    stuck = RobotState(2.11, 0.33, -0.18)
    first = nav.tick(0.0, stuck, Tracks(), Tracks(), walls)
    assert first.mode == 'plan' and first.command[0] == 0 and first.command[1] > 0
    nav.progress[1] = -(2 * CFG.blocked_timeout / 3 + 0.5)
    d = nav.tick(0.1, stuck, Tracks(), Tracks(), walls)
    assert d.mode == 'rotate' and d.command[0] == 0 and d.command[1] > 0


def test_a_stalled_robot_within_the_margin_of_a_wall_turns_away_from_it_first():
    # the robot's edge 4 cm from a wall along y = 0.24 (within the 5 cm safety margin),
    # facing north-east along the wall towards its goal: every rollout meets the barrier.
    # Stalled for a third of blocked_timeout it turns to the way its clearance grows
    # (south, to its right), not later to the path it already faces
    from spsoipf_ros.core.guidance.map_field import MapField
    from spsoipf_ros.core.sim.scenario import GridMap
    occupied = np.zeros((80, 160), bool)
    occupied[45:, :] = True                                       # y >= 0.25 m
    walls = MapField.from_grid_map(GridMap(occupied, 0.05, np.array([-2.0, -2.0])))
    nav = Navigator(CFG, np.random.default_rng(0))
    nav.set_goal([3.0, 0.0])
    wedged = RobotState(0.0, 0.0, 0.3)
    nav.tick(0.0, wedged, Tracks(), Tracks(), walls)
    nav.progress[1] = -(CFG.blocked_timeout / 3 + 0.5)
    d = nav.tick(0.1, wedged, Tracks(), Tracks(), walls)
    assert d.mode == 'rotate' and d.command[0] == 0 and d.command[1] < 0
    clear = RobotState(0.0, -0.3, 0.3)                            # 0.35 m from the wall
    nav = Navigator(CFG, np.random.default_rng(0))
    nav.set_goal([3.0, -0.3])
    nav.tick(0.0, clear, Tracks(), Tracks(), walls)
    nav.progress[1] = -(CFG.blocked_timeout / 3 + 0.5)
    assert nav.tick(0.1, clear, Tracks(), Tracks(), walls).mode == 'plan'


def test_navigator_measures_progress_along_the_path():
    nav = Navigator(CFG, np.random.default_rng(0))
    nav.set_goal([5.0, 0.0])
    d = nav.tick(0.0, RobotState(0.0, 0.0, 0.0), wall(), wall())
    assert d.status == 'navigating' and d.info['guided']
    assert d.info['path_left_m'] > 5.5          # round the wall, longer than straight


def test_external_plan_guides_while_fresh_then_our_own_takes_over():
    cfg = CFG.with_values(external_plan_timeout=1.0)
    nav = Navigator(cfg, np.random.default_rng(0))
    detour = np.array([[0.0, 0.0], [0.0, 3.0], [5.0, 3.0], [5.0, 0.0]])
    nav.set_external_path(detour, 0.0)
    assert nav.goal == pytest.approx([5.0, 0.0])
    d = nav.tick(0.1, RobotState(0.0, 0.0, 0.0), Tracks(), Tracks())
    assert d.info['external_plan'] and d.info['path_left_m'] > 10.0   # along the detour
    d = nav.tick(1.5, RobotState(0.0, 0.0, 0.0), Tracks(), Tracks())
    assert not d.info['external_plan'] and d.info['path_left_m'] == pytest.approx(5.0, rel=0.03)
    with pytest.raises(ValueError, match='plan'):
        nav.set_external_path([[0.0, np.nan], [1.0, 1.0]], 2.0)


def test_map_walls_are_seen_by_barrier_and_guidance(scenario_dir):
    scn = load_scenario(scenario_dir / 'map_door.yaml')
    world, decisions = run(scn, CFG)
    assert world.status == 'success' and world.min_clearance > 0
    assert any(d.info.get('guided') for d in decisions)
    local, _ = run(scn, CFG.with_values(guidance=False))
    assert local.status != 'collision'           # the barrier sees the wall even unguided


def test_replans_on_new_obstacles_at_once_on_drift_beyond_its_bound_and_periodically():
    cfg = CFG.with_values(guidance_replan_period=5.0)
    g, goal = Guidance(cfg), np.array([5.0, 0.0])
    rock = wall()
    assert g.update(0.0, np.zeros(2), goal, world_from(rock))
    moved = Tracks(rock.centers + [0.05, 0.0], rock.radii)          # drifts by 5 cm
    assert not g.update(0.5, np.zeros(2), goal, world_from(moved))
    moved = Tracks(rock.centers + [0.15, 0.0], rock.radii)          # by 15 cm
    assert not g.update(0.1, np.zeros(2), goal, world_from(moved))  # not within MIN_REPLAN
    assert g.update(0.6, np.zeros(2), goal, world_from(moved))
    more = Tracks(np.vstack([moved.centers, [[3.0, 3.0]]]), np.append(moved.radii, 0.2))
    assert g.update(0.65, np.zeros(2), goal, world_from(more))      # one more: at once
    assert not g.update(5.0, np.zeros(2), goal, world_from(more))
    assert g.update(5.7, np.zeros(2), goal, world_from(more))       # the period
    assert g.update(5.71, np.zeros(2), goal + 1.0, world_from(more))  # a new goal: at once


@pytest.mark.parametrize('count', [5, BRUTE_FORCE + 1])
def test_drift_is_the_farthest_a_disc_moved_or_grew_with_or_without_a_tree(count):
    rng = np.random.default_rng(count)
    before = Tracks(rng.uniform(-5, 5, (count, 2)), rng.uniform(0.1, 0.4, count))
    shift = np.zeros((count, 2))
    shift[3] = [0.03, -0.04]                                       # one moved 5 cm
    grown = before.radii.copy()
    grown[1] += 0.02                                               # one grew 2 cm
    after = Tracks(before.centers[::-1] + shift[::-1], grown[::-1])  # in another order
    assert drift(world_from(before), world_from(after)) == pytest.approx(0.05)
    assert drift(world_from(before), world_from(before.subset(np.arange(count - 1)))) \
        == math.inf                                                # one fewer


def test_walls_that_come_across_a_path_planned_without_any_make_it_replan():
    # a straight path planned before the map came: the wall crosses its one leg, away from
    # its corners (a first search asked for as the goal came, before the map)
    from spsoipf_ros.core.guidance.map_field import MapField
    occupied = np.zeros((40, 40), bool)
    occupied[:, 19:21] = True                                  # a wall along x = 0
    walls = MapField(occupied, 0.1, (-2.0, -2.0))
    path = np.array([[-1.9, 0.0], [1.9, 0.0]])
    tight = CFG.robot_radius + CFG.safety_margin
    assert drift(world_from(Tracks()), world_from(Tracks(), walls), path, tight) == math.inf
    beside = np.array([[-1.9, -1.9], [-1.0, -1.9]])             # well clear of the wall
    assert drift(world_from(Tracks()), world_from(Tracks(), walls), beside, tight) == 0.0


def test_a_costly_search_waits_for_its_budget():
    rng = np.random.default_rng(0)
    cluttered = Tracks(rng.uniform(-30, 30, (400, 2)), np.full(400, 0.2))
    g = Guidance(CFG.with_values(guidance_window=15.0))
    goal = np.array([500.0, 3.0])
    assert g.update(0.0, np.zeros(2), goal, world_from(cluttered))
    share = g.cfg.guidance_budget
    wait = g.cost * (1 - share) / share
    assert wait > 2 * MIN_REPLAN                                   # 300 x 300 cells: ~1 s
    fewer = Tracks(cluttered.centers[1:], cluttered.radii[1:])
    assert not g.update(0.9 * wait, np.zeros(2), goal, world_from(fewer))
    assert g.update(1.01 * wait, np.zeros(2), goal, world_from(fewer))
