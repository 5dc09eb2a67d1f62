"""Console entry points of the nodes: init with the default parameter file, spin, clean up."""
import signal
import time

import rclpy
from rclpy.exceptions import InvalidParameterValueException
from rclpy.executors import ExternalShutdownException
from rclpy.signals import SignalHandlerOptions

from spsoipf_ros.ros.parameters import with_default_params

FLUSH = 0.2
"""Time [s] left for a node's last messages (the planner's zero command) to go out before
the context shuts down."""


def _interrupt(signum, frame):
    raise KeyboardInterrupt


def spin_node(node_class, params_file, args=None):
    """Run ``node_class()`` until Ctrl-C or SIGTERM, with config/<params_file> loaded
    first. rclpy's own signal handlers are not installed, so on a signal the context is
    still up and a node with ``on_shutdown()`` (the planner: publish a zero command) can
    still publish. Returns a process exit code (1 when the node refused its
    configuration)."""
    rclpy.init(args=with_default_params(args, params_file),
               signal_handler_options=SignalHandlerOptions.NO)
    signal.signal(signal.SIGINT, _interrupt)
    signal.signal(signal.SIGTERM, _interrupt)
    node = None
    try:
        node = node_class()
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        if node is not None and hasattr(node, 'on_shutdown'):
            node.on_shutdown()
            time.sleep(FLUSH)
    except (ValueError, InvalidParameterValueException) as exc:   # bad parameters/scenario
        print(f'{node_class.__name__}: {exc}')
        return 1
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return 0
