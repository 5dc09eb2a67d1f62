"""QoS profiles shared by the nodes and tools."""
from rclpy.qos import QoSDurabilityPolicy, QoSProfile

LATCHED = QoSProfile(depth=1, durability=QoSDurabilityPolicy.TRANSIENT_LOCAL)
"""Keep the last message for late subscribers (status, outcome, map), as map_server does."""
STATUS = QoSProfile(depth=10, durability=QoSDurabilityPolicy.TRANSIENT_LOCAL)
"""The planner's ~/status: latched, and deep enough that an answer followed at once by
the status in force (``refused``, then ``navigating``) both reach a subscriber."""
