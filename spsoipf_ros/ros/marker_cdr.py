"""visualization_msgs/MarkerArray read straight from its serialized CDR (XCDR1), without
building a Python object per marker: what the planner needs (action, ns, id, stamp,
pose.position.x/y, scale.x) as arrays.

rclpy builds some twenty Python objects per Marker; 2000 tracks at 20 Hz cost ~2 s of CPU
per second that way. Here the first markers are walked field by field; if from the first
or the second on they repeat singly or in pairs (a marker's size depends on its alignment
mod 8) with the same string and sequence lengths, which a tracker's array of cylinders
does, the rest is read with numpy at fixed strides. Otherwise each marker is walked in
turn.
"""
import struct

import numpy as np

ENCAPSULATION = {b'\x00\x00': '>', b'\x00\x01': '<'}     # CDR big / little endian


FIELDS = ('action', 'ns', 'id', 'stamp', 'x', 'y', 'scale_x')


class MarkerFields:
    """(N,) arrays of the markers' fields: action, ns (str), id, stamp [s] (header),
    x, y (pose.position) [m], scale_x [m]."""

    def __init__(self, action, ns, id, stamp, x, y, scale_x):     # noqa: A002
        self.action, self.ns, self.id, self.stamp = action, ns, id, stamp
        self.x, self.y, self.scale_x = x, y, scale_x

    def __len__(self):
        return len(self.action)


class _Walker:
    """Reads one CDR stream; offsets are relative to the data after the encapsulation."""

    def __init__(self, data, endian):
        self.data, self.e = data, endian

    def u32(self, o):
        o = (o + 3) & ~3
        return o, struct.unpack_from(self.e + 'I', self.data, o)[0]

    def string(self, o):
        """(end, (offset of the characters, length without the NUL))."""
        o, n = self.u32(o)
        if n == 0 or o + 4 + n > len(self.data):
            raise ValueError('obstacles: corrupt string in the serialized MarkerArray')
        return o + 4 + n, (o + 4, n - 1)

    def sequence(self, o, size, align):
        """(end, (offset of the count, count)) of a sequence of ``size``-byte elements."""
        o, n = self.u32(o)
        start = o + 4
        if n:
            start = (start + align - 1) & ~(align - 1)
        end = start + n * size
        if end > len(self.data):
            raise ValueError('obstacles: corrupt sequence in the serialized MarkerArray')
        return end, (o, n)

    def marker(self, o):
        """Walk the marker starting at ``o``: (end, fields, lengths), fields the offsets of
        'sec', 'ns', 'id', 'action', 'x', 'y', 'scale_x' (ns: (offset, length)); lengths
        [(offset, value)] of every string and sequence length in it."""
        lengths = []

        def string(at):
            end, (c, n) = self.string(at)
            lengths.append((c - 4, n + 1))
            return end, (c, n)

        def sequence(at, size, align):
            end, count = self.sequence(at, size, align)
            lengths.append(count)
            return end, count
        o = (o + 3) & ~3
        f = {'sec': o}
        o, _ = string(o + 8)                           # header.frame_id
        o, f['ns'] = string(o)
        o = (o + 3) & ~3
        f['id'], f['action'] = o, o + 8                # id, type, action
        o = (o + 12 + 7) & ~7                          # pose: 7 float64
        f['x'], f['y'], f['scale_x'] = o, o + 8, o + 56
        o += 56 + 24 + 16 + 8 + 1                      # scale, color, lifetime, frame_locked
        o, _ = sequence(o, 24, 8)                      # points
        o, _ = sequence(o, 16, 4)                      # colors
        o, _ = string(o)                               # texture_resource
        o, _ = string(((o + 3) & ~3) + 8)              # texture.header
        o, _ = string(o)                               # texture.format
        o, _ = sequence(o, 1, 1)                       # texture.data
        o, _ = sequence(o, 8, 4)                       # uv_coordinates
        o, _ = string(o)                               # text
        o, _ = string(o)                               # mesh_resource
        o, _ = string(o)                               # mesh_file.filename
        o, _ = sequence(o, 1, 1)                       # mesh_file.data
        if o + 1 > len(self.data):
            raise ValueError('obstacles: the serialized MarkerArray is truncated')
        return o + 1, f, lengths


def read_markers(raw):
    """Serialized MarkerArray (bytes) -> MarkerFields; ValueError if it is not XCDR1 or
    is corrupt."""
    try:
        return _read(bytes(raw))
    except struct.error as exc:
        raise ValueError(f'obstacles: the serialized MarkerArray is truncated ({exc})') \
            from None


def _read(raw):
    endian = ENCAPSULATION.get(raw[:2])
    if endian is None or len(raw) < 8:
        raise ValueError(f'obstacles: unsupported CDR encapsulation {raw[:4].hex()}')
    data = raw[4:]
    walk = _Walker(data, endian)
    _, count = walk.u32(0)
    if count > len(data) // 200:       # a marker takes well over 200 bytes
        raise ValueError(f'obstacles: corrupt marker count {count}')
    walked, o = [], 4                  # (start, end, fields, lengths) of the first few
    for _ in range(min(count, 3)):
        end, fields, lengths = walk.marker(o)
        walked.append((o, end, fields, lengths))
        o = (end + 3) & ~3
    # a marker's size depends on its alignment mod 8; from the first or the second marker
    # on, a tracker's markers repeat singly or in pairs
    for prefix, period in ((0, 1), (1, 1), (0, 2)):
        if prefix + period >= min(count, 3):
            continue
        start, end = walked[prefix][0], walked[prefix + period - 1][1]
        stride = walked[prefix + period][0] - start
        if stride % 8 == 0:
            fast = _at_strides(data, endian, count - prefix, start, stride, end,
                               [w[2:] for w in walked[prefix:prefix + period]])
            if fast is not None:
                return _joined(_walked(data, endian, 4, prefix), fast) if prefix else fast
    return _walked(data, endian, 4, count)


def _joined(a, b):
    return MarkerFields(*(np.concatenate([getattr(a, k), getattr(b, k)]) for k in FIELDS))


def _at_strides(data, e, count, start, stride, end, group):
    """Read ``count`` markers from ``start`` laid out as ``group`` (one or two walked
    markers, [(fields, lengths)], ``stride`` bytes long, its last byte before ``end``)
    repeated, or None if they are not: every string and sequence length must match the
    group's at the same place."""
    period = len(group)
    groups = count // period
    shift = stride * np.arange(groups)                       # (G,) from group 0
    if end + shift[-1] > len(data):
        return None
    u32 = np.frombuffer(data, dtype=e + 'u4', count=len(data) // 4)
    i32 = u32.view(e + 'i4')
    f8 = np.frombuffer(data, dtype=e + 'f8', count=len(data) // 8)
    chars = np.frombuffer(data, dtype=np.uint8)
    for _, lengths in group:
        for off, value in lengths:
            if np.any(u32[(shift + off) // 4] != value):
                return None
    cols = {k: [] for k in FIELDS}
    for f, _ in group:
        cols['action'].append(i32[(shift + f['action']) // 4])
        cols['id'].append(i32[(shift + f['id']) // 4])
        cols['stamp'].append(i32[(shift + f['sec']) // 4]
                             + u32[(shift + f['sec'] + 4) // 4] * 1e-9)
        for k in ('x', 'y', 'scale_x'):
            cols[k].append(f8[(shift + f[k]) // 8])
        c, n = f['ns']
        if n:
            text = np.ascontiguousarray(chars[(shift + c)[:, None] + np.arange(n)])
            names, which = np.unique(text.view(f'S{n}')[:, 0], return_inverse=True)
            names = np.array([s.decode('utf-8', 'replace') for s in names], dtype=object)
            cols['ns'].append(names[which.reshape(-1)])
        else:
            cols['ns'].append(np.full(groups, '', dtype=object))
    out = {k: np.stack(v, axis=1).reshape(-1) for k, v in cols.items()}
    fields = MarkerFields(*(out[k] for k in FIELDS))
    if count % period:                                       # the odd one after the pairs
        return _joined(fields, _walked(data, e, start + groups * stride, count % period))
    return fields


def _walked(data, e, o, count):
    """Walk ``count`` markers from offset ``o`` one by one."""
    walk = _Walker(data, e)
    rows = []
    for _ in range(count):
        o, f, _ = walk.marker(o)
        c, n = f['ns']
        sec, nsec = struct.unpack_from(e + 'iI', data, f['sec'])
        (ident,), (action,) = (struct.unpack_from(e + 'i', data, f[k]) for k in ('id',
                                                                                 'action'))
        x, y = struct.unpack_from(e + 'dd', data, f['x'])
        scale = struct.unpack_from(e + 'd', data, f['scale_x'])[0]
        rows.append((action, data[c:c + n].decode('utf-8', 'replace'), ident,
                     sec + nsec * 1e-9, x, y, scale))
    cols = list(zip(*rows)) if rows else [()] * 7
    kinds = (np.int32, object, np.int32, float, float, float, float)
    return MarkerFields(*(np.array(c, dtype=k) for c, k in zip(cols, kinds)))
