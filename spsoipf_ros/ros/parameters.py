"""The one place that declares node parameters: descriptions and ranges from the Spec
tables (the planner's core table plus the node-level ones here), validation with a reason,
and the default parameter files under config/."""
import math
import pathlib

from rcl_interfaces.msg import (
    FloatingPointRange,
    IntegerRange,
    ParameterDescriptor,
    SetParametersResult,
)

from spsoipf_ros.core.config import PARAMETERS, Spec, check_values

PACKAGE = 'spsoipf_ros'

PLANNER_NODE = {
    'control_frequency': Spec(10.0, 'Rate of the control loop [Hz]', 0.5, 200.0),
    'odom_timeout': Spec(0.5, 'Odometry older than this stops the robot [s]', 0.01, 60.0),
    'track_timeout': Spec(1.0, 'A track not refreshed for this long expires [s]', 0.01, 60.0),
    'track_velocity_smoothing': Spec(0.2, 'Low-pass factor of the track velocity estimate '
                                     '(1 = raw finite difference)', 0.01, 1.0),
    'track_velocity_window': Spec(1.0, 'Track velocities are fitted over this much history '
                                  '[s]', 0.0, 10.0),
    'max_tracks': Spec(2000, 'Tracks updated per obstacle message, the nearest to the robot '
                       '(chosen in numpy); 0 = all', 0, 1000000),
    'stamped': Spec(False, 'Publish cmd_vel as TwistStamped (ros2_control diff drive)'),
    'publish_swarm': Spec(True, 'Publish the swarm and the plan for RViz'),
}

FAKE_WORLD_NODE = {
    'scenario': Spec('', 'Scenario file to load (docs/scenario-format.md)'),
    'physics_step': Spec(0.02, 'Integration step [s] (at most 0.02)', 0.001, 0.02),
    'cmd_timeout': Spec(0.5, 'cmd_vel older than this stops the robot [s]', 0.01, 10.0),
    'lockstep': Spec(False, 'Advance simulated time only when the planner answers'),
    'lockstep_period': Spec(0.1, 'Simulated time advanced per cmd_vel in lockstep [s]',
                            0.001, 1.0),
    'lockstep_timeout': Spec(0.5, 'Wall time to wait for cmd_vel before advancing anyway '
                             'in lockstep [s]', 0.01, 60.0),
    'publish_rate': Spec(50.0, 'Rate of odom and obstacles outside lockstep [Hz]', 1.0, 500.0),
    'frame_id': Spec('odom', 'Frame of odometry and obstacles'),
    'child_frame_id': Spec('base_link', 'Child frame of odometry'),
    'trajectory_file': Spec('', 'Write the trajectory CSV here when a run ends ("" = no)'),
    'odom_noise': Spec(0.0, 'Fault: std of the noise on odometry position [m] and yaw [rad]',
                       0.0, 10.0),
    'track_noise': Spec(0.0, 'Fault: std of the noise on obstacle centres [m]', 0.0, 10.0),
    'track_dropout': Spec(0.0, 'Fault: probability a track is left out of a publication',
                          0.0, 1.0),
    'message_delay': Spec(0.0, 'Fault: delay of odometry and obstacle messages [s of '
                          'simulated time]', 0.0, 10.0),
    'cmd_loss': Spec(0.0, 'Fault: probability a cmd_vel is lost', 0.0, 1.0),
    'fault_seed': Spec(0, 'Seed of the injected faults', 0, 2 ** 31 - 1),
}


def descriptor(name, spec):
    d = ParameterDescriptor(name=name, description=spec.description)
    if spec.low is not None:
        if isinstance(spec.default, int) and not isinstance(spec.default, bool):
            d.integer_range = [IntegerRange(from_value=int(spec.low), to_value=int(spec.high),
                                            step=1)]
        else:
            d.floating_point_range = [FloatingPointRange(from_value=float(spec.low),
                                                         to_value=float(spec.high), step=0.0)]
    return d


def declare(node, table):
    """Declare every parameter of ``table`` on ``node``; returns {name: value}."""
    for name, spec in table.items():
        node.declare_parameter(name, spec.default, descriptor(name, spec))
    return {name: node.get_parameter(name).value for name in table}


def check_node_value(table, name, value):
    """Reason why ``value`` is bad for a node-level parameter, or None."""
    spec = table[name]
    if isinstance(spec.default, bool) or isinstance(spec.default, str):
        return None if isinstance(value, type(spec.default)) else \
            f'expected {type(spec.default).__name__}, got {value!r}'
    if not isinstance(value, (int, float)) or isinstance(value, bool) \
            or not math.isfinite(value):
        return f'expected a finite number, got {value!r}'
    if not spec.low <= value <= spec.high:
        return f'{value!r} is outside [{spec.low}, {spec.high}]'
    return None


def validator(current, node_table, core=True):
    """An on-set-parameters callback: checks the changed values (merged with ``current``,
    a dict of the values in force) and refuses the whole set with the reasons."""
    def on_set(params):
        merged = dict(current)
        merged.update({p.name: p.value for p in params})
        problems = {}
        for p in params:
            if p.name in node_table:
                reason = check_node_value(node_table, p.name, p.value)
                if reason:
                    problems[p.name] = reason
        if core:
            problems.update(check_values({k: v for k, v in merged.items() if k in PARAMETERS}))
        if problems:
            return SetParametersResult(
                successful=False,
                reason='; '.join(f'{k}: {v}' for k, v in sorted(problems.items())))
        return SetParametersResult(successful=True)
    return on_set


def default_params_file(name):
    """config/<name> installed under share/spsoipf_ros, or in the source tree; None if
    neither exists."""
    try:
        from ament_index_python.packages import get_package_share_directory
        share = pathlib.Path(get_package_share_directory(PACKAGE)) / 'config' / name
        if share.exists():
            return str(share)
    except (ImportError, LookupError, ValueError, OSError):   # not installed by colcon
        pass
    local = pathlib.Path(__file__).resolve().parents[2] / 'config' / name
    return str(local) if local.exists() else None


def with_default_params(args, name):
    """ROS args with ``--params-file config/<name>`` put first, so the user's own
    --params-file and -p options (later on the line) override it."""
    import sys
    args = list(sys.argv if args is None else args)
    path = default_params_file(name)
    if path is None:
        return args
    return args[:1] + ['--ros-args', '--params-file', path, '--'] + args[1:]
