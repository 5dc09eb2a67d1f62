"""Console entry points of the nodes: init with the default parameter file, spin, clean up."""
import signal

import rclpy
from rclpy.exceptions import InvalidParameterValueException
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.signals import SignalHandlerOptions

from spsoipf_ros.ros.parameters import with_default_params

POLL = 0.1
"""Longest wait [s] of one spin before the loop looks for a stop request."""


def spin_node(node_class, params_file, args=None):
    """Run ``node_class()`` until Ctrl-C or SIGTERM, with config/<params_file> loaded
    first. rclpy's own signal handlers are not installed, so on a signal the context is
    still up and a node with ``on_shutdown()`` (the planner: publish a zero command) can
    still publish. A signal only sets a flag the spin loop reads between callbacks (an
    exception raised from the handler could land inside rclpy's native code, which turned
    it into a RuntimeError: the node died without its zero command). Returns a process
    exit code (1 when the node refused its configuration)."""
    rclpy.init(args=with_default_params(args, params_file),
               signal_handler_options=SignalHandlerOptions.NO)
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
    except (ValueError, InvalidParameterValueException) as exc:   # bad parameters/scenario
        print(f'{node_class.__name__}: {exc}')
        return 1
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return 0
