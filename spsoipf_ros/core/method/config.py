"""Planner configuration: every tunable of the core, with its unit, description and range.

``PARAMETERS`` is the single table the ROS node declares its parameters from, so names,
defaults, descriptions and ranges live here and nowhere else.
"""
import math
from dataclasses import dataclass, field, fields, make_dataclass, replace
from functools import cached_property

from ..base.kinematics import Limits
from .costs import TERMS

COST_TERMS = tuple(TERMS)
OPTIMIZERS = ('swarm', 'grid', 'gradient')


@dataclass(frozen=True)
class Spec:
    """One parameter: default, description and the closed range [low, high] it must lie in
    (numbers), or the values it may take (``choices``, strings)."""

    default: object
    description: str
    low: float = None
    high: float = None
    choices: tuple = None


PARAMETERS = {
    # robot and limits
    'robot_radius': Spec(0.2, 'Radius of the robot disc [m]', 0.0, 10.0),
    'min_linear_velocity': Spec(0.0, 'Lowest linear command v_min [m/s]', -5.0, 5.0),
    'max_linear_velocity': Spec(0.8, 'Highest linear command v_max [m/s] (a robot that only '
                                'turns is not supported: the speed and smoothness terms are '
                                'relative to it)', 0.01, 5.0),
    'max_angular_velocity': Spec(math.pi / 6, 'Largest |w| command w_max [rad/s]', 1e-3, 10.0),
    'max_linear_acceleration': Spec(1.0, 'Rate limit on v [m/s^2]; 0 = unbounded', 0.0, 100.0),
    'max_angular_acceleration': Spec(1.5, 'Rate limit on w [rad/s^2]; 0 = unbounded',
                                     0.0, 100.0),
    'goal_tolerance': Spec(0.2, 'Distance at which the goal counts as reached [m]', 0.01, 10.0),
    # optimiser
    'optimizer': Spec('swarm', 'How the command is chosen: swarm (SPSO), grid (a sampled '
                      'window of commands, as DWA) or gradient (down the potential field, no '
                      'search)',
                      choices=OPTIMIZERS),
    'particles': Spec(48, 'Swarm size', 1, 4096),
    'iterations': Spec(1, 'Swarm iterations per control tick (1 = one epoch per tick)', 1, 100),
    'c1': Spec(2.0, 'Cognitive coefficient c1 (eq. 11)', 0.0, 4.0),
    'c2': Spec(2.0, 'Social coefficient c2 (eq. 11)', 0.0, 4.0),
    'adaptive_inertia': Spec(True, 'APSO inertia from the evolutionary factor; else fixed'),
    'inertia': Spec(0.7, 'Fixed inertia weight when adaptive_inertia is false', 0.0, 1.0),
    'particle_speed_fraction': Spec(0.25, 'Particle velocity clamp, fraction of the bound '
                                    'width per iteration', 0.01, 1.0),
    'grid_v': Spec(7, 'Linear samples of the grid optimiser', 2, 101),
    'grid_w': Spec(11, 'Angular samples of the grid optimiser', 2, 101),
    'manoeuvres': Spec(True, 'Also score pursuit manoeuvres (drive to the target and stop '
                       'there, turning in place first or while driving; follow the '
                       'guidance path)'),
    'seed': Spec(0, 'Seed of the random generator', 0, 2 ** 31 - 1),
    # rollout
    'horizon': Spec(2.0, 'Rollout horizon [s]', 0.1, 20.0),
    'rollout_dt': Spec(0.1, 'Rollout step [s]; also the collision-check spacing', 0.01, 1.0),
    'safety_margin': Spec(0.05, 'Clearance below which the barrier counts a collision [m]',
                          0.0, 2.0),
    'track_uncertainty_gain': Spec(1.0, 'Obstacles are grown by this many standard '
                                   'deviations of their predicted centres, as the scatter '
                                   'of their observations about the fitted tracks gives '
                                   'them (0: off) [-]', 0.0, 10.0),
    'braking_check': Spec(True, 'Publish only commands the robot can brake from (held one '
                          'period, then ramped to zero at the acceleration limits) keeping '
                          'braking_margin from every predicted obstacle, grown by its '
                          'uncertainty, and the walls; else the best-scoring one that can, '
                          'else the hardest braking (passive safety)'),
    'braking_margin': Spec(0.02, 'Clearance the braking check keeps [m]', 0.0, 1.0),
    'hold_at_rest': Spec(True, 'A robot at rest stays at rest (turning in place at most) '
                         'while a moving obstacle passes close by, rather than set off on a '
                         'rollout that does not keep safety_margin: when that obstacle\'s '
                         'predicted path (its mean, not grown) comes within safety_margin '
                         'of the robot standing where it is, and overlaps it by no more '
                         'than hold_at_rest_overlap, within the evasion window'),
    'hold_at_rest_overlap': Spec(0.02, 'How far a passing obstacle\'s mean predicted disc '
                                 'may overlap the robot at rest for hold_at_rest to keep it '
                                 'there: about the tracks\' position error [m]', 0.0, 0.5),
    'max_obstacles': Spec(0, 'Nearest tracks considered per tick; 0 = all', 0, 100000),
    # potentials
    'attraction_gain': Spec(1.0, 'eps of eq. 2 [1/m^2]', 1e-6, 1e6),
    'attraction_switch_distance': Spec(2.0, 'd_goal of eq. 2: quadratic inside, conic '
                                       'outside [m]', 1e-3, 1e3),
    'repulsion_gain': Spec(0.02, 'eta of eq. 4 [m^2]', 0.0, 1e6),
    'repulsion_goal_power': Spec(2.0, 'n of eq. 4 (0 = classic potential without the goal '
                                 'factor)', 0.0, 10.0),
    'repulsion_goal_cap': Spec(2.0, 'The goal factor is min(rho_g, cap)^n [m]', 1e-3, 1e3),
    'min_clearance': Spec(0.01, 'Clearance floor rho_min of the repulsion [m]', 1e-6, 1.0),
    'influence_lookahead': Spec(1.0, 'Look-ahead T of eq. 8 [s]', 0.0, 20.0),
    'influence_margin': Spec(0.5, 'Margin d01 of eq. 8 [m]', 0.0, 20.0),
    'max_obstacle_speed': Spec(0.0, 'Known bound on obstacle speed for eq. 8 [m/s]; '
                               '0 = unknown', 0.0, 20.0),
    'fixed_influence_distance': Spec(0.0, 'If > 0, d0 for every obstacle instead of eq. 8 '
                                     '[m]', 0.0, 100.0),
    'proximity_distance': Spec(1.0, 'Clearance beyond which the proximity term is 0 [m]',
                               1e-3, 100.0),
    'people_distance': Spec(0.5, 'Clearance to a moving obstacle or a robot of the fleet '
                            'beyond which the people term is 0 [m]', 1e-3, 10.0),
    'keep_right_distance': Spec(2.0, 'Clearance to an oncoming mover beyond which the '
                                'passing rule (keep_right) is 0 [m]', 1e-3, 20.0),
    'evasion_horizon': Spec(3.0, 'How long after the rollout horizon the evasion term '
                            'looks for an obstacle reaching the robot standing where the '
                            'rollout ends [s]',
                            0.1, 30.0),
    'evasion_restart_time': Spec(2.0, 'How much longer the evasion term looks for an '
                                 'obstacle reaching the robot for a rollout that ends at '
                                 'rest than for one that ends at top speed (in proportion '
                                 'between): the time a stopped robot needs to turn and get '
                                 'going out of the way [s]', 0.0, 30.0),
    'line_of_sight_epsilon': Spec(0.01, 'eps0 of eq. 10 [m^2]', 1e-9, 10.0),
    # global guidance, progress and recovery
    'guidance': Spec(True, 'Attract along a shortest path through the static world instead '
                     'of straight at the goal'),
    'guidance_lookahead': Spec(1.5, 'Distance along the guidance path to the point the '
                               'attraction pulls to [m]', 0.1, 20.0),
    'guidance_resolution': Spec(0.1, 'Cell size of the guidance path search [m]', 0.02, 1.0),
    'guidance_window': Spec(20.0, 'The guidance searches no farther than this from the '
                            'robot [m]; a goal beyond is aimed at through the edge of that '
                            'window, the world beyond taken as free (bounded time and '
                            'memory for far goals)', 10.0, 1e6),
    'guidance_margin': Spec(0.1, 'Clearance the guidance path keeps beyond the robot radius '
                            'where it can [m]', 0.0, 5.0),
    'guidance_replan_period': Spec(5.0, 'Replan the guidance path at least this often, '
                                   'from where the robot is (new goals, obstacles coming '
                                   'or going or drifting, straying from the path replan '
                                   'sooner) [s]', 0.05, 600.0),
    'guidance_deviation': Spec(1.0, 'Replan when the robot is this far off the path [m]',
                               0.05, 100.0),
    'guidance_budget': Spec(0.2, 'Share of a core the guidance search may take: after a '
                            'search of T seconds the next waits T (1 - share) / share, but '
                            'for a new goal, obstacles coming or going, or a stall [-]',
                            0.01, 1.0),
    'guidance_cost_to_go': Spec(True, 'Attract down the guidance\'s cost-to-go field; false: '
                                'towards the farthest path point in sight, scored by the '
                                'distance through it and along the rest of the path'),
    'static_reach_from_path': Spec(True, 'With guidance, cap the influence distance d0 of '
                                   'the walls and still obstacles at the clearance the '
                                   'path keeps over the horizon ahead, so the sides of a '
                                   'passage it takes do not close it'),
    'external_plan_timeout': Spec(2.0, 'A path received on plan guides instead of our own '
                                  'for this long [s]', 0.01, 3600.0),
    # fleets
    'fleet_priority': Spec('name', 'Who yields between robots sharing intents: none (each '
                           'predicts the other along its intent), or name (a robot predicts '
                           'a peer whose name sorts after its own, numbers by value, as '
                           'standing where it is: that peer yields to it)',
                           choices=('none', 'name')),
    'intent_timeout': Spec(0.5, 'A peer\'s intent is used for this long after it was made [s]',
                           0.01, 10.0),
    'intent_gate': Spec(0.5, 'Largest distance between where an intent puts its robot now '
                        'and the track it is matched to [m]', 0.01, 5.0),
    'fleet_roundabout': Spec(1.5, 'Where the intents of two or more peers cross its course '
                             'ahead, a robot aims this far [m] to the right of where they '
                             'cross, keeping the crowd on its left as at a roundabout, '
                             'instead of along the guidance, and gives none of them '
                             'priority meanwhile; 0: off', 0.0, 10.0),
    'static_speed': Spec(0.05, 'A track slower than this counts as standing still [m/s]',
                         0.0, 10.0),
    'static_time': Spec(0.3, 'A track still for this long joins the static world [s]',
                        0.0, 600.0),
    'blocked_timeout': Spec(20.0, 'No progress for this long gives status blocked and stops; '
                            'a third of it replans, two thirds rotate towards the path [s]',
                            0.5, 3600.0),
    'progress_distance': Spec(0.3, 'Getting this much closer to the goal (along the guidance '
                              'path) counts as progress [m]', 0.01, 10.0),
    # cost terms
    'cost_terms': Spec(['attraction', 'repulsion', 'kinematic', 'speed', 'smoothness',
                        'heading', 'barrier', 'people', 'evasion'],
                       'Cost terms summed into the objective, from: ' + ', '.join(COST_TERMS)),
    'attraction_weight': Spec(1.0, 'Weight of the attractive potential', 0.0, 1e9),
    'repulsion_weight': Spec(1.0, 'Weight of the repulsive potential', 0.0, 1e9),
    'kinematic_weight': Spec(1.0, 'Weight of the line-of-sight-rate penalty (eq. 9-10)',
                             0.0, 1e9),
    'speed_weight': Spec(1.0, 'Weight of the preferred-speed term', 0.0, 1e9),
    'smoothness_weight': Spec(0.3, 'Weight of the command-change term', 0.0, 1e9),
    'heading_weight': Spec(1.0, 'Weight of facing the goal at the rollout end', 0.0, 1e9),
    'barrier_weight': Spec(1000.0, 'Weight of the collision barrier', 0.0, 1e12),
    'goal_distance_weight': Spec(1.0, 'Weight of the plain goal distance (mere PSO)', 0.0, 1e9),
    'proximity_weight': Spec(1.0, 'Weight of the obstacle-proximity term (DWA)', 0.0, 1e9),
    'people_weight': Spec(0.5, 'Weight of the distance kept to moving obstacles and fleet '
                          'robots', 0.0, 1e9),
    'keep_right_weight': Spec(1.0, 'Weight of the passing rule: oncoming movers are passed '
                              'on the robot\'s left, by veering right', 0.0, 1e9),
    'evasion_weight': Spec(4.0, 'Weight of the time to collision with the robot at rest at '
                           'the rollout end', 0.0, 1e9),
}


class _PlannerConfigMethods:
    """Behaviour of :class:`PlannerConfig`, whose fields are generated from PARAMETERS."""

    def __post_init__(self):
        object.__setattr__(self, 'cost_terms', tuple(self.cost_terms))
        for name, problem in check_values({f.name: getattr(self, f.name)
                                           for f in fields(self)}).items():
            raise ValueError(f'{name}: {problem}')

    @cached_property
    def limits(self):
        """The kinematic :class:`Limits` (0 acceleration = unbounded)."""
        return Limits(float(self.min_linear_velocity), float(self.max_linear_velocity),
                      float(self.max_angular_velocity),
                      float(self.max_linear_acceleration or math.inf),
                      float(self.max_angular_acceleration or math.inf))

    def weight(self, term):
        """Weight of a cost term by name."""
        return getattr(self, f'{term}_weight')

    def with_values(self, **values):
        """A copy with some values changed (validated)."""
        return replace(self, **values)


PlannerConfig = make_dataclass(
    'PlannerConfig',
    [(name, type(spec.default),
      field(default=tuple(spec.default) if isinstance(spec.default, list) else spec.default))
     for name, spec in PARAMETERS.items()],
    bases=(_PlannerConfigMethods,), frozen=True, namespace={'__module__': __name__})
PlannerConfig.__doc__ = """Values of :data:`PARAMETERS` (one field each); see there for units."""


def check_value(name, value):
    """Reason why ``value`` is not acceptable for parameter ``name``, or None if it is."""
    spec = PARAMETERS.get(name)
    if spec is None:
        return 'unknown parameter'
    kind = type(spec.default)
    if kind is bool:
        return None if isinstance(value, bool) else f'expected true/false, got {value!r}'
    if kind is list:
        if not isinstance(value, (list, tuple)) or not all(isinstance(v, str) for v in value):
            return f'expected a list of names, got {value!r}'
        unknown = [v for v in value if v not in COST_TERMS]
        if unknown:
            return f'unknown cost term(s) {unknown}; known: {", ".join(COST_TERMS)}'
        return None
    if kind is str:
        if value not in spec.choices:
            return f'expected one of {", ".join(spec.choices)}, got {value!r}'
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return f'expected a number, got {value!r}'
    if kind is int and not float(value).is_integer():
        return f'expected an integer, got {value!r}'
    if not math.isfinite(value):
        return f'must be finite, got {value!r}'
    if value < spec.low or value > spec.high:
        return f'{value!r} is outside [{spec.low}, {spec.high}]'
    return None


def check_values(values):
    """Map of parameter name -> reason for every unacceptable entry of ``values``,
    including constraints between parameters (v_min <= v_max)."""
    problems = {n: p for n, p in ((n, check_value(n, v)) for n, v in values.items()) if p}
    lo = values.get('min_linear_velocity', PARAMETERS['min_linear_velocity'].default)
    hi = values.get('max_linear_velocity', PARAMETERS['max_linear_velocity'].default)
    if not problems and lo > hi:
        problems['min_linear_velocity'] = f'{lo} > max_linear_velocity {hi}'
    return problems
