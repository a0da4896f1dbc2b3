# Copyright 2026 rescue_sim developers
#
# Licensed under the Apache License, Version 2.0 (the "License");
# you may not use this file except in compliance with the License.
# You may obtain a copy of the License at
#
#     http://www.apache.org/licenses/LICENSE-2.0
#
# Unless required by applicable law or agreed to in writing, software
# distributed under the License is distributed on an "AS IS" BASIS,
# WITHOUT WARRANTIES OR CONDITIONS OF ANY KIND, either express or implied.
# See the License for the specific language governing permissions and
# limitations under the License.

"""
CDR (XCDR1, little endian) encoding of messages, one encoder a layout.

The headless runner and the live node write the same messages
(rescue_sim.messages.topics): the state of every step as flat field lists in CDR order with
their *shape* (the length of every string and sequence), the occasional messages as nested
dicts. Turning either into rosbags
or rclpy message objects cost more than the physics step; here each message type's layout
is read once from the rosbags typestore and compiled into two pieces:

- a *walker*, Python source generated for the layout and compiled once, that reads a dict's
  fields in CDR order into one flat list (strings as bytes with their NUL) and notes the
  shape (:meth:`Encoder.values`); the state builders write that list themselves;
- one ``struct.Struct`` per shape (padding included, computed once), so a message is one
  ``pack`` call (:meth:`Encoder.pack`). A shape seen before costs no layout work at all.

The bytes are those rosbags' own ``serialize_cdr`` gives (a test holds every topic to it).
Alignment is relative to the data after the 4-byte encapsulation header, as CDR defines it;
a body format never depends on where in a file the message lands, so the bag writer
(bag.BagWriter.write_rows) joins several messages and their MCAP record headers into one
struct as well.
"""
from __future__ import annotations

import struct

#: Base type -> (struct code, size [bytes]); the alignment of a primitive is its size.
BASE = {'bool': ('?', 1), 'byte': ('B', 1), 'char': ('B', 1), 'int8': ('b', 1),
        'uint8': ('B', 1), 'int16': ('h', 2), 'uint16': ('H', 2), 'int32': ('i', 4),
        'uint32': ('I', 4), 'int64': ('q', 8), 'uint64': ('Q', 8), 'float32': ('f', 4),
        'float64': ('d', 8)}
HEADER = b'\x00\x01\x00\x00'


def string_bytes(text: str) -> bytes:
    """Return a CDR string's bytes after its length: UTF-8 and the terminating NUL."""
    return text.encode() + b'\x00'


def _plan(ts, msgtype: str) -> list:
    """
    Return the layout of msgtype as a list of nodes, in CDR order.

    ('base', name, type), ('string', name), ('msg', name, plan), and for sequences
    (``count`` None) and fixed arrays (``count`` n): ('seq_base', name, type, count),
    ('seq_string', name, count), ('seq_msg', name, plan, count).
    """
    out = []
    for name, (kind, detail) in ts.fielddefs[msgtype][1]:
        kind = int(kind)
        if kind == 1:                              # BASE
            typ = detail[0]
            out.append(('string', name) if typ == 'string' else ('base', name, typ))
        elif kind == 2:                            # nested message, inline
            out.append(('msg', name, _plan(ts, detail)))
        elif kind in (3, 4):                       # ARRAY of fixed length, SEQUENCE
            (ekind, edetail), length = detail
            count = length if kind == 3 else None
            if int(ekind) == 2:
                out.append(('seq_msg', name, _plan(ts, edetail), count))
            elif edetail[0] == 'string':
                out.append(('seq_string', name, count))
            else:
                out.append(('seq_base', name, edetail[0], count))
        else:
            raise ValueError(f'{msgtype}.{name}: field kind {kind} not supported')
    return out


def _walker_source(plan: list, lenient: bool = False) -> tuple[str, dict]:
    """
    Return (Python source of ``walk(d, a, ext, k)``, the constants it reads).

    The walker puts the values into a/ext and the shape's lengths into k. A strict walker
    reads every field by subscript; a lenient one gives a field the dict leaves out its
    default (0, '', an empty sequence, a fixed array of zeros).
    """
    lines = ['def walk(d, a, ext, k):']
    counter = [0]
    consts: dict = {'S': string_bytes}

    def field(src, node):
        name = node[1]
        if not lenient:
            return f'{src}[{name!r}]'
        default = _default(node)
        if isinstance(default, (dict, list)) and default:
            key = f'D{len(consts)}'
            consts[key] = default
            default = key
        else:
            default = repr(default) if not isinstance(default, list) else '()'
        return f'{src}.get({name!r}, {default})'

    def var() -> str:
        counter[0] += 1
        return f'v{counter[0]}'

    def emit(plan, src, ind):
        run = []

        def flush():
            if run:
                lines.append(f'{ind}ext(({", ".join(run)},))')
                run.clear()
        for node in plan:
            kind = node[0]
            expr = field(src, node)
            if kind == 'base':
                run.append(expr)
                continue
            flush()
            if kind == 'string':
                s = var()
                lines.extend([f'{ind}{s} = S({expr})', f'{ind}k(len({s}))',
                              f'{ind}a(len({s}))', f'{ind}a({s})'])
            elif kind == 'msg':
                sub = var()
                lines.append(f'{ind}{sub} = {expr}')
                emit(node[2], sub, ind)
            else:
                seq, item = var(), var()
                lines.append(f'{ind}{seq} = {expr}')
                count = node[-1]
                lines.append(f'{ind}k(len({seq}))')
                if count is None:
                    lines.append(f'{ind}a(len({seq}))')
                if kind == 'seq_base':
                    lines.append(f'{ind}ext({seq})')
                elif kind == 'seq_string':
                    lines.extend([f'{ind}for {item} in {seq}:',
                                  f'{ind}    {item} = S({item})',
                                  f'{ind}    k(len({item}))', f'{ind}    a(len({item}))',
                                  f'{ind}    a({item})'])
                else:
                    lines.append(f'{ind}for {item} in {seq}:')
                    mark = len(lines)
                    emit(node[2], item, ind + '    ')
                    if len(lines) == mark:
                        lines.append(f'{ind}    pass')
        flush()
    emit(plan, 'd', '    ')
    return '\n'.join(lines) + '\n', consts


def _body_format(plan: list, shape, pos: int = 0) -> tuple[str, int]:
    """
    Return (struct format without byte order, end position) of a message of this shape.

    shape: an iterator over the lengths the walker noted; pos: where the body starts,
    relative to the data after the encapsulation header.
    """
    fmt = []

    def align(size):
        nonlocal pos
        pad = (-pos) % size
        if pad:
            fmt.append(f'{pad}x')
            pos += pad

    def string():
        nonlocal pos
        n = next(shape)
        align(4)
        fmt.append(f'I{n}s')
        pos += 4 + n

    for node in plan:
        kind = node[0]
        if kind == 'base':
            code, size = BASE[node[2]]
            align(size)
            fmt.append(code)
            pos += size
        elif kind == 'string':
            string()
        elif kind == 'msg':
            sub, pos = _body_format(node[2], shape, pos)
            fmt.append(sub)
        else:
            n = next(shape)
            if node[-1] is None:                   # a sequence: its length first
                align(4)
                fmt.append('I')
                pos += 4
            if kind == 'seq_base':
                code, size = BASE[node[2]]
                if n:
                    align(size)
                    fmt.append(f'{n}{code}')
                    pos += n * size
            elif kind == 'seq_string':
                for _ in range(n):
                    string()
            else:
                for _ in range(n):
                    sub, pos = _body_format(node[2], shape, pos)
                    fmt.append(sub)
    return ''.join(fmt), pos


def _default(node):
    """Return the default of a plan node's field (0, False, '', [], {} = a default message)."""
    kind = node[0]
    if kind == 'base':
        return False if node[2] == 'bool' else 0.0 if node[2].startswith('float') else 0
    if kind == 'string':
        return ''
    if kind == 'msg':
        return {}                                 # its fields take their defaults
    count = node[-1]
    if count is None:
        return []
    if kind == 'seq_msg':
        return [{} for _ in range(count)]
    return [''] * count if kind == 'seq_string' else [0] * count


class Encoder:
    """The encoding plan of one message type (built once, used for every message)."""

    def __init__(self, ts, msgtype: str):
        self.msgtype = msgtype
        self.plan = _plan(ts, msgtype)
        # walk(data, append, extend, shape_append): the strict walker until a message of
        # this type leaves a field out (KeyError), then the lenient one from then on.
        self._walk = self._compile(False)
        self._lenient = False
        self._formats: dict[tuple, tuple[str, int]] = {}
        self._structs: dict[tuple, struct.Struct] = {}

    def _compile(self, lenient: bool):
        source, scope = _walker_source(self.plan, lenient)
        exec(compile(source, f'<cdr walker {self.msgtype}>', 'exec'), scope)
        return scope['walk']

    def values(self, data: dict) -> tuple[tuple, list]:
        """Return (shape, flat values) of one message; fields left out take their defaults."""
        vals: list = []
        shape: list = []
        try:
            self._walk(data, vals.append, vals.extend, shape.append)
        except KeyError:
            if self._lenient:
                raise
            self._walk, self._lenient = self._compile(True), True
            vals.clear()
            shape.clear()
            self._walk(data, vals.append, vals.extend, shape.append)
        return tuple(shape), vals

    def body_format(self, shape: tuple) -> tuple[str, int]:
        """Return (struct format without byte order, size [bytes]) of the body of a shape."""
        got = self._formats.get(shape)
        if got is None:
            got = self._formats[shape] = _body_format(self.plan, iter(shape))
        return got

    def encode(self, data: dict) -> bytes:
        """Return the CDR bytes (with the encapsulation header) of one message."""
        return self.pack(*self.values(data))

    def pack(self, shape: tuple, values: list) -> bytes:
        """Return the CDR bytes of a message given flat (shape, values) (topics.row_records)."""
        st = self._structs.get(shape)
        if st is None:
            st = self._structs[shape] = struct.Struct('<4s' + self.body_format(shape)[0])
        return st.pack(HEADER, *values)


__all__ = ['Encoder', 'BASE', 'HEADER', 'string_bytes']
