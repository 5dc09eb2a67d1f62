"""The one place that declares node parameters: descriptions and ranges from the Spec
tables (the planner's core table plus the node-level ones here), validation with a reason,
and the default parameter files under config/."""
import difflib
import math
import pathlib

import yaml
from rcl_interfaces.msg import (
    FloatingPointRange,
    IntegerRange,
    ParameterDescriptor,
    SetParametersResult,
)

from spsoipf_ros.core.method.config import PARAMETERS, Spec, check_values
from spsoipf_ros.core.perception.laser import PRESETS
from spsoipf_ros.core.sim.closed_loop import PERCEPTIONS

PACKAGE = 'spsoipf_ros'

PLANNER_NODE = {
    'control_frequency': Spec(10.0, 'Rate of the control loop [Hz]', 0.5, 200.0),
    'odom_timeout': Spec(0.5, 'Odometry older than this stops the robot [s]', 0.01, 60.0),
    'track_timeout': Spec(1.0, 'A track not refreshed for this long expires [s]', 0.01, 60.0),
    'track_velocity_smoothing': Spec(0.2, 'Low-pass factor of the track velocity estimate '
                                     '(1 = raw finite difference)', 0.01, 1.0),
    'track_velocity_window': Spec(1.0, 'Track velocities are fitted over this much history '
                                  '[s]', 0.0, 10.0),
    'track_settle_time': Spec(3.0, 'A track whose fitted centre keeps within 0.2 m (and 3 of '
                              'its standard deviations) of one point this long, its speed not '
                              'measurably above static_speed, stands still [s]', 0.5, 600.0),
    'max_tracks': Spec(2000, 'Tracks updated per obstacle message, the nearest to the robot '
                       '(chosen in numpy); 0 = all', 0, 1000000),
    'laser_x': Spec(0.0, 'Laser position ahead of the base frame origin [m]', -10.0, 10.0),
    'laser_y': Spec(0.0, 'Laser position left of the base frame origin [m]', -10.0, 10.0),
    'laser_yaw': Spec(0.0, 'Laser yaw in the base frame [rad] (pi: mounted backwards)',
                      -math.pi, math.pi),
    'scan_max_age': Spec(0.5, 'A scan whose stamp is further than this from the clock, or '
                         'outside the odometry history, is dropped [s]', 0.01, 10.0),
    'scan_range_noise': Spec(0.03, 'Range noise of the laser, sigma [m] (segmentation '
                             'breakpoints)', 0.0, 1.0),
    'max_circle_diameter': Spec(1.2, 'Widest group of returns tracked as a circle; wider '
                                'ones are walls [m]', 0.05, 10.0),
    'leg_merge_distance': Spec(0.3, 'Narrow groups (legs) closer than this are one circle '
                               '[m]; 0 = never', 0.0, 2.0),
    'scan_measurement_noise': Spec(0.05, 'Kalman filter: noise of a circle centre [m]',
                                   0.001, 1.0),
    'scan_accel_noise': Spec(0.5, 'Kalman filter: white-acceleration spectral density '
                             '[m^2/s^3]', 0.001, 100.0),
    'scan_confirm_hits': Spec(3, 'Scans a laser track needs before it is confirmed', 1, 100),
    'scan_hidden_timeout': Spec(3.0, 'A laser track out of the laser\'s view (behind the '
                                'robot, occluded) coasts this long [s]', 0.0, 60.0),
    'scan_settle_time': Spec(3.0, 'A laser track whose centre keeps within 0.2 m of one '
                             'point this long stands still, whatever its motion evidence '
                             '[s]', 0.5, 600.0),
    'local_map': Spec(True, 'Build a rolling occupancy grid from the laser returns that are '
                      'no circle (false: the laser gives tracks only, a map the walls)'),
    'local_map_size': Spec(12.0, 'Side of the rolling occupancy grid round the robot [m]',
                           1.0, 200.0),
    'local_map_resolution': Spec(0.05, 'Cell size of the rolling occupancy grid [m]',
                                 0.01, 1.0),
    'guidance_in_background': Spec(True, 'Run the guidance search in a worker process, so '
                                   'the control tick never waits for one (false: inline, '
                                   'as the pure closed loop does); takes effect at the next '
                                   'start'),
    'stamped': Spec(False, 'Publish cmd_vel as TwistStamped (ros2_control diff drive)'),
    'publish_swarm': Spec(True, 'Publish the swarm and the plan for RViz'),
    'share_intents': Spec(True, 'Fleets: publish the planned path on intents_topic and '
                          'predict the peers publishing theirs along them (core.pilot.intents); '
                          'takes effect at the next start'),
    'intents_topic': Spec('/fleet/intents', 'The topic the planners of a fleet share their '
                          'intents on (trajectory_msgs/MultiDOFJointTrajectory); takes '
                          'effect at the next start'),
    'robot_id': Spec('', 'This robot\'s id in the intents (its priority among the fleet\'s, '
                     'by name); "" = the node\'s namespace without slashes, or the node name '
                     'in the root namespace'),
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
    'trajectory_file': Spec('', 'Write the trajectory CSV here when a run ends ("" = no; '
                            'with per_goal_runs, run N goes to <stem>_N.csv)'),
    'per_goal_runs': Spec(True, 'Each goal on goal_pose starts a run from where the robot '
                          'is, its time limit counted from then, and the world runs on '
                          'after an outcome (the outcome latched); false: one run from '
                          'start-up to the scenario\'s goal, after which the world stops, '
                          'as the benchmark runs it'),
    'odom_noise': Spec(0.0, 'Fault: std of the noise on odometry position [m] and yaw [rad]',
                       0.0, 10.0),
    'track_noise': Spec(0.0, 'Fault: std of the noise on obstacle centres [m]', 0.0, 10.0),
    'track_dropout': Spec(0.0, 'Fault: probability a track is left out of a publication',
                          0.0, 1.0),
    'message_delay': Spec(0.0, 'Fault: delay of odometry and obstacle messages [s of '
                          'simulated time]', 0.0, 10.0),
    'cmd_loss': Spec(0.0, 'Fault: probability a cmd_vel is lost', 0.0, 1.0),
    'perception': Spec('tracks', 'What the world tells the robot: tracks (obstacles as a '
                       'MarkerArray, and the map), scan (only a simulated laser) or both',
                       choices=PERCEPTIONS),
    'scan_preset': Spec('', 'A laser to simulate by name (hokuyo: 270 deg, 720 beams, '
                        '0.1-30 m, 10 Hz; lds01: TurtleBot3 LDS-01, 360 deg, 360 beams, '
                        '0.12-3.5 m, 5 Hz); "" = the scan_* parameters',
                        choices=('',) + tuple(PRESETS)),
    'scan_rate': Spec(10.0, 'Scans a second [Hz]', 0.1, 100.0),
    'scan_fov': Spec(270.0, 'Field of view of the laser [deg], centred ahead', 1.0, 360.0),
    'scan_beams': Spec(720, 'Beams per scan', 2, 100000),
    'scan_range_min': Spec(0.1, 'Nearest range the laser reads [m]', 0.0, 100.0),
    'scan_range_max': Spec(30.0, 'Farthest range the laser reads [m]', 0.01, 1000.0),
    'scan_noise': Spec(0.01, 'Gaussian range noise of the laser, sigma [m]', 0.0, 10.0),
    'scan_dropout': Spec(0.0, 'Fault: fraction of beams returning nothing', 0.0, 1.0),
    'laser_frame': Spec('laser', 'Frame of the scans (the laser sits at the robot centre)'),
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
    if spec.choices is not None and value not in spec.choices:
        return f'expected one of {", ".join(map(repr, spec.choices))}, got {value!r}'
    if isinstance(spec.default, bool) or isinstance(spec.default, str):
        return None if isinstance(value, type(spec.default)) else \
            f'expected {type(spec.default).__name__}, got {value!r}'
    if not isinstance(value, (int, float)) or isinstance(value, bool) \
            or not math.isfinite(value):
        return f'expected a finite number, got {value!r}'
    if not spec.low <= value <= spec.high:
        return f'{value!r} is outside [{spec.low}, {spec.high}]'
    return None


ROS_PARAMETERS = ('use_sim_time',)
"""Parameters rclpy declares on every node that the planner's overrides may set."""


def problems(changed, merged, node_table, core=True):
    """{name: reason} for the values of ``changed`` ({name: value}) that ``node_table``
    refuses, and, with ``core``, for the core parameters of ``merged`` (the values that
    would be in force: constraints between parameters are checked on all of them)."""
    found = {name: check_node_value(node_table, name, value)
             for name, value in changed.items() if name in node_table}
    if core:
        found.update(check_values({k: v for k, v in merged.items() if k in PARAMETERS}))
    return {k: v for k, v in found.items() if v}


def reasons(found):
    """The reasons of ``problems`` on one line, by name."""
    return '; '.join(f'{k}: {v}' for k, v in sorted(found.items()))


def checked_planner_values(values, where=''):
    """``values`` ({name: value}) for the planner node, checked before a node is made of
    them: a whole number for a float parameter becomes a float (20 Hz is 20.0). ValueError,
    its message prefixed by ``where``, naming every unknown name (with the nearest known
    one) and every bad value."""
    out, unknown = {}, {}
    for name, value in values.items():
        spec = PARAMETERS.get(name) or PLANNER_NODE.get(name)
        if spec is None and name not in ROS_PARAMETERS:
            near = difflib.get_close_matches(name, [*PARAMETERS, *PLANNER_NODE], 1)
            unknown[name] = 'no such planner parameter' + (
                f' (did you mean {near[0]}?)' if near else '')
            continue
        if spec is not None and isinstance(spec.default, float) and type(value) is int:
            value = float(value)
        out[name] = value
    found = {**problems(out, out, PLANNER_NODE), **unknown}
    if found:
        raise ValueError(where + reasons(found))
    return out


def validator(current, node_table, core=True):
    """An on-set-parameters callback: checks the changed values (merged with ``current``,
    a dict of the values in force) and refuses the whole set with the reasons."""
    def on_set(params):
        changed = {p.name: p.value for p in params}
        found = problems(changed, {**current, **changed}, node_table, core)
        if found:
            return SetParametersResult(successful=False, reason=reasons(found))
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


def node_section(data, node_name):
    """The ros__parameters of ``node_name`` in a loaded parameter file: under
    ``/**/<node_name>`` (the key our files use: the node in any namespace, a fleet's),
    ``<node_name>`` (the root namespace only) or ``/**`` (every node); {} if none."""
    data = data or {}
    for key in (f'/**/{node_name}', node_name, f'/{node_name}', '/**'):
        if key in data:
            return dict((data[key] or {}).get('ros__parameters') or {})
    return {}


def node_file_parameters(name, node_name):
    """The ros__parameters of ``node_name`` in config/<name> as a dict."""
    path = default_params_file(name)
    if path is None:
        return {}
    return node_section(yaml.safe_load(pathlib.Path(path).read_text()), node_name)


def with_default_params(args, name):
    """ROS args with ``--params-file config/<name>`` put first, so the user's own
    --params-file and -p options (later on the line) override it."""
    import sys
    args = list(sys.argv if args is None else args)
    path = default_params_file(name)
    if path is None:
        return args
    return args[:1] + ['--ros-args', '--params-file', path, '--'] + args[1:]
