"""Console entry points of the nodes: init with the default parameter file, spin, clean up."""
import signal
import sys

import rclpy
from rclpy.exceptions import ParameterException
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.impl.implementation_singleton import rclpy_implementation
from rclpy.signals import SignalHandlerOptions

from spsoipf_ros.cli import BAD_INPUT, USAGE, one_line
from spsoipf_ros.ros.parameters import with_default_params

RCLError = rclpy_implementation.RCLError

POLL = 0.1
"""Longest wait [s] of one spin before the loop looks for a stop request."""


def spin_node(node_class, params_file, prog, args=None):
    """Run ``node_class()`` until Ctrl-C or SIGTERM, with config/<params_file> loaded
    first (``prog``: the console script's name, for its messages). rclpy's own signal
    handlers are not installed, so on a signal the context is still up and a node with
    ``on_shutdown()`` (the planner: publish a zero command) can still publish. A signal
    only sets a flag the spin loop reads between callbacks (an exception raised from the
    handler could land inside rclpy's native code, which turned it into a RuntimeError:
    the node died without its zero command). Returns a process exit code: 2, with one
    line saying why, when the node refused its configuration (a bad parameter, parameter
    file or scenario: spsoipf_ros.cli)."""
    try:
        rclpy.init(args=with_default_params(args, params_file),
                   signal_handler_options=SignalHandlerOptions.NO)
    except RCLError as exc:                      # e.g. a --params-file it cannot parse
        print(f'{prog}: error: {one_line(exc)}', file=sys.stderr)
        return USAGE
    stop = []
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda signum, frame: stop.append(signum))
    node = None
    try:
        node = node_class()
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        while not stop:
            executor.spin_once(timeout_sec=POLL)
        if hasattr(node, 'on_shutdown'):
            node.on_shutdown()
    except ExternalShutdownException:
        pass
    except (*BAD_INPUT, ParameterException) as exc:       # bad parameters or scenario
        print(f'{prog}: error: {one_line(exc)}', file=sys.stderr)
        return USAGE
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return 0
