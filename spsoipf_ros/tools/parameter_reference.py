"""The parameter reference page, docs/parameters.md, generated from the Spec tables.

``spsoipf-param-reference [--check FILE]`` prints it (or, with ``--check``, exits 1 when
FILE differs from it: the test keeps the page true).
"""
import argparse
import pathlib
import sys

from spsoipf_ros.cli import console
from spsoipf_ros.core.method.config import PARAMETERS
from spsoipf_ros.ros.parameters import FAKE_WORLD_NODE, PLANNER_NODE

HEADER = """# Parameter reference

Every parameter of the two nodes, as `ros2 param describe` gives it: default, range (or
choices) and description. Generated from the tables in `spsoipf_ros/core/method/config.py` and
`spsoipf_ros/ros/parameters.py` by `spsoipf-param-reference > docs/parameters.md`; the
defaults the nodes load are in `config/planner.yaml` and `config/fake_world.yaml`.
"""


def _range(spec):
    if spec.choices:
        return ', '.join(f'`{c}`' for c in spec.choices)
    if spec.low is None:
        return ''
    return f'[{spec.low:g}, {spec.high:g}]'


def _default(value):
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, float):
        return f'{value:g}'
    if isinstance(value, list):
        return '[' + ', '.join(value) + ']'
    return str(value) if value != '' else '""'


def table(specs):
    lines = ['| parameter | default | range | description |', '|---|---|---|---|']
    for name, spec in specs.items():
        text = spec.description.replace('|', '\\|')
        lines.append(f'| `{name}` | `{_default(spec.default)}` | {_range(spec)} | {text} |')
    return '\n'.join(lines)


def reference():
    """The page's Markdown."""
    return '\n'.join([HEADER, '## `planner` (node `spsoipf_planner`): the method',
                      '', table(PARAMETERS), '',
                      '## `planner`: the node (inputs, laser, timing)', '',
                      table(PLANNER_NODE), '',
                      '## `fake_world` (node `fake_world`)', '', table(FAKE_WORLD_NODE), ''])


@console('spsoipf-param-reference')
def main(argv=None):
    ap = argparse.ArgumentParser(prog='spsoipf-param-reference',
                                 description=__doc__.splitlines()[0])
    ap.add_argument('--check', metavar='FILE', help='exit 1 if FILE is not the reference')
    a = ap.parse_args(argv)
    if a.check:
        if pathlib.Path(a.check).read_text() != reference():
            print(f'{a.check} is stale: regenerate it with spsoipf-param-reference > '
                  f'{a.check}', file=sys.stderr)
            return 1
        return 0
    sys.stdout.write(reference())
    return 0


if __name__ == '__main__':
    sys.exit(main())
