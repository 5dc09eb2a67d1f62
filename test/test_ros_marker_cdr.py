"""MarkerArrays read from their CDR bytes agree with rclpy's own deserialisation, on the
fixed-stride path and the walked one; corrupt bytes raise ValueError, never worse."""
import math

import numpy as np
import pytest
from builtin_interfaces.msg import Time
from geometry_msgs.msg import Point
from hypothesis import given, settings
from hypothesis import strategies as st
from rclpy.serialization import deserialize_message, serialize_message
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray, UVCoordinate

from spsoipf_ros.ros import convert, marker_cdr
from spsoipf_ros.ros.marker_cdr import read_markers

text = st.text(st.characters(codec='utf-8', exclude_characters='\x00'), max_size=9)
number = st.floats(allow_nan=True, allow_infinity=True, width=64)


@st.composite
def markers(draw):
    m = Marker()
    m.header.frame_id, m.ns, m.text = draw(text), draw(text), draw(text)
    m.header.stamp = Time(sec=draw(st.integers(0, 2**31 - 1)),
                          nanosec=draw(st.integers(0, 999_999_999)))
    m.id, m.type = draw(st.integers(-2**31, 2**31 - 1)), draw(st.integers(0, 11))
    m.action = draw(st.sampled_from([0, 1, 2, 3, 7]))
    m.pose.position.x, m.pose.position.y, m.scale.x = draw(number), draw(number), draw(number)
    m.points = [Point(x=1.0) for _ in range(draw(st.integers(0, 3)))]
    m.colors = [ColorRGBA(r=0.5) for _ in range(draw(st.integers(0, 2)))]
    m.uv_coordinates = [UVCoordinate(u=0.1) for _ in range(draw(st.integers(0, 2)))]
    m.texture_resource, m.mesh_resource = draw(text), draw(text)
    m.texture.format, m.mesh_file.filename = draw(text), draw(text)
    m.texture.data = bytes(draw(st.integers(0, 5)))
    m.mesh_file.data = bytes(draw(st.integers(0, 3)))
    m.frame_locked = draw(st.booleans())
    return m


def expected(msg):
    """The fields as rclpy deserialises ``msg``'s bytes."""
    msg = deserialize_message(serialize_message(msg), MarkerArray)
    return [(m.action, m.ns, m.id, m.header.stamp.sec + m.header.stamp.nanosec * 1e-9,
             m.pose.position.x, m.pose.position.y, m.scale.x) for m in msg.markers]


def got(fields):
    return list(zip(fields.action.tolist(), fields.ns.tolist(), fields.id.tolist(),
                    fields.stamp.tolist(), fields.x.tolist(), fields.y.tolist(),
                    fields.scale_x.tolist()))


def same(a, b):
    return len(a) == len(b) and all(
        x == y or (isinstance(x, float) and math.isnan(x) and math.isnan(y))
        for ra, rb in zip(a, b) for x, y in zip(ra, rb))


@settings(max_examples=150, deadline=None)
@given(st.lists(markers(), max_size=6), st.integers(0, 40))
def test_any_marker_array_reads_as_rclpy_reads_it(mixed, copies):
    """Mixed markers (walked), then the same marker repeated (fixed strides, in pairs
    when its size is 4 mod 8) with different ids and positions."""
    msg = MarkerArray(markers=mixed)
    assert same(got(read_markers(serialize_message(msg))), expected(msg))
    if mixed:
        template = mixed[0]
        for i in range(copies):
            m = Marker()
            m.header, m.ns, m.action, m.text = template.header, template.ns, 0, template.text
            m.texture_resource = template.texture_resource
            m.id, m.pose.position.x, m.pose.position.y, m.scale.x = i, i * 0.5, -i / 3, 0.1 * i
            msg.markers.append(m)
        assert same(got(read_markers(serialize_message(msg))), expected(msg))


@pytest.mark.parametrize('label', ['', 'a', 'ab', 'abc', 'abcd', 'abcde'])
def test_a_tracker_array_is_read_at_fixed_strides(monkeypatch, label):
    """Whatever the markers' size mod 8 (the label shifts it), only the first few are
    walked one by one."""
    n = 3001
    msg = convert.circle_markers('people', range(n), np.arange(2 * n).reshape(n, 2) * 0.01,
                                 np.full(n, 0.3), 'map', Time(sec=5, nanosec=7))
    for m in msg.markers:
        m.text = label
    walked = []
    walk = marker_cdr._Walker.marker
    monkeypatch.setattr(marker_cdr._Walker, 'marker',
                        lambda self, o: walked.append(o) or walk(self, o))
    fields = read_markers(serialize_message(msg))
    assert same(got(fields), expected(msg))
    assert len(walked) <= 5


@settings(max_examples=200, deadline=None)
@given(st.integers(0, 10_000), st.binary(min_size=1, max_size=8), st.integers(0, 40))
def test_corrupt_bytes_raise_value_error(where, junk, cut):
    raw = bytearray(serialize_message(convert.circle_markers(
        'a', range(5), np.ones((5, 2)), np.ones(5), 'odom', Time(sec=1))))
    at = where % len(raw)
    raw[at:at + len(junk)] = junk
    raw = raw[:len(raw) - cut]
    try:
        fields = read_markers(bytes(raw))
    except ValueError as exc:                    # refused, naming the topic
        assert str(exc).startswith('obstacles: ')
        return
    n = len(fields)                              # or read whole: a table of equal columns
    assert all(len(getattr(fields, k)) == n
               for k in ('action', 'ns', 'id', 'stamp', 'x', 'y', 'scale_x'))
    assert n <= len(raw) // 200                  # no more markers than the bytes can hold


@pytest.mark.parametrize('raw', [b'\x00\x07\x00\x00' + bytes(8), b'\x01\x00\x00\x00' + bytes(8),
                                 b'\x00\x01\x00'])
def test_unsupported_encapsulation_is_named(raw):
    with pytest.raises(ValueError, match='encapsulation'):
        read_markers(raw)


def test_track_updates_follow_the_message_order_and_name_bad_markers():
    def marker(ns, i, action=Marker.ADD, x=1.0, scale=0.4, stamp=Time(sec=2)):
        m = Marker(ns=ns, id=i, action=action)
        m.header.stamp, m.pose.position.x, m.scale.x = stamp, x, scale
        return m
    msg = MarkerArray(markers=[
        marker('old', 0), marker('', 0, Marker.DELETEALL),             # wipes 'old'/0
        marker('a', 1, x=2.0), marker('a', 1, x=3.0),                   # the last one counts
        marker('a', 2), marker('a', 2, Marker.DELETE),                  # added, then deleted
        marker('b', 3, x=float('nan')), marker('b', 4, scale=-1.0),
        marker('b', 5, x=2e6), marker('b', 6, action=9),
        marker('c', 7, stamp=Time())])                                  # takes the fallback
    u, problems = convert.marker_updates(msg, fallback_stamp=9.0)
    assert u.clear and u.deleted == [('a', 2)]
    assert u.keys == [('a', 1), ('c', 7)]
    assert u.positions[:, 0].tolist() == [3.0, 1.0] and u.radii.tolist() == [0.2, 0.2]
    assert u.stamps.tolist() == [2.0, 9.0]
    for name, reason in (('b/3', 'pose.position.x is not finite'),
                         ('b/4', 'scale.x is negative'), ('b/5', 'pose.position.x is out of '
                                                                 'range'),
                         ('b/6', 'unknown action 9')):
        assert any(p.startswith(f'marker {name}: {reason}') for p in problems), problems
    assert len(problems) == 4
