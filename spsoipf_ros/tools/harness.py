"""What one closed-loop run through the nodes is made of: the fake world of a benchmark
run and the planner's parameters (for tools.run_scenario and tools.run_fleet)."""
from rclpy.parameter import Parameter

from spsoipf_ros.ros.fake_world_node import FakeWorldNode
from spsoipf_ros.ros.parameters import node_file_parameters


def ros_parameters(values):
    """{name: value} -> [rclpy Parameter]."""
    return [Parameter(k, value=v) for k, v in values.items()]


REALTIME_RATE = 100.0
"""Rate [Hz] of the fake world's clock, odometry and obstacles in real time (not
lockstep): the planner's timer runs on that clock, so it is the tick timing's grain."""


def planner_values(robot, seed, planner_params=None, intents=True):
    """The parameters of a benchmark run's planner for ``robot`` (a RobotSpec) seeded
    ``seed``: config/planner.yaml, the robot's radius and goal tolerance, simulated time,
    then ``planner_params``."""
    params = node_file_parameters('planner.yaml', 'spsoipf_planner')
    params.update(goal_tolerance=robot.goal_tolerance, robot_radius=robot.radius,
                  seed=seed, use_sim_time=True, share_intents=intents)
    params.update(planner_params or {})
    return params


def benchmark_world(context, scenario_path, trajectory_file, world_params=None,
                    realtime=False):
    """The fake world of a benchmark run: one run to the scenario's goals, in lockstep (or
    real time), ``world_params`` over config/fake_world.yaml."""
    values = node_file_parameters('fake_world.yaml', 'fake_world')
    values.update(world_params or {})
    values.update(scenario=str(scenario_path), lockstep=not realtime,
                  trajectory_file=str(trajectory_file), per_goal_runs=False)
    if realtime:
        values.update(publish_rate=REALTIME_RATE)
    return FakeWorldNode(context=context, parameter_overrides=ros_parameters(values))
