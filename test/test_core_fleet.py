"""Several robots: the format's robots list, the world's rules for robots, intents and
the pure closed loop of a fleet."""
import numpy as np
import pytest

from spsoipf_ros.core.base.types import PATH_DT, Tracks, concat_tracks
from spsoipf_ros.core.method.config import PlannerConfig
from spsoipf_ros.core.pilot.intents import PATH_STEPS, Intent, IntentBoard
from spsoipf_ros.core.sim.closed_loop import run, run_fleet
from spsoipf_ros.core.sim.scenario import ScenarioError, load_scenario, parse_scenario
from spsoipf_ros.core.sim.world import World

TWO = {'name': 'two', 'robots': [
    {'name': 'r0', 'start': [0, 0, 0], 'goal': [4, 0], 'radius': 0.2},
    {'name': 'r1', 'start': [2, 0, 3.14159], 'goal': [-2, 0], 'radius': 0.3,
     'goal_tolerance': 0.5}]}


def two(**changes):
    data = {**TWO, 'robots': [dict(r) for r in TWO['robots']]}
    data.update(changes)
    return data


def test_robots_list_parses_with_per_robot_tolerance():
    scn = parse_scenario(two(goal_tolerance=0.3))
    assert scn.fleet and [r.name for r in scn.robots] == ['r0', 'r1']
    assert [r.goal_tolerance for r in scn.robots] == [0.3, 0.5]
    assert scn.robots[1].radius == 0.3 and list(scn.robots[1].goal) == [-2, 0]


def bad_robot(i, **changes):
    data = two()
    data['robots'][i].update(changes)
    return data


@pytest.mark.parametrize('data,key', [
    ({**two(), 'robot': {'start': [0, 0, 0], 'radius': 0.2}}, 'robot: not allowed'),
    ({**two(), 'goal': [1, 1]}, 'goal: not allowed'),
    (two(robots=[]), 'robots: expected a non-empty list'),
    (bad_robot(1, name='r0'), 'duplicate names'),
    (bad_robot(0, name='R0'), r'robots\[0\].name'),
    (bad_robot(0, name='0r'), r'robots\[0\].name'),
    (bad_robot(1, colour='red'), r'robots\[1\].colour: unknown key'),
    ({**two(), 'robots': [{'name': 'r0', 'start': [0, 0, 0], 'radius': 0.2}]},
     r'robots\[0\].goal: missing'),
    (bad_robot(1, start=[0.3, 0, 0]), 'r0 and r1 overlap'),
    (two(obstacles=[{'id': 'o', 'center': [2.0, 0.5], 'radius': 0.3}]), 'robot r1'),
])
def test_bad_fleets_name_what_is_wrong(data, key):
    with pytest.raises(ScenarioError, match=key):
        parse_scenario(data, 'f.yaml')


def test_one_robot_tools_refuse_a_fleet():
    with pytest.raises(ScenarioError, match='drives one robot'):
        run(parse_scenario(two()), PlannerConfig())


def test_bundled_fleets_parse(scenario_dir):
    files = sorted((scenario_dir / 'fleet').glob('*.yaml'))
    assert len(files) >= 20
    sizes = {len(load_scenario(f).robots) for f in files}
    assert {1, 2, 3, 4, 8, 12, 16} <= sizes


def test_robots_collide_with_each_other_and_both_stop():
    world = World(parse_scenario(two()))
    world.advance_all([(0.8, 0.0), (0.8, 0.0)], 3.0)       # head-on, 1.5 m to close
    assert [b.status for b in world.bodies] == ['collision', 'collision']
    assert world.status == 'collision'
    gap = np.hypot(world.bodies[0].x - world.bodies[1].x, world.bodies[0].y - world.bodies[1].y)
    assert 0.45 < gap < 0.5                                  # stopped at the contact
    assert world.bodies[0].rows[-1][0] < 1.0                 # rows end at the outcome


def test_an_arrived_robot_parks_and_is_an_obstacle():
    data = two()
    data['robots'][0].update(goal=[6.0, 0.0])
    data['robots'][1].update(start=[5.0, 0.0, 3.14159], goal=[4.6, 0.0])   # arrives at once
    world = World(parse_scenario(data))
    world.advance_all([(0.0, 0.0), (0.8, 0.0)], 0.2)
    assert world.bodies[1].status == 'success' and world.status == 'running'
    parked = (world.bodies[1].x, world.bodies[1].y)
    world.advance_all([(0.8, 0.0), (0.8, 0.0)], 8.0)
    assert (world.bodies[1].x, world.bodies[1].y) == parked          # no longer obeys
    assert world.bodies[0].status == 'collision'                     # r0 ran into it
    assert world.bodies[1].status == 'success' and world.status == 'collision'


def test_a_robot_parked_at_its_goal_says_no_more_intents():
    # it plans no more once parked, as a planner node that stopped publishes nothing; its
    # last plan, stamped anew each tick, had its peers predict it driving on for ever
    from spsoipf_ros.core.sim.closed_loop import _Driver
    scn = parse_scenario(two())
    world = World(scn)
    driver = _Driver(scn.robots[0], PlannerConfig(), 0, None, True)
    rng = np.random.default_rng(0)
    driver.tick(world, 0, None, True, False, None, None, rng, 0.1)
    assert driver.intent('r0', world.t, world.bodies[0]) is not None
    world.bodies[0].status = 'success'
    assert driver.intent('r0', world.t, world.bodies[0]) is None


def crossing_peers(n, behind=False):
    """Tracks of n peers whose paths cross the x axis at x = 2 (or -2) over the next 3 s,
    and one walker (not a peer) crossing there too."""
    t = np.arange(PATH_STEPS)[None, :, None] * PATH_DT
    x0 = -2.0 if behind else 2.0
    starts = np.array([[x0, -1.5], [x0 + 0.3, 1.5], [x0 - 0.2, -1.2], [x0, 0.0]])[:n + 1]
    v = np.array([[0.0, 0.8], [0.0, -0.8], [0.0, 0.6], [0.0, 0.0]])[:n + 1]
    path = starts[:, None] + t * v[:, None]
    return Tracks(starts, np.full(n + 1, 0.2), v, path=path,
                  peer=np.arange(n + 1) < n)


def test_the_roundabout_aims_right_of_where_peers_cross_the_course():
    from spsoipf_ros.core.pilot.intents import ROUNDABOUT_EXIT, roundabout_point
    here, goal = np.zeros(2), np.array([5.0, 0.0])
    point = roundabout_point(here, goal, crossing_peers(2), 1.5)
    assert point is not None
    assert 1.5 < point[0] < 2.5 and point[1] == pytest.approx(-1.5, abs=0.2)   # right of them
    assert roundabout_point(here, goal, crossing_peers(1), 1.5) is None      # one: a swap
    assert roundabout_point(here, goal, crossing_peers(2, behind=True), 1.5) is None
    assert roundabout_point(here, np.array([1.0, 0.0]), crossing_peers(2), 1.5) is None
    near_goal = np.array([ROUNDABOUT_EXIT - 0.1, 0.0])           # they cross before it
    assert roundabout_point(here, near_goal, crossing_peers(2), 1.5) is None
    plain = crossing_peers(2)
    assert roundabout_point(here, goal, Tracks(plain.centers, plain.radii, plain.velocities),
                            1.5) is None                                     # no intents


@pytest.mark.parametrize('radius', [0.0, 1.5])
def test_a_circle_of_robots_turns_one_way_round_its_centre_with_the_roundabout(
        scenario_dir, radius):
    world, decisions = run_fleet(load_scenario(scenario_dir / 'fleet' / 'circle_swap_01.yaml'),
                                 PlannerConfig(fleet_roundabout=radius))
    assert all(b.status == 'success' for b in world.bodies)
    turning, nearest = [], []          # each robot's angular momentum round (0, 0), closest
    for b in world.bodies:
        rows = np.array(b.rows)
        x, y, v = rows[:, 1], rows[:, 2], np.diff(rows[:, 1:3], axis=0)
        turning.append(float(np.sum(x[:-1] * v[:, 1] - y[:-1] * v[:, 0])))
        nearest.append(float(np.hypot(x, y).min()))
    used = [any(d.info.get('roundabout') for d in ds) for ds in decisions]
    round_it = all(m > 5.0 for m in turning) and min(nearest) > 0.5   # all anticlockwise
    assert all(used) and round_it if radius else not any(used) and not round_it
    makespan = max(b.rows[-1][0] for b in world.bodies)    # the straight lines take 9.75 s
    assert makespan < 1.5 * 9.75 if radius else makespan > 1.5 * 9.75


def test_tracks_follow_their_path_and_concat_keeps_it():
    cv = Tracks(np.array([[0.0, 0.0]]), np.array([0.2]), np.array([[1.0, 0.0]]))
    bend = np.array([[0.0, 0.0]]) + np.stack([np.zeros(10), np.arange(10) * PATH_DT], 1)
    turned = Tracks(np.array([[0.0, 0.0]]), np.array([0.2]), np.array([[0.0, 1.0]]),
                    path=bend[None])
    both = concat_tracks([cv, turned])
    at = both.predicted(np.array([0.5, 2.0]))                       # (2, 2, 2)
    assert np.allclose(at[:, 0], [[0.5, 0.0], [2.0, 0.0]])          # constant velocity
    assert np.allclose(at[:, 1], [[0.0, 0.5], [0.0, 2.0]])          # path, then on along it
    assert np.allclose(both.subset(np.array([1])).predicted(0.3), [[0.0, 0.3]])
    standing = Tracks(turned.centers, turned.radii, turned.velocities, path=bend[None],
                      assumed=np.zeros((1, 10, 2)))
    both = concat_tracks([cv, standing])
    assert np.allclose(both.predicted(2.0, assumed=True), [[2.0, 0.0], [0.0, 0.0]])
    assert np.allclose(both.predicted(2.0), [[2.0, 0.0], [0.0, 2.0]])
    with pytest.raises(ValueError, match='tracks.assumed'):
        Tracks(cv.centers, cv.radii, assumed=np.zeros((1, 10, 2)))


def test_board_matches_intents_to_tracks_by_position_and_drops_stale_ones():
    board = IntentBoard('r0', timeout=0.5, gate=0.5)
    t = np.arange(5) * 0.5
    board.add(Intent('r0', t, np.zeros((5, 2))))                     # own: ignored
    board.add(Intent('r1', t, np.column_stack([2.0 + 0 * t, t])))   # going +y from (2, 0)
    tracks = Tracks(np.array([[0.0, 3.0], [2.1, 0.0]]), np.array([0.2, 0.2]))
    out, matched = board.apply(tracks, 0.0)
    assert matched == {'r1': 1}
    assert np.allclose(out.velocities[1], [0.0, 1.0]) and out.observed[1]
    assert np.allclose(out.predicted(1.0)[1], [2.1, 1.0])           # from where it is seen
    assert np.allclose(out.predicted(1.0)[0], [0.0, 3.0])
    assert out.path.shape == (2, PATH_STEPS, 2)
    assert board.apply(tracks, 0.6) == (tracks, {})                  # stale


def test_board_leaves_a_track_too_far_from_the_intent():
    board = IntentBoard('r0', gate=0.5)
    board.add(Intent('r1', np.array([0.0, 1.0]), np.array([[5.0, 5.0], [5.0, 6.0]])))
    tracks = Tracks(np.array([[2.0, 0.0]]), np.array([0.2]))
    assert board.apply(tracks, 0.0)[1] == {}


def test_intent_rejects_bad_input():
    with pytest.raises(ValueError, match='intent.times'):
        Intent('r1', np.array([0.0, 0.0]), np.zeros((2, 2)))
    with pytest.raises(ValueError, match='intent.points'):
        Intent('r1', np.array([0.0, 1.0]), np.array([[0.0, np.nan], [0.0, 0.0]]))


@pytest.mark.parametrize('intents', [True, False])
def test_a_symmetric_head_on_swap_succeeds(scenario_dir, intents):
    world, decisions = run_fleet(load_scenario(scenario_dir / 'fleet' / 'swap_2.yaml'),
                                 PlannerConfig(), intents=intents)
    assert [b.status for b in world.bodies] == ['success', 'success']
    assert min(b.min_clearance for b in world.bodies) > 0
    assert all(len(d) > 10 for d in decisions)


def swap_paths(scenario_dir, priority):
    world, _ = run_fleet(load_scenario(scenario_dir / 'fleet' / 'swap_2.yaml'),
                         PlannerConfig(fleet_priority=priority), seeds=[0, 0])
    assert [b.status for b in world.bodies] == ['success', 'success']
    return [np.array(b.rows)[:, 1:3] for b in world.bodies]


def test_the_priority_rule_breaks_a_perfectly_symmetric_swap(scenario_dir):
    # identical planners (one seed) facing each other: without a rule each mirrors the
    # other exactly (point symmetry); by name, r1 gives way and r0 keeps nearer its line
    a, b = swap_paths(scenario_dir, 'none')
    n = min(len(a), len(b))
    assert np.allclose(a[:n], -b[:n], atol=1e-6)
    a, b = swap_paths(scenario_dir, 'name')
    n = min(len(a), len(b))
    assert np.abs(a[:n] + b[:n]).max() > 0.03                 # no longer point images
    assert np.abs(b[:, 1]).max() > np.abs(a[:, 1]).max()      # r1 gives more way


def test_names_sort_with_numbers_by_value():
    from spsoipf_ros.core.pilot.intents import has_priority
    assert has_priority('r2', 'r10') and not has_priority('r10', 'r2')
    assert has_priority('a1', 'b0') and not has_priority('r1', 'r1')


def test_a_peer_with_lower_priority_is_predicted_standing_but_not_at_the_goal():
    board = IntentBoard('r0', priority='name')
    t = np.arange(5) * 0.5
    board.add(Intent('r1', t, np.column_stack([2.0 + t, 0 * t])))
    tracks = Tracks(np.array([[2.0, 0.0]]), np.array([0.2]))
    out, _ = board.apply(tracks, 0.0, goal=np.array([10.0, 0.0]), radius=0.2)
    assert np.allclose(out.predicted(1.0, assumed=True)[0], [2.0, 0.0])   # the objective's
    assert np.allclose(out.predicted(1.0)[0], [3.0, 0.0])                 # the braking's
    out, _ = board.apply(tracks, 0.0, goal=np.array([2.5, 0.0]), radius=0.2)   # on my goal
    assert np.allclose(out.predicted(1.0, assumed=True)[0], [3.0, 0.0])


def test_a_robots_laser_sees_the_other_robots():
    from spsoipf_ros.core.perception.laser import LaserPose, LaserSpec
    data = two()
    data['robots'][1].update(start=[3.0, 0.0, 0.0])
    world = World(parse_scenario(data))
    scan, hit = world.scan(LaserSpec(noise=0.0), LaserPose(), np.random.default_rng(0), 0)
    ahead = np.argmin(np.abs(scan.angles))
    assert hit[ahead] == 0                        # the only disc r0 can see: r1
    assert np.isclose(scan.ranges[ahead], 3.0 - 0.3, atol=0.01)
    _, hit = world.scan(LaserSpec(noise=0.0), LaserPose(), np.random.default_rng(0), 1)
    assert not np.any(hit == 0)                   # r0 is behind r1, outside its 270 deg


def test_every_peer_keeps_its_intent_in_the_assumed_paths_beside_one_that_gives_way():
    board = IntentBoard('r1', priority='name')
    t = np.arange(5) * 0.5
    board.add(Intent('r2', t, np.column_stack([2.0 + t, 0 * t])))      # gives way to r1
    board.add(Intent('r0', t, np.column_stack([0 * t, 3.0 + t])))      # goes before r1
    tracks = Tracks(np.array([[2.0, 0.0], [0.0, 3.0]]), np.array([0.2, 0.2]))
    out, matched = board.apply(tracks, 0.0, goal=np.array([9.0, 9.0]), radius=0.2)
    assert list(matched.items()) == [('r2', 0), ('r0', 1)]    # the yielding peer first
    at = out.predicted(1.0, assumed=True)
    assert np.allclose(at[0], [2.0, 0.0])                 # r2 assumed standing
    assert np.allclose(at[1], [0.0, 4.0])                 # r0 along its intent


def test_the_braking_check_also_takes_a_peer_standing_whatever_its_intent_says():
    # r1 stands 0.75 m ahead of r0, which drives at it at 0.6 m/s; r1's intent says it is
    # leaving sideways at 0.8 m/s. Trusting the intent, braking from full speed would pass;
    # a robot may stop at any time, so the check also takes r1 where it is, and r0 slows
    from spsoipf_ros.core.method.braking import passes, safety_problem
    from spsoipf_ros.core.method.costs import Problem
    cfg = PlannerConfig()
    board = IntentBoard('r0')
    times = np.arange(20) * 0.1
    board.add(Intent('r1', times, np.column_stack([np.full(20, 0.75), 0.8 * times])))
    tracks, matched = board.apply(Tracks([[0.75, 0.0]], [0.2]), 0.0)
    assert matched == {'r1': 0} and tracks.peer.tolist() == [True]
    p = Problem(cfg=cfg, pose=np.zeros(3), command=np.array([0.6, 0.0]),
                goal=np.array([4.0, 0.0]), target=np.array([4.0, 0.0]), tracks=tracks,
                times=0.1 * np.arange(1, 21), preferred_speed=0.8)
    assert len(safety_problem(p).tracks) == 2                  # its path, and standing
    assert not passes(p, np.array([[0.8, 0.0]]))[0][0]
    trusting = Problem(**{**p.__dict__, 'tracks': Tracks.trusted(
        tracks.centers, tracks.radii, tracks.velocities, tracks.observed,
        tracks.position_std, tracks.velocity_std, tracks.still_for, path=tracks.path)})
    assert passes(trusting, np.array([[0.8, 0.0]]))[0][0]      # the intent alone: passes
