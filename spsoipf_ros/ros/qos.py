"""QoS profiles shared by the nodes and tools."""
from rclpy.qos import QoSDurabilityPolicy, QoSProfile

LATCHED = QoSProfile(depth=1, durability=QoSDurabilityPolicy.TRANSIENT_LOCAL)
"""Keep the last message for late subscribers (status, outcome, map), as map_server does."""
