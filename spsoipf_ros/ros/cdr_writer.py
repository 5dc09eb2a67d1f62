"""The planner's RViz views serialized straight to CDR (XCDR1, little endian), for
``Publisher.publish(bytes)``: nav_msgs/Path and a MarkerArray of one POINTS marker.

rclpy builds a Python object per pose and per point, with a checked setter per field: a
20-pose path and 140 points cost the tick about 2 ms that way, here a few dozen
microseconds. The layout is the one ``rclpy.serialization.serialize_message`` writes, but
for the padding bytes (zero here, whatever was in memory there): the tests read them back
through rclpy and compare the messages.
"""
import struct

import numpy as np

ENCAPSULATION = b'\x00\x01\x00\x00'            # CDR, little endian


class _Writer:
    """Appends CDR fields; alignment counts from the end of the encapsulation."""

    def __init__(self):
        self.buf = bytearray(ENCAPSULATION)

    def align(self, n):
        self.buf += bytes(-(len(self.buf) - len(ENCAPSULATION)) % n)

    def pack(self, fmt, *values, align=4):
        self.align(align)
        self.buf += struct.pack('<' + fmt, *values)

    def string(self, text):
        data = text.encode() + b'\x00'
        self.pack('I', len(data))
        self.buf += data

    def header(self, stamp, frame_id):
        """std_msgs/Header: stamp (sec, nanosec), frame_id."""
        self.pack('iI', *stamp)
        self.string(frame_id)

    def doubles(self, values):
        """float64 values (any shape), C order."""
        self.align(8)
        self.buf += np.ascontiguousarray(values, dtype='<f8').tobytes()


def path(poses, frame_id, stamp):
    """nav_msgs/Path of (K, 3) poses x [m], y [m], yaw [rad], or of (K, 2) points each
    facing the next, each stamped ``stamp`` (sec, nanosec) in ``frame_id``, as bytes."""
    poses = np.asarray(poses, dtype=float)
    if poses.shape[1] == 2:
        step = np.diff(poses, axis=0, append=poses[-1:] + (poses[-1:] - poses[-2:-1]
                                                          if len(poses) > 1 else 0))
        poses = np.column_stack([poses, np.arctan2(step[:, 1], step[:, 0])])
    half = 0.5 * poses[:, 2]
    rows = np.zeros((len(poses), 7))                        # position, then quaternion
    rows[:, :2], rows[:, 5], rows[:, 6] = poses[:, :2], np.sin(half), np.cos(half)
    w = _Writer()
    w.header(stamp, frame_id)
    w.pack('I', len(poses))
    for row in rows:
        w.header(stamp, frame_id)
        w.doubles(row)
    return bytes(w.buf)


def point_markers(ns, points, frame_id, stamp, color, size):
    """visualization_msgs/MarkerArray of one POINTS marker (id 0, ADD) of (N, 2) points
    [m] at z = 0, ``size`` [m] wide, ``color`` (r, g, b, a), as bytes."""
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    w = _Writer()
    w.pack('I', 1)                                          # one marker
    w.header(stamp, frame_id)
    w.string(ns)
    w.pack('iii', 0, 8, 0)                                  # id, type POINTS, action ADD
    w.doubles([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0])          # pose: identity
    w.doubles([size, size, 0.0])                            # scale
    w.pack('4f', *color)
    w.pack('iI?', 0, 0, False)                              # lifetime, frame_locked
    w.pack('I', len(points))
    if len(points):
        w.doubles(np.column_stack([points, np.zeros(len(points))]))
    w.pack('I', 0)                                          # colors
    w.string('')                                            # texture_resource
    w.header((0, 0), '')                                    # texture: header, format, data
    w.string('')
    w.pack('I', 0)
    w.pack('I', 0)                                          # uv_coordinates
    for _ in range(3):                                      # text, mesh_resource,
        w.string('')                                        # mesh_file.filename
    w.pack('I', 0)                                          # mesh_file.data
    w.pack('?', False)                                      # mesh_use_embedded_materials
    return bytes(w.buf)
