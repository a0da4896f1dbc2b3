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
Numbers written into a byte template by compiled code: the bag's packed state steps.

A step's state messages have the same bytes from step to step except their numbers: the
strings, lengths, padding and MCAP record heads are fixed by the step's shape. So each shape
is packed once with ``struct`` (its numbers zero) into a template, and every step only
writes the row's numbers at their offsets (:func:`fill_numbers`, one compiled call). Which
number goes where comes from the struct format (:func:`value_offsets`) and the records'
values traced back to the row (topics.RowMessages.template); bag.BagWriter.write_rows
builds it.
"""
from __future__ import annotations

import re
import struct

import numpy as np

from ..model._jit import njit

#: What :func:`fill_numbers` writes, by struct code: a float64, a float32, a bool (1 byte,
#: 0 or 1), an integer (its ``size`` little-endian bytes, two's complement).
FILL_KINDS = {'d': 0, 'f': 1, '?': 2, 'b': 3, 'B': 3, 'h': 3, 'H': 3, 'i': 3, 'I': 3, 'q': 3,
              'Q': 3}
#: The source of an op that writes the ``t_ns`` argument (MCAP log and publish times).
FILL_TIME = -1


def value_offsets(fmt: str) -> list[tuple[str, int, int]]:
    """Return (struct code, offset, size) of every value of a little-endian struct format."""
    out, pos = [], 0
    for count, code in re.findall(r'(\d*)([a-zA-Z?])', fmt):
        n = int(count) if count else 1
        if code == 'x':
            pos += n
        elif code == 's':
            out.append((code, pos, n))
            pos += n
        else:
            size = struct.calcsize('<' + code)
            out.extend((code, pos + k * size, size) for k in range(n))
            pos += n * size
    return out


@njit(cache=True)
def fill_numbers(buf, ops, row, t_ns):
    """
    Write the row's numbers into a template; return -1, or the first non-finite row index.

    ops (n, 4) int64: kind (FILL_KINDS), source (a row index, or FILL_TIME for t_ns),
    offset and size in ``buf`` (uint8). Integers are the row's floats rounded; every number
    is little endian. A non-finite number stops the fill (``buf`` is then partly written).
    """
    f8 = np.empty(1, np.float64)
    f4 = np.empty(1, np.float32)
    i8 = np.empty(1, np.int64)
    b8, b4, bi = f8.view(np.uint8), f4.view(np.uint8), i8.view(np.uint8)
    for k in range(ops.shape[0]):
        kind, src, at, size = ops[k, 0], ops[k, 1], ops[k, 2], ops[k, 3]
        if src == FILL_TIME:
            i8[0] = t_ns
            for j in range(size):
                buf[at + j] = bi[j]
            continue
        x = row[src]
        if not np.isfinite(x):
            return src
        if kind == 0:
            f8[0] = x
            for j in range(8):
                buf[at + j] = b8[j]
        elif kind == 1:
            f4[0] = x
            for j in range(4):
                buf[at + j] = b4[j]
        elif kind == 2:
            buf[at] = 1 if x != 0.0 else 0
        else:
            i8[0] = np.int64(np.rint(x))
            for j in range(size):
                buf[at + j] = bi[j]
    return -1


def warm_up() -> None:
    """Compile (or load from numba's cache) fill_numbers for the types write_rows passes."""
    fill_numbers(np.zeros(8, np.uint8), np.zeros((1, 4), np.int64), np.zeros(1), 0)


def template(fmt: str, values: list, source) -> tuple[np.ndarray, np.ndarray]:
    """
    Return (template bytes, fill ops) of ``struct.pack(fmt, *values)``.

    ``source(v)`` is None for a value fixed by the shape, else where the value changing
    from step to step comes from (a row index, or FILL_TIME); those are packed as zero in
    the template and become the ops.
    """
    slots = value_offsets(fmt)
    if len(slots) != len(values):
        raise ValueError(f'{len(values)} values for a format of {len(slots)}')
    sources = [source(v) for v in values]
    consts = [v if src is None else 0 for v, src in zip(values, sources)]
    buf = np.frombuffer(bytearray(struct.pack(fmt, *consts)), dtype=np.uint8)
    ops = [(FILL_KINDS[code], src, at, size)
           for (code, at, size), src in zip(slots, sources) if src is not None]
    return buf, np.array(ops, dtype=np.int64).reshape(-1, 4)


__all__ = ['fill_numbers', 'template', 'warm_up', 'value_offsets', 'FILL_KINDS', 'FILL_TIME']
