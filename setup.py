from glob import glob

from setuptools import find_packages, setup

PACKAGE = 'spsoipf_ros'

setup(
    name=PACKAGE,
    version='0.2.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', [f'resource/{PACKAGE}']),
        (f'share/{PACKAGE}', ['package.xml']),
        (f'share/{PACKAGE}/config', glob('config/*.yaml') + glob('config/*.rviz')),
        (f'share/{PACKAGE}/config/planners', glob('config/planners/*.yaml')),
        (f'share/{PACKAGE}/config/examples', glob('config/examples/*.yaml')),
        (f'share/{PACKAGE}/scenarios', glob('scenarios/*.yaml')),
        (f'share/{PACKAGE}/scenarios/barn', glob('scenarios/barn/*.yaml')),
        (f'share/{PACKAGE}/scenarios/dense_crowd', glob('scenarios/dense_crowd/*.yaml')),
        (f'share/{PACKAGE}/scenarios/fleet', glob('scenarios/fleet/*.yaml')),
        (f'share/{PACKAGE}/scenarios/barn_scattered', glob('scenarios/barn_scattered/*.yaml')),
    ],
    install_requires=['setuptools', 'numpy', 'pyyaml'],
    zip_safe=True,
    maintainer='spsoipf_ros developers',
    maintainer_email='dev@spsoipf-ros.invalid',
    description='SPSO-IPF local navigator for ROS 2 Jazzy',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'planner = spsoipf_ros.ros.planner_node:main',
            'fake_world = spsoipf_ros.ros.fake_world_node:main',
            'send_goal = spsoipf_ros.ros.send_goal:main',
            'spsoipf-run = spsoipf_ros.tools.spsoipf_run:main',
            'spsoipf-replay = spsoipf_ros.tools.replay:main',
            'spsoipf-param-reference = spsoipf_ros.tools.parameter_reference:main',
            'spsoipf-bench = spsoipf_ros.bench.run_bench:main',
            'spsoipf-bench-vs-oracle = spsoipf_ros.bench.report:main',
            'spsoipf-make-suite = spsoipf_ros.bench.make_suite:main',
            'spsoipf-step-bench = spsoipf_ros.bench.step_timing:main',
            'spsoipf-scan-bench = spsoipf_ros.bench.scan_bench:main',
            'spsoipf-load-bench = spsoipf_ros.bench.load:main',
        ],
    },
)
