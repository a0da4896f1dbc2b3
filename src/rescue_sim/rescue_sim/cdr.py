"""
CDR (XCDR1, little endian) encoding of messages given as nested dicts, one encoder a layout.

The headless runner writes the same messages as the live node, built as nested dicts
(rescue_sim.topics). Turning each dict into rosbags message objects and serializing those
cost more than the physics step; here each message type's layout is read once from the
rosbags typestore and turned into a plan: runs of fixed-size fields become one
``struct.Struct`` (their padding included), strings and sequences are written in between.
The bytes are those rosbags' own ``serialize_cdr`` gives (a test holds every topic to it).

Alignment is relative to the data after the 4-byte encapsulation header, as CDR defines it.
"""
from __future__ import annotations

import struct

#: Base type -> (struct code, size [bytes]); the alignment of a primitive is its size.
BASE = {'bool': ('?', 1), 'byte': ('B', 1), 'char': ('B', 1), 'int8': ('b', 1),
        'uint8': ('B', 1), 'int16': ('h', 2), 'uint16': ('H', 2), 'int32': ('i', 4),
        'uint32': ('I', 4), 'int64': ('q', 8), 'uint64': ('Q', 8), 'float32': ('f', 4),
        'float64': ('d', 8)}
HEADER = b'\x00\x01\x00\x00'
_U32 = struct.Struct('<I')


def _fields(ts, msgtype: str):
    return ts.fielddefs[msgtype][1]


def _flatten(ts, msgtype: str, path: tuple = ()):
    """
    Yield the leaves of a message layout in order.

    ('base', path, type), ('string', path), ('seq', path, element type, element kind) or
    ('array', path, element type, element kind, length).
    """
    for name, (kind, detail) in _fields(ts, msgtype):
        p = path + (name,)
        kind = int(kind)
        if kind == 1:                              # BASE
            typ = detail[0]
            yield ('string', p) if typ == 'string' else ('base', p, typ)
        elif kind == 2:                            # nested message, inline
            yield from _flatten(ts, detail, p)
        elif kind == 4:                            # SEQUENCE
            (ekind, edetail), _ = detail
            yield ('seq', p, edetail, int(ekind))
        elif kind == 3:                            # ARRAY of fixed length
            (ekind, edetail), length = detail
            yield ('array', p, edetail, int(ekind), length)
        else:
            raise ValueError(f'{msgtype}.{name}: field kind {kind} not supported')


def _get(data, path, default=0):
    """Return the value at path; a field the dict leaves out has its default (0, '', [])."""
    for key in path:
        if key not in data:
            return default
        data = data[key]
    return data


class _Fixed:
    """A run of primitive fields: one struct.Struct per start position modulo 8."""

    def __init__(self, paths: list, types: list):
        self.paths = paths
        self.types = types
        self.structs: dict[int, struct.Struct] = {}

    def packer(self, pos: int) -> struct.Struct:
        mod = pos % 8
        st = self.structs.get(mod)
        if st is None:
            fmt, at = '<', mod
            for typ in self.types:
                code, size = BASE[typ]
                pad = (-at) % size
                fmt += f'{pad}x' * (pad > 0) + code
                at += pad + size
            st = self.structs[mod] = struct.Struct(fmt)
        return st


class Encoder:
    """The encoding plan of one message type (built once, used for every message)."""

    def __init__(self, ts, msgtype: str):
        self.msgtype = msgtype
        self.plan: list = []
        run_paths, run_types = [], []
        for leaf in _flatten(ts, msgtype):
            if leaf[0] == 'base':
                run_paths.append(leaf[1])
                run_types.append(leaf[2])
                continue
            if run_paths:
                self.plan.append(_Fixed(run_paths, run_types))
                run_paths, run_types = [], []
            if leaf[0] == 'string':
                self.plan.append(('string', leaf[1]))
            else:
                elem = Encoder(ts, leaf[2]) if leaf[3] == 2 else leaf[2]
                if isinstance(elem, tuple):          # ('string', bound) of a string sequence
                    elem = elem[0]
                self.plan.append((leaf[0], leaf[1], elem))
        if run_paths:
            self.plan.append(_Fixed(run_paths, run_types))

    def encode(self, data: dict) -> bytes:
        """Return the CDR bytes (with the encapsulation header) of one message."""
        out = bytearray(HEADER)
        self.write(out, data)
        return bytes(out)

    def write(self, out: bytearray, data: dict) -> None:
        """Append the message's fields to out (alignment relative to out[4:])."""
        for step in self.plan:
            if isinstance(step, _Fixed):
                st = step.packer(len(out) - 4)
                out.extend(st.pack(*[_get(data, p) for p in step.paths]))
                continue
            kind, path = step[0], step[1]
            value = _get(data, path, '' if kind == 'string' else [])
            if kind == 'string':
                raw = value.encode() + b'\x00'
                out.extend(b'\x00' * ((-(len(out) - 4)) % 4))
                out.extend(_U32.pack(len(raw)))
                out.extend(raw)
                continue
            if kind == 'seq':
                out.extend(b'\x00' * ((-(len(out) - 4)) % 4))
                out.extend(_U32.pack(len(value)))
            elem = step[2]
            if isinstance(elem, Encoder):
                for item in value:
                    elem.write(out, item)
            elif elem == 'string':
                for item in value:
                    raw = item.encode() + b'\x00'
                    out.extend(b'\x00' * ((-(len(out) - 4)) % 4))
                    out.extend(_U32.pack(len(raw)))
                    out.extend(raw)
            elif len(value):
                code, size = BASE[elem]
                out.extend(b'\x00' * ((-(len(out) - 4)) % size))
                out.extend(struct.pack(f'<{len(value)}{code}', *value))


__all__ = ['Encoder', 'BASE', 'HEADER']
