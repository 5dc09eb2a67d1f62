"""The benchmark's planners: each a parameter file config/planners/<name>.yaml for the one
planner node (overrides of config/planner.yaml), so plumbing, limits and timing are shared."""
import functools
import pathlib

import yaml

from spsoipf_ros.ros.parameters import (
    PLANNER_NODE,
    checked_planner_values,
    default_params_file,
    node_section,
)

PLANNERS = ('spsoipf', 'spsoipf_local', 'spsoipf_unchecked', 'pso', 'ipf', 'pso_pf', 'apf', 'dwa',
            'dwa_guided')


def planner_file(name):
    """Path of the parameter file of planner ``name``; ValueError naming the known ones."""
    path = default_params_file(f'planners/{name}.yaml')
    if path is None:
        known = sorted(p.stem for p in pathlib.Path(
            default_params_file('planners/spsoipf.yaml')).parent.glob('*.yaml'))
        raise ValueError(f'planner {name!r}: no config/planners/{name}.yaml; known: '
                         f'{", ".join(known)}')
    return path


def planner_overrides(name):
    """{parameter: value} the planner ``name`` sets on the planner node: its file's, and
    for a variant ``NAME:param=value,param=value`` (``spsoipf:control_frequency=20``) those
    values over them (YAML scalars). ValueError naming what is wrong."""
    base, _, variant = name.partition(':')
    data = yaml.safe_load(pathlib.Path(planner_file(base)).read_text())
    values = dict(node_section(data, 'spsoipf_planner'))
    for item in filter(None, variant.split(',')):
        key, eq, text = (part.strip() for part in item.partition('='))
        if not eq or not key or not text:
            raise ValueError(f'planner {name!r}: {item!r} is not param=value')
        values[key] = yaml.safe_load(text)
    return checked_planner_values(values, f'planner {name!r}: ')


@functools.lru_cache(maxsize=None)
def control_period(name):
    """The control period [s] of planner ``name`` (its control_frequency, else the planner
    node's default); read once per name (the report asks for every row)."""
    return 1.0 / float(planner_overrides(name).get(
        'control_frequency', PLANNER_NODE['control_frequency'].default))
