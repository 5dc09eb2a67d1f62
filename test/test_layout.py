"""The package layout holds: every module imports only downward (its own package, or one
listed before it in LAYERS), no two modules import each other round a circle, and the
core imports nothing of ROS."""
import ast
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[1]
PACKAGE = ROOT / 'spsoipf_ros'
LAYERS = ['spsoipf_ros.cli', 'spsoipf_ros.core.base', 'spsoipf_ros.core.method',
          'spsoipf_ros.core.guidance', 'spsoipf_ros.core.perception', 'spsoipf_ros.core.pilot',
          'spsoipf_ros.core.sim', 'spsoipf_ros.ros', 'spsoipf_ros.tools', 'spsoipf_ros.bench']
"""From the bottom up (the order each package's ``__init__`` states)."""
ROS = ('rclpy', 'rosbags', 'mcap', 'geometry_msgs', 'nav_msgs', 'sensor_msgs', 'std_msgs',
       'visualization_msgs', 'diagnostic_msgs', 'trajectory_msgs', 'rcl_interfaces',
       'builtin_interfaces', 'rosgraph_msgs', 'std_srvs', 'ament_index_python')


def module_name(path, root=ROOT):
    parts = path.relative_to(root).with_suffix('').parts
    return '.'.join(parts[:-1] if parts[-1] == '__init__' else parts)


def imports(path, root=ROOT):
    """Every module ``path`` (under ``root``) imports, at any depth of its code, as absolute
    names."""
    name = module_name(path, root)
    package = name if path.name == '__init__.py' else name.rpartition('.')[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ''
            if node.level:
                up = package.split('.')[:len(package.split('.')) - node.level + 1]
                base = '.'.join(up + ([base] if base else []))
            found |= {base} | {f'{base}.{a.name}' for a in node.names}
    return found


def layer(name):
    """Index in LAYERS of the package ``name`` belongs to (None: the package's root)."""
    hits = [i for i, p in enumerate(LAYERS) if name == p or name.startswith(p + '.')]
    return hits[0] if hits else None


def project_graph():
    modules = {module_name(p): p for p in PACKAGE.rglob('*.py')}
    return {m: {i for i in imports(p) if i in modules and i != m} for m, p in modules.items()}


def test_every_module_belongs_to_a_layer():
    assert sorted(m for m in project_graph() if layer(m) is None) == ['spsoipf_ros',
                                                                     'spsoipf_ros.core']


def test_imports_only_go_down():
    up = [(m, i) for m, deps in project_graph().items() for i in deps
          if layer(m) is not None and layer(i) is not None and layer(i) > layer(m)]
    assert not up, up


def circles(graph):
    """The import circles of ``graph`` ({module: modules it imports}), each as a path."""
    state, found = {}, []

    def visit(m, path):
        state[m] = 'open'
        for i in sorted(graph.get(m, ())):
            if state.get(i) == 'open':
                found.append(path[path.index(i):] + [i])
            elif i not in state:
                visit(i, path + [i])
        state[m] = 'done'
    for m in sorted(graph):
        if m not in state:
            visit(m, [m])
    return found


def test_no_import_circles():
    graph = project_graph()
    assert not circles({m: {i for i in deps if layer(i) is not None}
                        for m, deps in graph.items()})


def test_the_core_imports_nothing_of_ros():
    core = [(module_name(p), i) for p in (PACKAGE / 'core').rglob('*.py') for i in imports(p)
            if i.split('.')[0] in ROS]
    assert not core, core


def test_the_checks_see_an_arrow_up_and_a_circle(tmp_path):
    base = tmp_path / 'spsoipf_ros' / 'core' / 'base'
    base.mkdir(parents=True)
    (base / 'a.py').write_text('from ..sim import world\nfrom . import b\n')
    got = imports(base / 'a.py', tmp_path)
    assert {'spsoipf_ros.core.sim.world', 'spsoipf_ros.core.base.b'} <= got
    assert layer('spsoipf_ros.core.sim.world') > layer('spsoipf_ros.core.base.a')
    assert circles({'a': {'b'}, 'b': {'c'}, 'c': {'a'}, 'd': {'a'}}) == [['a', 'b', 'c', 'a']]
