"""Console entry points of the nodes: init with the default parameter file, spin, clean up."""
import rclpy
from rclpy.exceptions import InvalidParameterValueException
from rclpy.executors import ExternalShutdownException

from spsoipf_ros.ros.parameters import with_default_params


def spin_node(node_class, params_file, args=None):
    """Run ``node_class()`` until shutdown, with config/<params_file> loaded first.
    Returns a process exit code (1 when the node refused its configuration)."""
    rclpy.init(args=with_default_params(args, params_file))
    node = None
    try:
        node = node_class()
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except (ValueError, InvalidParameterValueException) as exc:   # bad parameters/scenario
        print(f'{node_class.__name__}: {exc}')
        return 1
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return 0
