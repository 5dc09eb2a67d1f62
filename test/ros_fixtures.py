"""Shared helpers for in-process ROS tests: a private Context and ROS domain per test,
discovery on localhost only, bounded waits."""
import contextlib
import itertools
import os
import time

import rclpy
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor

os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
_WORKER = os.environ.get('PYTEST_XDIST_WORKER', 'gw0')[2:]
_SPAN = 200 // max(1, int(os.environ.get('PYTEST_XDIST_WORKER_COUNT', '1')))
"""Domains 1..200 are split between the xdist workers, one range each: two tests running
at once never share a domain (with ranges offset by the process id alone they could, and
one test's fleet then heard another's intents)."""
_domains = itertools.count((os.getpid() * 7) % _SPAN)


def next_domain():
    """A ROS domain for one test, in this worker's own range of 1..200."""
    worker = int(_WORKER) if _WORKER.isdigit() else 0
    return 1 + worker * _SPAN + next(_domains) % _SPAN


@contextlib.contextmanager
def ros_context():
    """(context, executor, domain id) torn down on exit."""
    context = Context()
    domain = next_domain()
    rclpy.init(context=context, domain_id=domain)
    executor = SingleThreadedExecutor(context=context)
    try:
        yield context, executor, domain
    finally:
        executor.shutdown()
        rclpy.try_shutdown(context=context)


def spin_until(executor, predicate, timeout=10.0):
    """Spin until predicate() is true or ``timeout`` [s] passes; returns predicate()."""
    deadline = time.monotonic() + timeout
    while not predicate() and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.02)
    return predicate()


@contextlib.contextmanager
def planner_rig(probe_factory, ready, node_kwargs=None, **params):
    """A planner node (with parameter overrides ``params``, and ``node_kwargs`` for
    PlannerNode) and a probe node (``probe_factory(context, executor)``, with a ``node``)
    in one executor, once ``ready(probe)`` holds: (planner, probe, executor), torn down on
    exit."""
    from rclpy.parameter import Parameter

    from spsoipf_ros.ros.planner_node import PlannerNode
    with ros_context() as (context, executor, domain):
        planner = PlannerNode(context=context, parameter_overrides=[
            Parameter(k, value=v) for k, v in params.items()], **(node_kwargs or {}))
        executor.add_node(planner)
        probe = probe_factory(context, executor)
        assert spin_until(executor, lambda: ready(probe))
        try:
            yield planner, probe, executor
        finally:
            planner.destroy_node()
            probe.node.destroy_node()
