"""The core driving the pure simulator, no ROS: static circles and walkers."""
import numpy as np
import pytest

from spsoipf_ros.core.method.config import PlannerConfig
from spsoipf_ros.core.sim.closed_loop import run
from spsoipf_ros.core.sim.faults import Faults
from spsoipf_ros.core.sim.scenario import load_scenario


@pytest.mark.parametrize('name', ['static_circles', 'crossing_walker', 'headon_walker',
                                  'gnron', 'mixed'])
def test_reaches_goal_without_collision(scenario_dir, name):
    scn = load_scenario(scenario_dir / f'{name}.yaml')
    world, infos = run(scn, PlannerConfig(), seed=0)
    assert world.status == 'success', (world.status, world.t, world.x, world.y)
    assert world.min_clearance > 0
    straight = np.linalg.norm(scn.goal - scn.start[:2])
    assert world.path_length < 1.3 * straight


def test_walker_is_actually_avoided(scenario_dir):
    # the same crossing with the walker ignored would collide: the avoidance is real
    scn = load_scenario(scenario_dir / 'crossing_walker.yaml')
    blind = PlannerConfig(cost_terms=['attraction', 'speed', 'heading'], braking_check=False)
    world, _ = run(scn, blind, seed=0)
    assert world.status == 'collision'


def test_braking_check_alone_keeps_a_blind_objective_from_driving_into_the_walker(
        scenario_dir):
    # the objective blind to the walker, the braking check on: the robot never touches
    # it while driving (it waits for it to pass and then goes on)
    scn = load_scenario(scenario_dir / 'crossing_walker.yaml')
    blind = PlannerConfig(cost_terms=['attraction', 'speed', 'heading'])
    world, decisions = run(scn, blind, seed=0)
    assert world.status == 'success', world.status
    assert world.min_clearance > 0
    assert any(d.step.info.get('braking') != 'kept' for d in decisions if d.step)


def test_gradient_steering_shows_gnron_only_with_the_classic_field(scenario_dir):
    """The mere potential fields of the benchmark: the improved one (Ge & Cui factor)
    reaches a goal next to an obstacle, the classic one stalls short of it."""
    scn = load_scenario(scenario_dir / 'gnron.yaml')
    improved, _ = run(scn, PlannerConfig(optimizer='gradient', guidance=False))
    classic, _ = run(scn, PlannerConfig(optimizer='gradient', guidance=False,
                                        repulsion_goal_power=0.0, fixed_influence_distance=1.0))
    assert improved.status == 'success'
    assert classic.status == 'timeout'
    assert np.hypot(*(np.array([classic.x, classic.y]) - scn.goal)) > scn.goal_tolerance


def test_faults_are_injected_as_in_the_fake_world_and_repeat_with_their_seed(scenario_dir):
    scn = load_scenario(scenario_dir / 'crossing_walker.yaml')

    def faulty(seed):
        return run(scn, PlannerConfig(), seed=0, faults=Faults(
            np.random.default_rng(seed), track_dropout=0.5, delay=0.2, cmd_loss=0.3))
    (a, _), (b, _) = faulty(1), faulty(1)
    assert a.status == b.status and a.t == b.t and a.path_length == b.path_length
    clean, _ = run(scn, PlannerConfig(), seed=0)
    assert a.status == 'success' and a.t != clean.t           # the faults were felt
