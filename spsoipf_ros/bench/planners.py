"""The benchmark's planners: each a parameter file config/planners/<name>.yaml for the one
planner node (overrides of config/planner.yaml), so plumbing, limits and timing are shared."""
import pathlib

import yaml

from spsoipf_ros.ros.parameters import default_params_file, node_section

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
    """{parameter: value} the planner ``name`` sets on the planner node."""
    data = yaml.safe_load(pathlib.Path(planner_file(name)).read_text())
    return node_section(data, 'spsoipf_planner')
